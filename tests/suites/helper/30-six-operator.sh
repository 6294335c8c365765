# Six-position calibration in operator mode: the helper prompts and waits while the
# scenario turns the simulated board through the faces, with a tilt in between, then
# puts it down flat for the helper to verify. Seeded realistic boards (the 8453's seed
# 37 has a -136 mg tail offset on Y), each face off by up to 0.5 degrees (boards.sh).
# The 8451 and the 8452 share one model and run side by side.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

plan 19

operator_part() { # part idx seed
	local part=$1 idx=$2 seed=$3 tag="mma$1 six operator" n_face pid face tilted rc faces between
	local op=/tmp/op.$1.log
	board_up "$idx" "$seed" "$tag"
	faces=$(face_tilts "$seed")
	between=$(between_faces "$BOARD")
	sim_set "$idx" orientation $between
	# Per face two fifths of flat's default count: the offsets average four faces
	# (six_samples, common.inc).
	n_face=$(six_samples "$idx" "$part" 1)
	log "$tag: $n_face samples per face"
	"$CAL" --store "$STORE" -d "mma$part" --timeout 60 --samples "$n_face" six >"$op" 2>&1 &
	pid=$!
	for face in +Z -X +Y -Z +X -Y; do
		sim_set "$idx" orientation $(face_gravity "$faces" "$face")
		wait_for 40 grep -q "averaging face $face: " "$op" ||
			not_ok "$tag: the helper measured $face" "no progress line for $face"
		# Turning to the next face passes through no face at all (between_faces,
		# boards.sh): held for two of the helper's stillness windows (64 samples each at
		# its 800 Hz) on the model's clock, so at least one whole window shows no face
		# however slow the guest.
		sim_set "$idx" orientation $between
		tilted=$(sim_counter "$idx" samples_generated)
		wait_for 5 tilt_seen "$idx" "$tilted" ||
			not_ok "$tag: the board was tilted after $face" "fewer than 128 samples in 5 s"
	done
	# Put down on a face for the helper to verify its result.
	wait_for 20 grep -q "lay the board still on any face to verify" "$op" ||
		not_ok "$tag: the helper asks for a face to verify on" "no prompt"
	sim_set "$idx" orientation $(face_gravity "$faces" +Z)
	wait "$pid"
	rc=$?
	grep -v '^  ' "$op" | tail -n 25 | sed 's/^/#   /'
	check_eq "$tag: exits 0" 0 "$rc"
	check "$tag: it said what it was waiting for" grep -q "waiting for the board" "$op"
	check "$tag: it prompted for the faces" grep -q "turn the board so one of these faces is up" "$op"
	# midpoint (the default) sees a face's tilt only through its cosine (38 ug at
	# 0.5 degrees): the truth is 0 within the rounding and the noise
	check_truth "$idx" "$tag"
}

if helper_drv_up 8451,8452; then
	in_pair operator_part "8451 0 31" "8452 1 32"
	helper_drv_down
fi
if helper_drv_up 8453; then
	operator_part 8453 0 37
	helper_drv_down
fi
dmesg_clean "no kernel warnings"
bench_end
