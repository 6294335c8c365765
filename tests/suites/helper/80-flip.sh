# flat --flip on a table tilted 0.3 degrees, with a board that has a realistic bias, gain
# and cross-axis coupling: fixture mode (--pose 1, --pose 2) and operator mode (the Enter
# fed through a fifo) leave the reading of the board lying exactly level within 1.15 mg of
# (0, 0, 1 g) on every axis, where plain flat on the same table takes the tilt's 5.2 mg on
# X as offset and says so. A pose 2 without pose 1, another serial's pose 1, a turned face
# and the end of the input at the prompt change no register.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

plan 27

PART=8451
TAG="mma$PART flip"
# bias_ug, gain_ppm, cross_ppm (xy xz yx yz zx zy): inside the typical figures.
BIAS="27000 -18000 12000"
GAIN="12000 -9000 15000"
CROSS="3000 4000 -2000 -5000 1000 2000"
# sin(0.3 degrees) on X; pose 2 is the board turned 180 degrees about the vertical.
POSE1="5236 0 999986"
POSE2="-5236 0 999986"
LEVEL_MAX_UG=1150
FIFO=/tmp/flip.fifo

# level_check TAG: what the board reads lying exactly level, less (0, 0, 1 g): the true
# offset plus the cross-axis terms of Z's g on X (xz) and Y (yz), plus Z's gain on Z.
level_check() {
	set -- "$1" $(sim_get 0 truth_offset_ug)
	log "$1: truth_offset_ug $2 $3 $4"
	check_range "$1: level reading X within $LEVEL_MAX_UG ug" -$LEVEL_MAX_UG $LEVEL_MAX_UG $(($2 + 4000))
	check_range "$1: level reading Y within $LEVEL_MAX_UG ug" -$LEVEL_MAX_UG $LEVEL_MAX_UG $(($3 - 5000))
	check_range "$1: level reading Z within $LEVEL_MAX_UG ug" -$LEVEL_MAX_UG $LEVEL_MAX_UG $(($4 + 15000))
}

# json_number LOG KEY: the first "KEY": NUMBER of a pretty-printed record.
json_number() {
	sed -n "s/^ *\"$2\": \([-0-9.e+]*\),*$/\1/p" "$1" | head -n 1
}

# refused TAG EXPECTED-EXIT LOG ARGS...: the run exits EXPECTED-EXIT and writes no register.
refused() {
	local _tag=$1 _rc=$2 _log=$3 _before
	shift 3
	_before=$(off_regs 0)
	run_cal "$_log" -d "mma$PART" "$@"
	check_eq "$_tag: exit $_rc" "$_rc" $?
	check_eq "$_tag: calibbias unchanged" "$_before" "$(off_regs 0)"
}

# operator LOG: starts flat --flip reading its stdin from FIFO (held open on fd 3) and
# waits for its prompt; the caller answers or closes fd 3, then waits for $OP_PID.
operator() {
	rm -f "$FIFO"
	mkfifo "$FIFO" || return 1
	exec 3<>"$FIFO"
	# Without fd 3: the helper holding the fifo's write end would never see its end.
	"$CAL" --store "$STORE" -d "mma$PART" --json flat --flip <"$FIFO" 3>&- >"$1" 2>&1 &
	OP_PID=$!
	wait_for 30 grep -q "press Enter" "$1"
}

if helper_drv_up $PART; then
	sim_set 0 seed 81
	sim_set 0 bias_ug $BIAS
	sim_set 0 gain_ppm $GAIN
	sim_set 0 cross_ppm $CROSS
	sim_set 0 orientation $POSE1

	# Fixture mode, and what it refuses on the way.
	refused "$TAG: pose 2 without pose 1" 2 /tmp/flip.nopose.log --serial SNA flat --flip --pose 2
	check "$TAG: pose 2 without pose 1 names --pose 1" grep -q -- "--pose 1" /tmp/flip.nopose.log
	run_cal /tmp/flip.p1.log -d "mma$PART" --serial SNA flat --flip --pose 1
	check_eq "$TAG: pose 1 exits 0" 0 $?
	check "$TAG: pose 1 is kept in the store" sh -c "ls $STORE/*.flip-state.json"
	sim_set 0 orientation $POSE2
	refused "$TAG: another serial's pose 1" 2 /tmp/flip.serial.log --serial SNB flat --flip --pose 2
	sim_set 0 orientation -Z
	refused "$TAG: a turned face" 4 /tmp/flip.face.log --serial SNA flat --flip --pose 2
	sim_set 0 orientation $POSE2
	run_cal /tmp/flip.p2.log -d "mma$PART" --serial SNA --json flat --flip --pose 2
	check_eq "$TAG: fixture pose 2 exits 0" 0 $? && level_check "$TAG fixture"
	check_near "$TAG: fixture reports the 0.3 degree tilt" 0.30 "$(json_number /tmp/flip.p2.log total_deg)" 0.03
	check_fail "$TAG: pose 2 removes the kept pose" sh -c "ls $STORE/*.flip-state.json"

	# Plain flat on the same table takes the tilt as offset, and reports what it took.
	sim_set 0 orientation $POSE1
	run_cal /tmp/flip.plain.log -d "mma$PART" --json flat
	check_eq "$TAG: plain flat exits 0" 0 $?
	set -- $(sim_get 0 truth_offset_ug)
	check_range "$TAG: plain flat leaves X off by the tilt" -6200 -4300 $(($1 + 4000))
	# What it took on X, less the bias and the cross-axis term it should take: the tilt.
	check_near "$TAG: plain flat reports the tilt in its X offset" 5.3 \
		"$(awk '/"horizontal_offset_mg"/ { f = 1 } f && /"X":/ { gsub(/[^-0-9.e+]/, "", $2); print $2 - 31; exit }' /tmp/flip.plain.log)" 0.5

	# Operator mode: pose 2 is set before the Enter.
	if operator /tmp/flip.op.log; then
		sim_set 0 orientation $POSE2
		echo >&3
	else
		# The prompt never came: the helper would wait for its line for ever.
		kill "$OP_PID"
	fi
	wait $OP_PID
	check_eq "$TAG: operator mode exits 0" 0 $? && level_check "$TAG operator"
	exec 3>&-
	check_near "$TAG: operator mode reports the 0.3 degree tilt" 0.30 "$(json_number /tmp/flip.op.log total_deg)" 0.03

	# The end of the input at the prompt cancels with the board as found.
	sim_set 0 orientation $POSE1
	before=$(off_regs 0)
	operator /tmp/flip.eof.log
	exec 3>&-
	wait $OP_PID
	check_eq "$TAG: EOF at the prompt exits 4" 4 $?
	check_eq "$TAG: EOF at the prompt leaves calibbias unchanged" "$before" "$(off_regs 0)"
	check "$TAG: EOF at the prompt says it was cancelled" grep -q "cancelled" /tmp/flip.eof.log
	grep -v '^  ' /tmp/flip.eof.log | tail -n 4 | sed 's/^/#   /'
	helper_drv_down
fi
dmesg_clean "no kernel warnings"
bench_end
