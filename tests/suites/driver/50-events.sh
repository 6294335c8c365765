# Events fire on their stimulus: transient (high-pass magnitude rising, per axis),
# motion (threshold rising, per axis) and freefall (magnitude falling on x&y&z).
# busybox cannot read the IIO event descriptor, so a kprobe on iio_push_event
# records every event code the driver pushes.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 91

T=$EV_TRACE
EV=$DEV

# codes: the event codes pushed since the last clear, one per line, as 0x... hex.
codes() {
	sed -n 's/.*mma845x_ev.*code=\(0x[0-9a-f]*\).*/\1/p' "$T/trace" | sort -u
}
clear_codes() {
	: >"$T/trace"
}
has_codes() {
	[ -n "$(codes)" ]
}
# await_codes: the stimulus' event needs a few samples at 100 Hz, but a loaded host
# can hold the guest's interrupt thread past a fixed window; wait up to 5 s for the
# first code, then 0.5 s more so that any other code the stimulus set off shows too.
await_codes() {
	wait_for 5 has_codes
	sleep 0.5
}

# IIO event codes (include/uapi/linux/iio/types.h): type << 56 | dir << 48 |
# modifier << 40 | IIO_ACCEL (3) << 32. MAG = 1, THRESH = 0; RISING = 1, FALLING = 2;
# X = 1, Y = 2, Z = 3, X_AND_Y_AND_Z = 7.
TRANS_X=0x101010300000000
MOTION_Y=0x1020300000000
FREEFALL=0x102070300000000


for P in 8451 8452 8453; do
	drv_up mma$P parts=$P || exit 1
	check "$P: kprobe on iio_push_event" ev_probe_on || exit 1
	sim_set 0 noise_ug_rthz 0 0
	put in_accel_sampling_frequency 100
	E=$DEV/events

	# transient on X: a quarter turn from +Z to +X is a 1 g step on x
	check "$P: transient threshold 8 (0.5 g)" sh -c "echo 8 > $E/in_accel_mag_rising_value"
	check_eq "$P: threshold reads back" 8 "$(cat $E/in_accel_mag_rising_value)"
	check_fail "$P: threshold 128 refused" sh -c "echo 128 > $E/in_accel_mag_rising_value"
	check "$P: transient period 0.02 s" sh -c "echo 0.02 > $E/in_accel_mag_rising_period"
	check_eq "$P: period reads back" 0.020000 "$(cat $E/in_accel_mag_rising_period)"
	# the period is kept in seconds: the count follows rate and mode
	put in_accel_sampling_frequency 400
	check_eq "$P: period still 0.02 s at 400 Hz" 0.020000 "$(cat $E/in_accel_mag_rising_period)"
	check_eq "$P: ... as 8 steps of 2.5 ms" 8 "$(resume; sim_reg 0 0x20)"
	put in_accel_sampling_frequency 100
	check_eq "$P: period still 0.02 s back at 100 Hz" 0.020000 "$(cat $E/in_accel_mag_rising_period)"
	check_fail "$P: period 100 s refused" sh -c "echo 100 > $E/in_accel_mag_rising_period"
	check "$P: transient HPF 2 Hz" sh -c "echo 2 > $E/in_accel_mag_rising_high_pass_filter_3db"
	check_eq "$P: HPF reads back" 2.000000 "$(cat $E/in_accel_mag_rising_high_pass_filter_3db)"
	check_fail "$P: HPF 3 Hz refused" sh -c "echo 3 > $E/in_accel_mag_rising_high_pass_filter_3db"
	check "$P: transient x on" sh -c "echo 1 > $E/in_accel_x_mag_rising_en"
	check_eq "$P: transient x reads enabled" 1 "$(cat $E/in_accel_x_mag_rising_en)"
	sleep 0.3
	clear_codes
	sim_set 0 orientation +X
	await_codes
	check_eq "$P: transient x fired, and nothing else" "$TRANS_X" "$(codes)"
	check "$P: transient x off" sh -c "echo 0 > $E/in_accel_x_mag_rising_en"
	sim_set 0 orientation +Z
	sleep 0.3
	clear_codes
	sim_set 0 orientation +X
	sleep 0.5
	check_eq "$P: disabled transient is silent" "" "$(codes)"
	sim_set 0 orientation +Z

	# freefall: every axis below 0.19 g for 40 ms
	check "$P: freefall threshold 3" sh -c "echo 3 > $E/in_accel_x\&y\&z_mag_falling_value"
	check "$P: freefall period 0.04 s" sh -c "echo 0.04 > $E/in_accel_x\&y\&z_mag_falling_period"
	check "$P: freefall on" sh -c "echo 1 > $E/in_accel_x\&y\&z_mag_falling_en"
	check_fail "$P: motion refused while freefall is on" sh -c "echo 1 > $E/in_accel_y_thresh_rising_en"
	sleep 0.3
	clear_codes
	check_eq "$P: resting is no freefall" "" "$(codes)"
	sim_set 0 orientation 0 0 0
	await_codes
	check_eq "$P: freefall fired" "$FREEFALL" "$(codes)"
	sim_set 0 orientation +Z
	check "$P: freefall off" sh -c "echo 0 > $E/in_accel_x\&y\&z_mag_falling_en"

	# motion on Y: y above 0.5 g
	check "$P: motion threshold 8" sh -c "echo 8 > $E/in_accel_thresh_rising_value"
	check "$P: motion y on" sh -c "echo 1 > $E/in_accel_y_thresh_rising_en"
	sleep 0.3
	clear_codes
	sim_set 0 orientation +Y
	await_codes
	check_eq "$P: motion y fired" "$MOTION_Y" "$(codes)"
	check "$P: motion y off" sh -c "echo 0 > $E/in_accel_y_thresh_rising_en"
	sim_set 0 orientation +Z
	check_eq "$P: no write while active" 0 "$(violations)"
	ev_probe_off
	drv_down
done
dmesg_clean "dmesg clean"
bench_end
