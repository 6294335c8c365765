# A run killed with SIGKILL (an operator closing the station, a crash) at several points
# of flat and six: the next run puts the device back as the killed one found it (buffer,
# settings, registers) and then succeeds. SIGHUP ends a run as SIGINT does. Each kill
# lands inside a stall the model opens at a chosen register write (stall_after_write),
# so where it lands does not depend on how fast the shell runs. One part, the 8451
# (the commonest, capturing through its FIFO): a stall holds the whole bus, so a second
# part on the model would not run side by side.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

plan 52

CTRL_REG4=45 # written when a capture starts: the buffer is being enabled
OFF_X=47
OFF_Z=49

# signalled_run SIGNAL REG ARGS...: runs the helper on part IDX, sends it SIGNAL once
# REG's write has opened a stall, and sets KILL_RC to its exit status (137 when a KILL
# landed mid-run) and KILL_LOG to its output.
signalled_run() {
	local signal=$1 reg=$2 pid
	shift 2
	KILL_LOG=/tmp/signalled.$PART.log
	sim_set "$IDX" stall_after_write "$reg 1500"
	"$CAL" --store "$STORE" -d "mma$PART" "$@" >"$KILL_LOG" 2>&1 &
	pid=$!
	wait_for 30 stalling "$IDX"
	kill -"$signal" "$pid"
	wait "$pid"
	KILL_RC=$?
	sim_set "$IDX" stall_after_write "$reg 0"
	log "mma$PART sent SIG$signal at the write of register $reg: exit $KILL_RC, OFF_X written $(off_writes "$IDX") times"
	grep -v '^  ' "$KILL_LOG" | tail -n 3 | sed 's/^/#   /'
}

# killed_run REG ARGS...: signalled_run with SIGKILL, which no program can clean up after.
killed_run() {
	signalled_run KILL "$@"
}

no_journal() {
	! ls "$STORE"/*mma$PART*unfinished-run* >/dev/null 2>&1
}

# user_settings RANGE LNOISE: the user's board, at RANGE g (4 or 8), LNOISE 0 or 1,
# 50 Hz and offsets of its own, all of which a run must keep (the helper measures at
# 2 g with LNOISE on).
user_settings() {
	local rank
	case $1 in 4) rank=2 ;; 8) rank=3 ;; esac
	# LNOISE is limited to 4 g: off before the range changes, on after.
	echo 0 >"$DEV/in_accel_low_noise_en"
	tr ' ' '\n' <"$DEV/in_accel_scale_available" | sort -g | sed -n ${rank}p >"$DEV/in_accel_scale"
	echo "$2" >"$DEV/in_accel_low_noise_en"
	echo 50 >"$DEV/in_accel_sampling_frequency"
	echo 5 >"$DEV/in_accel_x_calibbias"
	echo -7 >"$DEV/in_accel_y_calibbias"
	echo 3 >"$DEV/in_accel_z_calibbias"
	USER_SCALE=$(cat "$DEV/in_accel_scale")
	USER_ODR=$(cat "$DEV/in_accel_sampling_frequency")
	USER_LNOISE=$(cat "$DEV/in_accel_low_noise_en")
	log "mma$PART: the user's board at $1 g (scale $USER_SCALE), LNOISE $USER_LNOISE, $USER_ODR Hz"
}

check_user_settings() {
	check_eq "$1: the user's scale is back" "$USER_SCALE" "$(cat "$DEV/in_accel_scale")"
	check_eq "$1: the user's ODR is back" "$USER_ODR" "$(cat "$DEV/in_accel_sampling_frequency")"
	check_eq "$1: the user's LNOISE setting is back" "$USER_LNOISE" "$(cat "$DEV/in_accel_low_noise_en")"
}

# flat_kill TAG REG RANGE LNOISE: flat killed inside the stall after REG's write, on a
# board the user runs at RANGE and LNOISE, then flat again.
flat_kill() {
	local tag="mma$PART flat killed $1" reg=$2 writes next=/tmp/next.$PART.log
	user_settings "$3" "$4"
	writes=$(off_writes "$IDX")
	killed_run "$reg" flat
	check_eq "$tag: the kill landed mid-run" 137 "$KILL_RC"
	if [ "$reg" = $CTRL_REG4 ]; then
		check_eq "$tag: it left the buffer enabled" 1 "$(cat "$DEV/buffer/enable")"
	else
		check_range "$tag: it had written OFF_X" $((writes + 1)) 1000 "$(off_writes "$IDX")"
	fi
	run_cal "$next" -d "mma$PART" flat
	check_eq "$tag: the next flat exits 0" 0 $?
	check "$tag: the next run says the killed one did not finish" \
		grep -q "the flat run started at .* did not finish" "$next"
	if [ "$reg" = $CTRL_REG4 ]; then
		check "$tag: ... and that it disabled the abandoned buffer" \
			grep -q "was left enabled by a program that no longer runs" "$next"
	else
		check "$tag: ... and that it put the as-found calibbias 5 -7 3 back" \
			grep -q "as-found calibbias 5 -7 3 is back" "$next"
	fi
	check_truth "$IDX" "$tag: then calibrated"
	check_user_settings "$tag"
	check "$tag: no unfinished-run journal is left" no_journal
}

# six_kill: six in fixture mode, killed while measuring its second face.
six_kill() {
	local tag="mma$PART six killed on its second face" n_face log=/tmp/six.$PART.log
	user_settings 4 1
	n_face=$(six_samples "$IDX" "$PART" 1)
	run_cal "$log" -d "mma$PART" six --clear
	sim_set "$IDX" orientation +X
	run_cal "$log" -d "mma$PART" --samples "$n_face" six --face +X ||
		log "$tag: the first face failed: exit $?"
	sim_set "$IDX" orientation +Z
	killed_run $CTRL_REG4 --samples "$n_face" six --face +Z
	check_eq "$tag: the kill landed mid-run" 137 "$KILL_RC"
	check_eq "$tag: it left the buffer enabled" 1 "$(cat "$DEV/buffer/enable")"
	run_cal "$log" -d "mma$PART" --samples "$n_face" six --face +Z
	check_eq "$tag: the face again exits 0" 0 $?
	check "$tag: the run says the killed one did not finish" \
		grep -q "the six run started at .* did not finish" "$log"
	run_cal /tmp/show.$PART.log -d "mma$PART" --json show
	check "$tag: the state holds both faces" \
		sh -c "tr -d ' \n' </tmp/show.$PART.log | grep -q '\"six_faces_measured\":\[\"+X\",\"+Z\"\]'"
	check "$tag: no unfinished-run journal is left" no_journal
	check_user_settings "$tag"
	run_cal "$log" -d "mma$PART" six --clear
}

# hup_run: SIGHUP (the terminal closed) ends the run with its rollback, as SIGINT does.
hup_run() {
	local tag="mma$PART flat sent SIGHUP"
	user_settings 8 0
	signalled_run HUP $CTRL_REG4 flat
	check_eq "$tag: exits 4 (aborted procedure)" 4 "$KILL_RC"
	check "$tag: it says it was interrupted" grep -q "interrupted" "$KILL_LOG"
	check_eq "$tag: the as-found registers stay" "5 -7 3 " "$(off_regs "$IDX")"
	check_user_settings "$tag"
	check "$tag: no unfinished-run journal is left" no_journal
}

# kill_points PART IDX SEED LIST: the kill points of one part, in order.
kill_points() {
	PART=$1
	IDX=$2
	DEV=$(iio_dev_by_name "mma$PART")
	sim_set "$IDX" seed "$3"
	sim_set "$IDX" bias_ug $(seeded_bias "$3")
	shift 3
	for point in "$@"; do
		case $point in
		wait) flat_kill "while waiting for stillness" $CTRL_REG4 4 1 ;;
		off-x) flat_kill "after its first OFF_X write" $OFF_X 8 0 ;;
		off-z) flat_kill "with all three registers written" $OFF_Z 4 0 ;;
		six) six_kill ;;
		hup) hup_run ;;
		esac
	done
}

if helper_drv_up 8451; then
	kill_points 8451 0 71 wait off-x off-z six hup
	helper_drv_down
fi
bench_end
