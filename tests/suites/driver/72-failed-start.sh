# A buffer start that fails part-way, at each bus transfer in turn: the error reaches
# the caller, and afterwards the part is configured as the driver says it is. A start
# that failed at its last write once left DRDY enabled in the part and in the cache,
# and the interrupt thread then took every sample a raw read waited for.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/driver/common.inc

plan 77

for part in 8452 8451; do
	drv_up mma$part parts=$part || continue
	sim_set 0 noise_ug_rthz 0 0
	enable_scan
	put in_accel_sampling_frequency 100
	starts_failed=0
	nth=1
	while [ $nth -le 10 ]; do
		tag="mma$part, transfer $nth of the start fails"
		wake
		sim_set 0 fail_nth $nth
		if echo 1 >"$DEV/buffer/enable" 2>/dev/null; then
			sleep 0.1
		else
			starts_failed=$((starts_failed + 1))
		fi
		sim_set 0 fail_nth 0
		echo 0 >"$DEV/buffer/enable" 2>/dev/null
		z=$(attr in_accel_z_raw)
		check_eq "$tag: then z reads 1 g at 2 g" "$(part_counts_per_g $part 2)" "$z"
		check_eq "$tag: no interrupt source left enabled (CTRL_REG4)" 0 "$(sim_reg 0 0x2d)"
		[ $part = 8451 ] &&
			check_eq "$tag: the FIFO is off (F_SETUP)" 0 "$(($(sim_reg 0 0x09) & 0xc0))"
		check_eq "$tag: the part is active" 1 "$(($(sim_reg 0 0x2a) & 1))"
		nth=$((nth + 1))
	done
	check_range "mma$part: some of the starts failed" 1 10 "$starts_failed"
	check "mma$part: a capture works afterwards" capture 0.5 /tmp/f.bin
	check_eq "mma$part: no write while active" 0 "$(violations)"
	drv_down
done
dmesg_clean "dmesg clean"
bench_end
