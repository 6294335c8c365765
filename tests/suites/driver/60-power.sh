# Runtime PM cuts the supplies after 2 s idle; the model's power_loss cuts the part
# behind the driver's back. Either way the whole configuration, calibbias
# included, is back in the part before the next sample is returned.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 53

for P in 8451 8452 8453; do
	drv_up mma$P parts=$P || exit 1
	sim_set 0 noise_ug_rthz 0 0
	set -- $(attr in_accel_scale_available)
	put in_accel_scale "$2"
	put in_accel_sampling_frequency 200
	# high resolution: oversampling 8 at 200 Hz
	put in_accel_oversampling_ratio 8
	put in_accel_low_noise_en 1
	put in_accel_x_calibbias 10
	put in_accel_y_calibbias -20
	put in_accel_z_calibbias 30
	[ $P != 8453 ] && put in_accel_filter_high_pass_3db_frequency 0
	configured=$(cfg_regs)
	log "$P configured: $configured"
	z_cal=$(attr in_accel_z_raw)
	cpg=$(counts_per_g $P 1)
	# the part rounds the offset to its own resolution, halves up
	check_eq "$P: z is 1 g plus 30/512 g" $((cpg + (60 * cpg / 512 + 1) / 2)) "$z_cal"

	# The driver's 2 s autosuspend delay is checked here; the suspend itself need not
	# wait it out, so 200 ms until the suspend is seen, then the 2 s again.
	pm=/sys/bus/i2c/devices/$(sim_info 0 client)/power
	check_eq "$P: autosuspend delay is the driver's 2 s" 2000 "$(cat "$pm/autosuspend_delay_ms")"
	cycles=$(sim_counter 0 power_cycles)
	echo 200 >"$pm/autosuspend_delay_ms"
	check "$P: the device autosuspends" wait_for 6 sh -c "grep -qx suspended $DEV/../power/runtime_status 2>/dev/null || grep -qx suspended $DEV/device/power/runtime_status"
	echo 2000 >"$pm/autosuspend_delay_ms"
	check_eq "$P: suspended means unpowered: the part does not answer" fail \
		"$(i2cget -y "$(sim_info 0 bus)" 0x1c 0x0d 2>/dev/null || echo fail)"
	check_eq "$P: a raw read after suspend is right" "$z_cal" "$(attr in_accel_z_raw)"
	check_range "$P: the supplies were cycled" $((cycles + 1)) 1000 "$(sim_counter 0 power_cycles)"
	check_eq "$P: every configuration register restored after runtime suspend" "$configured" "$(cfg_regs)"

	# power lost while the driver thinks the part is measuring
	wake
	losses=$(losses_logged)
	sim_set 0 power_loss 1
	check_eq "$P: the model lost OFF_Z" 0 "$(sim_reg 0 0x31)"
	check_eq "$P: the first read after the loss is right" "$z_cal" "$(attr in_accel_z_raw)"
	check_eq "$P: every configuration register restored after the power loss" "$configured" "$(cfg_regs)"
	check_eq "$P: the loss was logged, once" $((losses + 1)) "$(losses_logged)"
	check_eq "$P: calibbias still reads 30" 30 "$(attr in_accel_z_calibbias)"
	check_eq "$P: no write while active" 0 "$(violations)"
	drv_down
done

# A supply that will not switch off: the suspend is refused for a later try (not
# an error the PM core would keep and fail every resume with), the part goes on
# measuring, and once the supply obeys the device suspends.
drv_up mma8451 parts=8451 || exit 1
sim_set 0 noise_ug_rthz 0 0
pm=/sys/bus/i2c/devices/$(sim_info 0 client)/power
put in_accel_z_calibbias 16
z=$(attr in_accel_z_raw)
sim_set 0 supply_fail_disable 1
echo 200 >"$pm/autosuspend_delay_ms"
attr in_accel_z_raw >/dev/null
check "failed switch-off: the driver says so" \
	wait_for 6 sh -c 'dmesg | grep -q "supplies stay on (-5): not suspended"'
check "failed switch-off: the device is active, not in error" wait_for 2 grep -qx active "$pm/runtime_status"
check_eq "failed switch-off: raw reads go on" "$z" "$(attr in_accel_z_raw)"
sim_set 0 supply_fail_disable 0
attr in_accel_z_raw >/dev/null
check "the supply obeys again: the device suspends" wait_for 6 grep -qx suspended "$pm/runtime_status"
check_eq "... and resumes with its calibbias" "$z" "$(attr in_accel_z_raw)"
check_eq "no write while active" 0 "$(violations)"
drv_down

# registers through debugfs (regmap's dump and IIO's direct access)
drv_up mma8451 parts=8451 || exit 1
client=$(sim_info 0 client)
put in_accel_y_calibbias -3
wake
check "regmap debugfs lists the cache" grep -q "^30: fd" /sys/kernel/debug/regmap/$client/registers
DA=/sys/kernel/debug/iio/$(basename "$DEV")/direct_reg_access
check "IIO direct_reg_access selects WHO_AM_I" sh -c "echo 0x0d > $DA"
check_eq "direct_reg_access reads WHO_AM_I" 0x1A "$(cat $DA)"
check "direct_reg_access writes OFF_X" sh -c "echo 0x2f 0x07 > $DA"
check_eq "... and the attribute follows" 7 "$(attr in_accel_x_calibbias)"
check_eq "... and the part has it" 7 "$(wake; sim_reg 0 0x2f)"
check_eq "no write while active" 0 "$(violations)"
drv_down
dmesg_clean "dmesg clean"
bench_end
