# Guest side of the helper benchmark: seeded realistic boards (tests/lib/boards.sh)
# through AN4069's own procedure and through iio-accel-cal's modes. Prints one
# "# result ..." line per board and method. The host's run script prepends BOARDS
# (boards per part for flat, default 100) and MODE_BOARDS (for each tilted-table and
# six-position mode, the first MODE_BOARDS of them, default 30), PARTS and FIRST_BOARD.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
# common.inc brings the board generator, tests/lib/boards.sh.
. /bench/tests/suites/helper/common.inc

BOARDS=${BOARDS:-100}
MODE_BOARDS=${MODE_BOARDS:-30}
PARTS=${PARTS:-8451 8452 8453}
# MODES: which of the boards' modes run beyond the level note and flat: tilt, flip,
# six-fixture, six-operator, or all.
MODES=${MODES:-all}
FIRST_BOARD=${FIRST_BOARD:-1}
# BUDGET_S (0: none): guest seconds for the whole run; each part stops starting boards
# when the next would not fit in its third, and the verdicts count what ran.
BUDGET_S=${BUDGET_S:-0}
STORE=/tmp/bench-store
LIMITS=/tmp/bench-limits.json
# The part the helper calibrates through the driver (index 0) and the bare part the
# note's procedure drives over i2c-dev (index 1), both on one model loaded once per part.
HELPER_ADDR=0x1c
NOTE_ADDR=0x1d

# The boards' offsets reach 200 mg and, with gain and cross-axis errors, read up to
# 226 mg on one face: the bench measures the procedure, so it lets the helper correct
# anything the register holds rather than fail a board on its 200 mg default limit.
echo '{"offset_mg": 245}' >"$LIMITS"
modprobe i2c-dev || { not_ok "load i2c-dev" "modprobe failed"; exit 1; }

# A helper without `flat --flip` (an older build): its rows say so and fail.
if "$CAL" flat --help 2>&1 | grep -q -- '--flip'; then FLIP=1; else FLIP=0; fi

reg_write() { # bus reg value
	i2cset -f -y "$1" $NOTE_ADDR "$2" "$3" || return 1
}

# AN4069 section 5 as written: standby; 1.56 Hz with LNOISE, 2 g, high resolution;
# clear the offsets; active; wait 2/ODR + 1 ms (1300 ms); one reading; truncating
# division by the part's factor; standby; write; active.
note_procedure() { # bus part
	local _bus=$1 _cpg _div _r _bytes _cal
	_cpg=$(part_counts_per_g "$2" 2)
	# 16 - bits of left justification, as a divisor: busybox awk has no pow().
	case $2 in 8451) _div=4 ;; 8452) _div=16 ;; 8453) _div=64 ;; esac
	reg_write "$_bus" 0x2a 0x00 || return 1
	reg_write "$_bus" 0x2a 0x3c || return 1 # DR 1.56 Hz (111), LNOISE
	reg_write "$_bus" 0x0e 0x00 || return 1 # 2 g
	reg_write "$_bus" 0x2b 0x02 || return 1 # MODS high resolution
	for _r in 0x2f 0x30 0x31; do reg_write "$_bus" $_r 0x00 || return 1; done
	reg_write "$_bus" 0x2a 0x3d || return 1
	sleep 1.3
	_bytes=$(i2ctransfer -f -y "$_bus" w1@$NOTE_ADDR 0x01 r6@$NOTE_ADDR) || return 1
	# Left-justified two's complement words -> counts; then the note's arithmetic with
	# C's truncation toward zero: Cal = -a on X and Y, S - a on Z, times 512 / S.
	_cal=$(echo "$_bytes" | awk -v div="$_div" -v cpg="$_cpg" '
		function trunc(v) { return v < 0 ? -int(-v) : int(v) }
		function hex(t,   i, v) {
			sub(/^0[xX]/, "", t)
			v = 0
			for (i = 1; i <= length(t); i++)
				v = v * 16 + index("0123456789abcdef", tolower(substr(t, i, 1))) - 1
			return v
		}
		{
			for (i = 0; i < 3; i++) {
				w = hex($(2 * i + 1)) * 256 + hex($(2 * i + 2))
				if (w >= 32768) w -= 65536
				c[i] = int(w / div)
				if (c[i] * div > w) c[i]--
			}
			printf "%d %d %d\n", trunc(-c[0] * 512 / cpg), trunc(-c[1] * 512 / cpg),
				trunc((cpg - c[2]) * 512 / cpg)
		}')
	[ -n "$_cal" ] || return 1
	reg_write "$_bus" 0x2a 0x3c || return 1
	set -- $_cal
	reg_write "$_bus" 0x2f $((($1 + 256) % 256)) || return 1
	reg_write "$_bus" 0x30 $((($2 + 256) % 256)) || return 1
	reg_write "$_bus" 0x31 $((($3 + 256) % 256)) || return 1
	reg_write "$_bus" 0x2a 0x3d || return 1
}

# fresh_board SEED PARAMS: the next board off the line on both parts: OFF_X/Y/Z = 0
# (through the driver on the bound part, a power cycle on the bare one), level, still,
# its seed and errors, and an empty store. Then checks that nothing of the last board
# is left: registers, store, a helper still running, a buffer left on, the model's
# truth. Prints "clean" or what leaked.
fresh_board() {
	local _seed=$1 _params=$2 _a _leak='' _bias _t
	for _a in x y z; do
		echo 0 >"$DEV/in_accel_${_a}_calibbias" || _leak="$_leak calibbias_$_a"
	done
	sim_set 1 power_loss 1
	rm -rf "$STORE"
	for _a in 0 1; do
		sim_set $_a orientation +Z && sim_set $_a vibration 0 0 && sim_set $_a seed "$_seed" &&
			board_set $_a "$_params" || _leak="$_leak model$_a"
	done
	_bias=$(board_params "$_params" bias)
	for _a in 0 1; do
		[ "$(off_regs $_a)" = "0 0 0 " ] || _leak="$_leak OFF$_a=$(off_regs $_a | tr ' ' ,)"
		_t=$(sim_get $_a truth_offset_ug)
		[ "$_t" = "$_bias" ] || _leak="$_leak truth$_a=$(echo $_t | tr ' ' ,)"
		[ "$(sim_get $_a gain_ppm)" = "$(board_params "$_params" gain)" ] || _leak="$_leak gain$_a"
		[ "$(sim_get $_a cross_ppm)" = "$(board_params "$_params" cross)" ] || _leak="$_leak cross$_a"
	done
	[ -e "$STORE" ] && _leak="$_leak store"
	pidof iio-accel-cal >/dev/null && _leak="$_leak helper-running"
	[ "$(cat "$DEV/buffer/enable" 2>/dev/null || echo 0)" = 0 ] || _leak="$_leak buffer"
	[ "$(cat "$DEV/in_accel_scale") $(cat "$DEV/in_accel_sampling_frequency")" = "$user_setup" ] ||
		_leak="$_leak scale/odr"
	echo "${_leak:-clean}"
}

# fresh: fresh_board for the current board, a leak counted and shown.
fresh() {
	local _state
	_state=$(fresh_board "$seed" "$params")
	echo "# result method=fresh part=$part board=$board state=$_state"
	[ "$_state" = clean ] || { leaks=$((leaks + 1)); log "mma$part board $board leaked:$_state"; }
}

# log_device_s LOG POSES: from the records in LOG (one JSON record a line), per pose, the
# device time the helper measured for and the device time it spent waiting for the board
# to lie still on an acceptable face (the operator's turns): "MEASURING WAITING".
log_device_s() {
	awk -v n="$2" '
		function field(key,   v) {
			if (!match($0, "\"" key "\": *[0-9.eE+-]+")) return 0
			v = substr($0, RSTART, RLENGTH)
			sub(/.*: */, "", v)
			return v + 0
		}
		{ d += field("device_time_s"); w += field("waiting_time_s") }
		END { if (n) printf "%.3f %.3f\n", (d - w) / n, w / n; else print "0 0" }' "$1"
}

# result METHOD PARAMS RC WALL_S "DEVICE_S [WAIT_S]" [EXTRA...]: one result line for the
# board in part 0 (the helper's) or, for the note, part 1; device time per pose.
result() {
	local _m=$1 _params=$2 _rc=$3 _wall=$4 _dev=${5%% *} _wait= _idx=0 _t _l
	case $5 in *' '*) _wait=${5#* } ;; esac
	shift 5
	# A failed helper run says why in its last lines (every run writes /tmp/bench.out).
	case $_rc:$_m in
	0:* | *:note*) ;;
	*)
		log "mma$part board $board: $_m exited $_rc; the helper's last lines:"
		tail -n 4 /tmp/bench.out | sed 's/^/#   /'
		;;
	esac
	case $_m in note*) _idx=1 ;; esac
	_t=$(sim_get $_idx truth_offset_ug)
	_l=$(level_reading "$_params" $_t)
	set -- $_t $_l "$@"
	echo "# result method=$_m part=$part board=$board x=$1 y=$2 z=$3 lx=$4 ly=$5 lz=$6 rc=$_rc wall_s=$_wall device_s=$_dev ${_wait:+wait_s=$_wait }reach=$reach ${7:+$7}"
}

elapsed() { awk -v a="$1" -v b="$(now_s)" 'BEGIN { printf "%.2f\n", b - a }'; }

run_note() { # method
	local _t0 _rc=0
	_t0=$(now_s)
	note_procedure "$bus" "$part" || _rc=1
	result "$1" "$params" $_rc "$(elapsed "$_t0")" 1.300
	[ $_rc -eq 0 ] || not_ok "note procedure, mma$part board $board" "i2c transfer failed"
}

# helper LOG ARGS...: one helper run on part 0, its records in LOG.
helper() {
	local _log=$1
	shift
	"$CAL" --store "$STORE" --limits "$LIMITS" -d "mma$part" --log "$_log" "$@" >/tmp/bench.out 2>&1
}

run_flat() { # method
	local _t0 _rc
	rm -f /tmp/bench.jsonl
	_t0=$(now_s)
	helper /tmp/bench.jsonl flat
	_rc=$?
	result "$1" "$params" $_rc "$(elapsed "$_t0")" "$(log_device_s /tmp/bench.jsonl 1)"
}

not_run() { # method why
	echo "# result method=$1 part=$part board=$board notrun=1 reach=$reach"
	not_ok "mma$part board $board: $1" "not run: $2"
}

run_flip_fixture() {
	local _t0 _rc
	rm -f /tmp/bench.jsonl
	_t0=$(now_s)
	sim_set 0 orientation $tilt
	helper /tmp/bench.jsonl flat --flip --pose 1
	_rc=$?
	if [ $_rc -eq 0 ]; then
		sim_set 0 orientation $turned
		helper /tmp/bench.jsonl flat --flip --pose 2
		_rc=$?
	fi
	result flip-fixture "$params" $_rc "$(elapsed "$_t0")" "$(log_device_s /tmp/bench.jsonl 2)"
}

# Operator mode: the helper measures the first pose, prompts on stderr and reads a line
# once the operator has turned the board.
run_flip_operator() {
	local _t0 _rc _pid
	rm -f /tmp/bench.jsonl /tmp/flip.in
	mkfifo /tmp/flip.in
	sim_set 0 orientation $tilt
	_t0=$(now_s)
	"$CAL" --store "$STORE" --limits "$LIMITS" -d "mma$part" --log /tmp/bench.jsonl \
		flat --flip </tmp/flip.in >/tmp/bench.out 2>&1 &
	_pid=$!
	exec 3>/tmp/flip.in
	if wait_for 60 grep -q 'turn the board 180 degrees about the vertical axis' /tmp/bench.out; then
		sim_set 0 orientation $turned
		# in a subshell: a helper that already quit must not take the bench down by SIGPIPE
		(echo >&3) 2>/dev/null
	else
		log "mma$part board $board: no prompt to rotate from flat --flip"
	fi
	exec 3>&-
	wait $_pid
	_rc=$?
	result flip-operator "$params" $_rc "$(elapsed "$_t0")" "$(log_device_s /tmp/bench.jsonl 2)"
}

# Fixture mode with the default method (midpoint, which takes a face's tilt only to
# second order); then the same five faces, kept from before the sixth call, completed
# again with --method mean4, whose four-face mean takes the faces' tilt as offset (its
# device time is the sixth call's alone).
run_six_fixture() {
	local _t0 _rc=0 _face _a _state=
	rm -f /tmp/bench.jsonl /tmp/bench-six-state.json
	_t0=$(now_s)
	for _face in +X -X +Y -Y +Z -Z; do
		sim_set 0 orientation $(face_gravity "$faces" "$_face")
		if [ "$_face" = -Z ]; then
			_state=$(ls "$STORE"/*.six-state.json) && cp "$_state" /tmp/bench-six-state.json
		fi
		helper /tmp/bench.jsonl six --face "$_face" || { _rc=$?; break; }
	done
	result six-fixture "$params" $_rc "$(elapsed "$_t0")" "$(log_device_s /tmp/bench.jsonl 6)"
	if [ ! -e /tmp/bench-six-state.json ]; then
		not_run six-fixture-mean4 "the first five faces did not pass"
		return
	fi
	for _a in x y z; do echo 0 >"$DEV/in_accel_${_a}_calibbias"; done
	cp /tmp/bench-six-state.json "$_state"
	rm -f /tmp/bench.jsonl
	_t0=$(now_s)
	helper /tmp/bench.jsonl six --face -Z --method mean4
	_rc=$?
	result six-fixture-mean4 "$params" $_rc "$(elapsed "$_t0")" "$(log_device_s /tmp/bench.jsonl 1)"
}

# Operator mode as 30-six-operator.sh turns the board: each face until the helper says
# it is averaging it, then a pose that is no face for two of its stillness windows
# (between_faces, boards.sh).
run_six_operator() {
	local _t0 _rc _pid _face _n _between
	rm -f /tmp/bench.jsonl
	_between=$(between_faces "$params")
	sim_set 0 orientation $_between
	_t0=$(now_s)
	"$CAL" --store "$STORE" --limits "$LIMITS" -d "mma$part" --log /tmp/bench.jsonl \
		--timeout 60 six >/tmp/bench.out 2>&1 &
	_pid=$!
	for _face in +Z -X +Y -Z +X -Y; do
		sim_set 0 orientation $(face_gravity "$faces" "$_face")
		wait_for 40 grep -q "averaging face $_face: " /tmp/bench.out || break
		sim_set 0 orientation $_between
		_n=$(sim_counter 0 samples_generated)
		wait_for 5 tilt_seen 0 "$_n" || break
	done
	wait_for 20 grep -q "lay the board still on any face to verify" /tmp/bench.out
	sim_set 0 orientation $(face_gravity "$faces" +Z)
	wait $_pid
	_rc=$?
	result six-operator "$params" $_rc "$(elapsed "$_t0")" "$(log_device_s /tmp/bench.jsonl 6)"
}

want() {
	case " $MODES " in *" all "* | *" $1 "*) return 0 ;; esac
	return 1
}

for part in $PARTS; do
	sim_load parts="$part,$part" addrs=$HELPER_ADDR,$NOTE_ADDR client_names="mma$part,bench-bare" ||
		exit 1
	modprobe mma845x_i2c || { not_ok "load mma845x_i2c" "modprobe failed"; exit 1; }
	wait_for 5 iio_dev_by_name "mma$part" || { not_ok "mma$part: an IIO device" "none"; exit 1; }
	DEV=$(iio_dev_by_name "mma$part")
	# Keep it powered: the registers read through the model must be the live ones.
	echo on >"/sys/bus/i2c/devices/$(sim_info 0 client)/power/control" || exit 1
	bus=$(sim_info 1 bus)
	# What every helper run must put back, as the first board found it.
	user_setup="$(cat "$DEV/in_accel_scale") $(cat "$DEV/in_accel_sampling_frequency")"
	leaks=0
	board=$FIRST_BOARD
	t_part=$(now_s)
	while [ "$board" -le "$BOARDS" ]; do
		# a board through every mode takes about 55 s of guest time, one through the
		# level procedures 5 s
		if [ "$BUDGET_S" -gt 0 ] && awk -v a="$t_part" -v b="$(now_s)" -v c=$((board <= MODE_BOARDS ? 60 : 6)) \
			-v t="$BUDGET_S" 'BEGIN { exit !(b - a + c > t / 3) }'; then
			log "mma$part: the time budget stops the run after $((board - 1)) boards"
			break
		fi
		seed=$((part * 1000 + board))
		params=$(realistic_board "$seed")
		case $params in
		*[0-9]*\|*[0-9]*\|*[0-9]*) ;;
		*) not_ok "mma$part board $board: seeded parameters" "got '$params'"; exit 1 ;;
		esac
		# Reachable: the register (-250..+248 mg) holds the correction of the reading on
		# +Z, which is the largest any mode needs (it carries Z's gain and cross terms).
		reach=$(level_reading "$params" $(board_params "$params" bias) |
			awk '{ r = 1; for (i = 1; i <= 3; i++) if (-$i < -250000 || -$i > 248000) r = 0; print r }')
		t_board=$(now_s)
		fresh
		run_note note
		run_flat flat
		# the guest's cost of one board through both level procedures, setup included
		echo "# result method=board-time part=$part board=$board wall_s=$(elapsed "$t_board")"
		if [ "$board" -le "$MODE_BOARDS" ]; then
			tilt=$(table_tilt "$seed")
			set -- $tilt
			turned="$((-$1)) $((-$2)) $3"
			faces=$(face_tilts "$seed")
			if want tilt; then
				fresh
				sim_set 1 orientation $tilt
				sim_set 0 orientation $tilt
				run_note note-tilt
				run_flat flat-tilt
			fi
			if ! want flip; then
				:
			elif [ "$FLIP" = 1 ]; then
				fresh
				run_flip_fixture
				fresh
				run_flip_operator
			else
				not_run flip-fixture "iio-accel-cal has no flat --flip"
				not_run flip-operator "iio-accel-cal has no flat --flip"
			fi
			if want six-fixture; then
				fresh
				run_six_fixture
			fi
			if want six-operator; then
				fresh
				run_six_operator
			fi
		fi
		board=$((board + 1))
	done
	check_eq "mma$part: every board started clean (registers, store, model, no helper left)" 0 "$leaks"
	helper_drv_down
done
bench_end
