# Boards the helper must refuse, each with a clear message and no register written: a
# board noisier than its limit and a bias beyond the register (the board's defects: FAIL
# records, exit 1), a zero pose beyond the register (the pose's fault: exit 4), a wrong
# face, a corrupt or foreign saved file, a second run on a busy device, a -d that matches
# two devices, and another board's saved calibration or six-position faces.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

plan 31

helper_drv_up 8451 seed=61 || exit 1

# The model's vibration is mostly its jolt, uniform in +-40 mg per sample and axis: white,
# 23 mg RMS, as a part's own noise would be, and over the 10 mg limit. The helper takes it
# for a still part too noisy to calibrate: a measured FAIL (exit 1) from its still windows,
# well inside the 1.5 s (18 of its 64-sample windows at 800 Hz). A vibration whose samples
# move together never lets the board be still and times out (exit 4): the unit tests'.
sim_set 0 vibration 40000 3000
run_cal /tmp/r.log -d mma8451 --timeout 1.5 flat
check_eq "noisy board: a measured FAIL, exits 1" 1 $?
check "noisy board: the failure says so" grep -q "failure: noise .* over the limit 10.00 mg" /tmp/r.log
check_eq "noisy board: no register written" 0 "$(off_writes 0)"
sim_set 0 vibration 0 0

# The next three runs are each judged on one measured offset (printed, or the OFF_Y it
# sets) against a band at least 0.87 mg from the truth on either side. --samples 256
# instead of the noise-derived count (about 900): at the model's low-noise density,
# 99 ug/sqrt(Hz) x sqrt(400) = 1.98 mg per sample at 800 Hz, a 256-sample mean has
# sigma 0.12 mg, so each band is at least 7 sigma wide on either side.
SAMPLES=256
sim_set 0 bias_ug 12000 -300000 4000
run_cal /tmp/r.log -d mma8451 --samples $SAMPLES flat
check_eq "bias beyond the register: a measured FAIL, exits 1" 1 $?
check "bias beyond the register: axis and value" grep -Eq "axis Y needs an offset of \+(299|300)\.[0-9] mg" /tmp/r.log
check_eq "bias beyond the register: no register written" 0 "$(off_writes 0)"
sim_set 0 bias_ug 0 0 0

# The note's 15 degree tilt: sin 15 = 258.8 mg on Y, beyond the register's -250 mg.
sim_set 0 orientation 0 258819 965926
run_cal /tmp/r.log -d mma8451 --samples $SAMPLES zero
check_eq "zero at 15 degrees: exits 4" 4 $?
check "zero at 15 degrees: axis and value" grep -Eq "axis Y needs an offset of -25[89]\.[0-9] mg" /tmp/r.log
check_eq "zero at 15 degrees: no register written" 0 "$(off_writes 0)"
# 10 degrees fits: Y takes -173.6 mg.
sim_set 0 orientation 0 173648 984808
run_cal /tmp/r.log -d mma8451 --samples $SAMPLES zero
check_eq "zero at 10 degrees: exits 0" 0 $?
check_range "zero at 10 degrees: OFF_Y holds about -89" -90 -88 "$(off_regs 0 | cut -d' ' -f2)"
sim_set 0 orientation +Z
run_cal /tmp/r.log -d mma8451 reset

sim_set 0 orientation +X
run_cal /tmp/r.log -d mma8451 flat
check_eq "wrong face: exits 4" 4 $?
check "wrong face: names it" grep -q "wrong face: +X is up, expected +Z" /tmp/r.log
sim_set 0 orientation +Z

key=$(ls "$STORE" | grep 'mma8451.*\.json$' | grep -v six-state | head -n 1)
writes=$(off_writes 0)
if [ -n "$key" ]; then
	head -c 40 "$STORE/$key" >/tmp/cut.json && cp /tmp/cut.json "$STORE/$key"
	run_cal /tmp/r.log -d mma8451 flat
	check_eq "corrupt saved file: exits 5" 5 $?
	check "corrupt saved file: says so" grep -q "not valid JSON" /tmp/r.log
	check_eq "corrupt saved file: no register written" "$writes" "$(off_writes 0)"
	run_cal /tmp/r.log -d mma8451 restore
	check_eq "corrupt saved file: restore exits 5" 5 $?
	rm -f "$STORE/$key"
else
	not_ok "a saved file from the zero run" "none in $STORE"
fi

"$CAL" --store "$STORE" -d mma8451 --samples 20000 flat >/tmp/first.log 2>&1 &
pid=$!
# It holds the device's lock once it samples: its first stillness window says so.
wait_for 20 grep -q "waiting for the board" /tmp/first.log ||
	not_ok "the first run is sampling" "no 'waiting for the board' line in 20 s"
run_cal /tmp/r.log -d mma8451 flat
check_eq "second run on a busy device: exits 2" 2 $?
check "second run: names the lock" grep -q "another iio-accel-cal run holds device" /tmp/r.log
kill -INT "$pid"
wait "$pid"
rc=$?
check_eq "Ctrl-C: the first run exits 4" 4 "$rc"
check "Ctrl-C: it says interrupted" grep -q "interrupted" /tmp/first.log
check_eq "Ctrl-C: the registers are as found" "0 0 0 " "$(off_regs 0)"
helper_drv_down

# Two parts of one model share a name: -d by that name would calibrate whichever libiio
# lists first, so it is refused; the id picks one.
if helper_drv_up 8451,8451; then
	run_cal /tmp/r.log -d mma8451 show
	check_eq "-d matching two devices: exits 2" 2 $?
	check "-d matching two devices: names both" grep -q "matches 2 devices" /tmp/r.log
	id=$(basename "$DEV")
	run_cal /tmp/r.log -d "$id" show
	check_eq "-d by id picks one of them: exits 0" 0 $?

	# The store is per device; --serial names the board. A saved calibration or
	# six-position faces of board SN1 are refused for board SN2 (a board swapped into
	# the slot), and kept for SN1.
	run_cal /tmp/r.log -d "$id" --serial SN1 --samples 256 flat
	check_eq "board SN1 calibrated: exits 0" 0 $?
	run_cal /tmp/r.log -d "$id" --serial SN2 restore
	check_eq "restore for SN2 of SN1's calibration: exits 5" 5 $?
	check "... and names both boards" grep -q "made for board SN1, not SN2" /tmp/r.log
	run_cal /tmp/r.log -d "$id" --serial SN1 restore
	check_eq "restore for SN1: exits 0" 0 $?
	sim_set 0 orientation +Z
	run_cal /tmp/r.log -d "$id" --serial SN1 --samples 256 six --face +Z
	run_cal /tmp/r.log -d "$id" --serial SN2 --samples 256 six --face +Z
	check_eq "SN1's six-position faces refused for SN2: exits 2" 2 $?
	run_cal /tmp/r.log -d "$id" six --clear
	helper_drv_down
fi
dmesg_clean "no kernel warnings"
bench_end
