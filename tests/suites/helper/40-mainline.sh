# The same procedures against Debian's own mma8452.ko on the model. Where mainline's
# data-ready buffer delivers nothing the helper falls back to raw reads; the result
# must be as good either way. The 8451 and the 8452 share one model and run side by
# side.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

plan 46

mainline_part() { # part idx seed
	local part=$1 idx=$2 seed=$3 tag="mainline mma$1" bias n_face face dev user_scale user_odr
	local ml=/tmp/ml.$1.log
	sim_set "$idx" seed "$seed"
	bias=$(seeded_bias "$seed")
	sim_set "$idx" bias_ug $bias
	log "$tag: factory bias_ug $bias"
	# The user runs at 8 g and 50 Hz: the helper measures at 2 g and 800 Hz, then puts
	# both back (mainline has no LNOISE control to restore).
	dev=$(iio_dev_by_name "mma$part")
	tr ' ' '\n' <"$dev/in_accel_scale_available" | sort -g | tail -n 1 >"$dev/in_accel_scale"
	echo 50 >"$dev/in_accel_sampling_frequency"
	user_scale=$(cat "$dev/in_accel_scale")
	user_odr=$(cat "$dev/in_accel_sampling_frequency")
	run_cal "$ml" -d "mma$part" flat
	check_eq "$tag: flat exits 0" 0 $? && check_truth "$idx" "$tag flat"
	check_eq "$tag: the user's 8 g scale is back" "$user_scale" "$(cat "$dev/in_accel_scale")"
	check_eq "$tag: the user's ODR is back" "$user_odr" "$(cat "$dev/in_accel_sampling_frequency")"

	# Fixture-mode six-position from the flat result: the registers stay as found
	# until the sixth face, then the part's own offset is nulled. Per face two fifths
	# of flat's default count at mainline's normal-mode noise (six_samples, common.inc).
	n_face=$(six_samples "$idx" "$part")
	log "$tag: $n_face samples per face"
	run_cal "$ml" -d "mma$part" six --clear
	for face in -Y +Y -X +X -Z +Z; do
		sim_set "$idx" orientation "$face"
		run_cal "$ml" -d "mma$part" --samples "$n_face" six --face "$face"
		check_eq "$tag: six --face $face exits 0" 0 $?
	done
	check_truth "$idx" "$tag six"
}

if mainline_attach_pair 8451 8452; then
	in_pair mainline_part "8451 0 41" "8452 1 42"
	mainline_detach_pair
else
	sim_unload
fi
if mainline_attach 8453; then
	mainline_part 8453 0 43
	mainline_detach
else
	sim_unload
fi
dmesg_clean "no kernel warnings"
bench_end
