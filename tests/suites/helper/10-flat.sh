# Flat calibration on each simulated part through the project's driver: a seeded
# realistic board (the 8453's seed 13 is a tail board, -193 mg on Z) reads level after
# it, the user's range and ODR come back, and the saved calibration survives a reset.
# The 8451 and the 8452 share one model and run side by side.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

plan 49

flat_part() { # part idx seed
	local part=$1 idx=$2 seed=$3 tag="mma$1 flat" user_scale odr writes left
	local dev
	dev=$(iio_dev_by_name "mma$part")
	board_up "$idx" "$seed" "$tag"
	# The user runs at 4 g and 50 Hz: the helper calibrates at 2 g and its own ODR, then
	# puts both back.
	tr ' ' '\n' <"$dev/in_accel_scale_available" | sort -g | sed -n 2p >"$dev/in_accel_scale"
	echo 50 >"$dev/in_accel_sampling_frequency"
	user_scale=$(cat "$dev/in_accel_scale")
	odr=$(cat "$dev/in_accel_sampling_frequency")
	run_cal /tmp/flat.$part.log -d "mma$part" --serial "SN$part" --json flat
	check_eq "$tag: exits 0 (pass)" 0 $? && check_level "$idx" "$tag" "$BOARD"
	check_eq "$tag: the user's 4 g scale is restored" "$user_scale" "$(cat "$dev/in_accel_scale")"
	check_eq "$tag: the user's ODR is restored" "$odr" "$(cat "$dev/in_accel_sampling_frequency")"
	check "$tag: JSON names the serial" grep -q "\"serial\": \"SN$part\"" /tmp/flat.$part.log
	writes=$(off_writes "$idx")
	run_cal /tmp/verify.$part.log -d "mma$part" verify
	check_eq "$tag: verify after calibration passes" 0 $?
	check_eq "$tag: verify wrote no OFF register" "$writes" "$(off_writes "$idx")"
	run_cal /tmp/show.$part.log -d "mma$part" show
	check "$tag: show lists the saved calibration" grep -q "^saved .* by flat" /tmp/show.$part.log
	check "$tag: list names the device" sh -c "$CAL list | grep -q mma$part"
	left=$(off_regs "$idx")
	run_cal /tmp/reset.$part.log -d "mma$part" reset
	check_eq "$tag: reset exits 0" 0 $?
	check_eq "$tag: reset zeroes the registers" "0 0 0 " "$(off_regs "$idx")"
	run_cal /tmp/restore.$part.log -d "mma$part" restore
	check_eq "$tag: restore exits 0" 0 $?
	check_eq "$tag: restore brings back the saved registers" "$left" "$(off_regs "$idx")"
	check_eq "$tag: no configuration write while active" 0 "$(sim_counter "$idx" active_write_violations)"
}

if helper_drv_up 8451,8452; then
	in_pair flat_part "8451 0 11" "8452 1 12"
	helper_drv_down
fi
if helper_drv_up 8453; then
	flat_part 8453 0 13
	helper_drv_down
fi
dmesg_clean "no kernel warnings"
bench_end
