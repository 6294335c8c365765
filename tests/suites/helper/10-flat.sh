# Flat calibration on each simulated part through the project's driver: a seeded
# factory bias goes, the user's range and ODR come back, and the saved calibration
# survives a reset.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

seed=11
for part in 8451 8452 8453; do
	tag="mma$part flat"
	helper_drv_up "$part" seed=$seed || continue
	bias=$(seeded_bias $seed)
	sim_set 0 bias_ug $bias
	log "$tag: factory bias_ug $bias"
	# The user runs at 4 g and 50 Hz: the helper calibrates at 2 g and its own ODR, then
	# puts both back.
	tr ' ' '\n' <"$DEV/in_accel_scale_available" | sort -g | sed -n 2p >"$DEV/in_accel_scale"
	echo 50 >"$DEV/in_accel_sampling_frequency"
	user_scale=$(cat "$DEV/in_accel_scale")
	odr=$(cat "$DEV/in_accel_sampling_frequency")
	run_cal /tmp/flat.log -d "mma$part" --serial "SN$part" --json flat
	check_eq "$tag: exits 0 (pass)" 0 $? && check_truth 0 "$tag"
	check_eq "$tag: the user's 4 g scale is restored" "$user_scale" "$(cat "$DEV/in_accel_scale")"
	check_eq "$tag: the user's ODR is restored" "$odr" "$(cat "$DEV/in_accel_sampling_frequency")"
	check "$tag: JSON names the serial" grep -q "\"serial\": \"SN$part\"" /tmp/flat.log
	writes=$(off_writes 0)
	run_cal /tmp/verify.log -d "mma$part" verify
	check_eq "$tag: verify after calibration passes" 0 $?
	check_eq "$tag: verify wrote no OFF register" "$writes" "$(off_writes 0)"
	run_cal /tmp/show.log -d "mma$part" show
	check "$tag: show lists the saved calibration" grep -q "^saved .* by flat" /tmp/show.log
	check "$tag: list names the device" sh -c "$CAL list | grep -q mma$part"
	left=$(off_regs 0)
	run_cal /tmp/reset.log -d "mma$part" reset
	check_eq "$tag: reset exits 0" 0 $?
	check_eq "$tag: reset zeroes the registers" "0 0 0 " "$(off_regs 0)"
	run_cal /tmp/restore.log -d "mma$part" restore
	check_eq "$tag: restore exits 0" 0 $?
	check_eq "$tag: restore brings back the saved registers" "$left" "$(off_regs 0)"
	check_eq "$tag: no configuration write while active" 0 "$(sim_counter 0 active_write_violations)"
	helper_drv_down
	seed=$((seed + 1))
done
dmesg_clean "no kernel warnings"
bench_end
