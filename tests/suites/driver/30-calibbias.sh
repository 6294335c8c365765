# A calibbias write reaches OFF_x and shifts the output by calibbias x counts-per-g / 512,
# for every part and every range (one OFF LSB is 1/512 g).
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 76

for P in 8451 8452 8453; do
	drv_up mma$P parts=$P || exit 1
	# The checks read the part's registers from the model after the driver wrote them: a
	# runtime suspend in between (2 s after the last access, which a starved guest can
	# reach) cuts the model's power and its registers. Runtime PM stays off here.
	echo on >"/sys/bus/i2c/devices/$(sim_info 0 client)/power/control" ||
		{ not_ok "$P: runtime suspend held off" "power/control refused on"; exit 1; }
	sim_set 0 noise_ug_rthz 0 0
	put in_accel_sampling_frequency 400
	i=0
	for s in $(attr in_accel_scale_available); do
		put in_accel_scale "$s"
		cpg=$(counts_per_g $P $i)
		put in_accel_x_calibbias 0
		put in_accel_z_calibbias 0
		x0=$(attr in_accel_x_raw)
		z0=$(attr in_accel_z_raw)
		check_eq "$P range $i: flat z reads 1 g" "$cpg" "$z0"
		check "$P range $i: calibbias x -64" put in_accel_x_calibbias -64
		check "$P range $i: calibbias z 32" put in_accel_z_calibbias 32
		sleep 0.02
		x1=$(attr in_accel_x_raw)
		z1=$(attr in_accel_z_raw)
		check_eq "$P range $i: OFF_X is -64" -64 "$(sim_reg_s8 0 0x2f)"
		check_eq "$P range $i: OFF_Z is 32" 32 "$(sim_reg_s8 0 0x31)"
		check_eq "$P range $i: x moved by -64 x $cpg / 512" $((-64 * cpg / 512)) $((x1 - x0))
		check_eq "$P range $i: z moved by 32 x $cpg / 512" $((32 * cpg / 512)) $((z1 - z0))
		check_eq "$P range $i: the model's offset truth agrees" "-125000 0 62500" "$(sim_get 0 truth_offset_ug)"
		i=$((i + 1))
	done
	check_eq "$P: no write while active" 0 "$(violations)"
	drv_down
done
dmesg_clean "dmesg clean"
bench_end
