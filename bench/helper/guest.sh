# Guest side of the helper benchmark: the same seeded boards through AN4069's own
# procedure and through iio-accel-cal flat. Prints one "# result ..." line per board.
# BOARDS (default 100) boards per part; the host's run script sets it.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

BOARDS=${BOARDS:-100}

# realistic_board SEED: one board as parts come off a line, seeded: per axis a 0 g
# offset in ug (nine in ten from the typical +/-17 mg after mounting, taken as 2 sigma
# of a normal; one in ten from a tail uniform out to +/-200 mg, the helper's own offset
# limit, inside the register's -250..+248 mg), a gain error in ppm uniform in the
# datasheet's +/-2.6 %, and six cross-axis terms in ppm uniform in its +/-1 %. Prints
# "BIAS3 | GAIN3 | CROSS6".
realistic_board() {
	awk -v s="$1" 'BEGIN {
		srand(s)
		for (i = 0; i < 3; i++) {
			if (rand() < 0.9) {
				# busybox awk has no log() or cos(): a normal deviate as the sum of
				# twelve uniforms less 6 (Irwin-Hall, variance 1, tails cut at 6 sigma)
				v = -6
				for (k = 0; k < 12; k++) v += rand()
				v *= 8500
			} else {
				v = (2 * rand() - 1) * 200000
			}
			printf "%d ", v
		}
		printf "|"
		for (i = 0; i < 3; i++) printf " %d", (2 * rand() - 1) * 26000
		printf " |"
		for (i = 0; i < 6; i++) printf " %d", (2 * rand() - 1) * 10000
		printf "\n"
	}'
}

# set_board IDX "BIAS3 | GAIN3 | CROSS6": the board's errors into the model.
set_board() {
	local _b _g _c
	_b=${2%%|*}
	_g=${2#*|}
	_c=${_g#*|}
	_g=${_g%%|*}
	sim_set "$1" bias_ug $_b && sim_set "$1" gain_ppm $_g && sim_set "$1" cross_ppm $_c ||
		{ not_ok "the board's parameters reach the model" "$2"; exit 1; }
}

# result_line METHOD PART BOARD "BOARD-PARAMS" EXTRA...: the model's true 0 g offset
# (x y z) and flat's own target, the reading of the board lying exactly level with +Z
# up, less (0, 0, 1 g): the offset plus Z's gain error on Z and the cross-axis terms of
# Z's gravity on X (cross_ppm 2nd) and Y (4th), one ppm of 1 g being one ug (lx ly lz).
result_line() {
	local _m=$1 _p=$2 _n=$3 _g _c _extra _tx _ty _tz _gz _cxz _cyz
	_g=${4#*|}
	_c=${_g#*|}
	_g=${_g%%|*}
	shift 4
	_extra="$*"
	read -r _tx _ty _tz <"$BENCH_SIM_DEBUGFS/0/truth_offset_ug"
	set -- $_g
	_gz=$3
	set -- $_c
	_cxz=$2
	_cyz=$4
	echo "# result method=$_m part=$_p board=$_n x=$_tx y=$_ty z=$_tz lx=$((_tx + _cxz)) ly=$((_ty + _cyz)) lz=$((_tz + _gz)) $_extra"
}

ADDR=0x1c
# The boards' offsets reach 200 mg and, with gain and cross-axis errors, read up to
# 226 mg on one face: the bench measures the procedure, so it lets the helper correct
# anything the register holds rather than fail a board on its 200 mg default limit.
echo '{"offset_mg": 245}' >/tmp/bench-limits.json
modprobe i2c-dev || { not_ok "load i2c-dev" "modprobe failed"; exit 1; }

# The note's register writes, as its procedure gives them, to the part on BUS.
reg_write() { # bus reg value
	i2cset -f -y "$1" $ADDR "$2" "$3" || return 1
}

# AN4069 section 5 as written: standby; 1.56 Hz with LNOISE, 2 g, high resolution;
# clear the offsets; active; wait 2/ODR + 1 ms (1300 ms); one reading; truncating
# division by the part's factor; standby; write; active.
note_procedure() { # bus part
	_bus=$1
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
	_bytes=$(i2ctransfer -f -y "$_bus" w1@$ADDR 0x01 r6@$ADDR) || return 1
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

for part in 8451 8452 8453; do
	board=1
	while [ "$board" -le "$BOARDS" ]; do
		seed=$((part * 1000 + board))
		params=$(realistic_board "$seed")
		case $params in
		*[0-9]*\|*[0-9]*\|*[0-9]*) ;;
		*) not_ok "mma$part board $board: seeded parameters" "got '$params'"; exit 1 ;;
		esac

		# The note's procedure, on the bare part over i2c-dev.
		sim_load parts="$part" addrs=$ADDR seed=$seed >/dev/null || exit 1
		set_board 0 "$params"
		bus=$(sim_info 0 bus)
		t0=$(now_s)
		if note_procedure "$bus" "$part"; then
			t1=$(now_s)
			result_line note "$part" "$board" "$params" \
				wall_s=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }') device_s=1.3
		else
			not_ok "note procedure, mma$part board $board" "i2c transfer failed"
		fi
		sim_unload

		# The helper, through the project's driver.
		helper_drv_up "$part" seed=$seed >/dev/null || exit 1
		set_board 0 "$params"
		t0=$(now_s)
		"$CAL" --store /tmp/bench-store --limits /tmp/bench-limits.json -d "mma$part" --json flat >/tmp/bench.json 2>/dev/null
		rc=$?
		t1=$(now_s)
		dev_s=$(sed -n 's/^ *"device_time_s": \([0-9.e+-]*\),*$/\1/p' /tmp/bench.json)
		result_line helper "$part" "$board" "$params" \
			wall_s=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }') device_s=${dev_s:-0} rc=$rc
		[ "$rc" -eq 0 ] || not_ok "helper, mma$part board $board" "exit $rc"
		helper_drv_down
		board=$((board + 1))
	done
	ok "mma$part: $BOARDS boards through both procedures"
done
bench_end
