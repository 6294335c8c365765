# Probe, identity and the basic attributes on each part.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

for part in 8451 8452 8453; do
	drv_up mma$part parts=$part || exit 1
	log "$part: $DEV"
	check "$part: in_accel_x_raw reads" cat "$DEV/in_accel_x_raw"
	check_range "$part: z reads about +1 g" 0.9 1.1 \
		"$(awk -v r="$(attr in_accel_z_raw)" -v s="$(attr in_accel_scale)" 'BEGIN { print r * s / 9.80665 }')"
	ls "$DEV" | sed 's/^/# /'
	check_eq "$part: no write while active" 0 "$(violations)"
	drv_down
done
dmesg_clean "dmesg clean"
bench_end
