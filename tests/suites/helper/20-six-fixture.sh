# Six-position calibration in fixture mode on each simulated part: one command per
# face, the scenario turning the board between commands, the faces kept in the store.
# Seeded realistic boards (the 8453's seed 27 has a 133 mg tail offset on Y) on a
# fixture whose faces are off by up to 0.5 degrees (boards.sh). The 8451 and the 8452
# share one model and run side by side.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

plan 64

six_part() { # part idx seed
	local part=$1 idx=$2 seed=$3 tag="mma$1 six fixture" n_face n face sens faces gain
	# cross-axis coupling reads as offset on one face; across the six it cancels
	board_up "$idx" "$seed" "$tag"
	faces=$(face_tilts "$seed")
	gain=$(board_params "$BOARD" gain)
	rm -f /tmp/six.$part.jsonl
	# Per face two fifths of flat's default count: the offsets average four faces
	# (six_samples, common.inc).
	n_face=$(six_samples "$idx" "$part" 1)
	log "$tag: $n_face samples per face"
	run_cal /tmp/six.$part.log -d "mma$part" six --clear
	n=0
	for face in +X -Z +Y -X -Y +Z; do
		n=$((n + 1))
		if [ $n -eq 3 ]; then
			# The fixture turned the wrong way: refused, and the faces so far are kept.
			sim_set "$idx" orientation $(face_gravity "$faces" -Z)
			run_cal /tmp/six.$part.log -d "mma$part" --samples "$n_face" six --face "$face"
			check_eq "$tag: wrong face for $face exits 4" 4 $?
			check "$tag: the error names both faces" grep -q "wrong face: -Z is up, expected $face" /tmp/six.$part.log
		fi
		sim_set "$idx" orientation $(face_gravity "$faces" "$face")
		run_cal /tmp/six.$part.log -d "mma$part" --log /tmp/six.$part.jsonl --samples "$n_face" six --face "$face"
		check_eq "$tag: face $face exits 0" 0 $?
		if [ $n -lt 6 ]; then
			check_eq "$tag: no register written before the sixth face" 0 "$(off_writes "$idx")"
		fi
	done
	# midpoint (the default) sees a face's tilt only through its cosine (38 ug at
	# 0.5 degrees): the truth is 0 within the rounding and the noise
	check_truth "$idx" "$tag"
	sens=$(json_array /tmp/six.$part.jsonl sensitivity)
	log "$tag: sensitivity $sens"
	# The face tilts take at most 4e-5 off a sensitivity, the cross terms of a tilt 1e-4.
	set -- $sens $gain
	check_near "$tag: X sensitivity 1 + $4 ppm" "$(calc %.6f '1 + e / 1e6' e="$4")" "${1:-x}" 0.002
	check_near "$tag: Y sensitivity 1 + $5 ppm" "$(calc %.6f '1 + e / 1e6' e="$5")" "${2:-x}" 0.002
	check_near "$tag: Z sensitivity 1 + $6 ppm" "$(calc %.6f '1 + e / 1e6' e="$6")" "${3:-x}" 0.002
	check "$tag: the saved file holds the sensitivities" grep -q sensitivity "$STORE"/*mma$part*.json
	check_fail "$tag: the fixture state is gone once complete" ls "$STORE"/*mma$part*.six-state.json
}

if helper_drv_up 8451,8452; then
	in_pair six_part "8451 0 21" "8452 1 22"
	helper_drv_down
fi
if helper_drv_up 8453; then
	six_part 8453 0 27
	helper_drv_down
fi
dmesg_clean "no kernel warnings"
bench_end
