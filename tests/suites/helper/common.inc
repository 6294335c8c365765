# Helpers for the iio-accel-cal suite (sourced after bench.sh and accel.sh).
. /bench/tests/lib/boards.sh

CAL=/usr/bin/iio-accel-cal
STORE=/tmp/helper-store
# A factory bias well inside the register's reach (-250..+248 mg): the part's
# +/-17 mg typical, times a few, so every axis needs real work.
BIAS_MAX_UG=80000
# After calibration the model's true 0 g offset must be within this, every axis.
RESIDUAL_MAX_UG=1250

# seeded_bias SEED: three integers in micro-g, uniform in +/-BIAS_MAX_UG.
seeded_bias() {
	awk -v s="$1" -v m="$BIAS_MAX_UG" 'BEGIN {
		srand(s)
		for (i = 0; i < 3; i++) printf "%d%s", (2 * rand() - 1) * m, i < 2 ? " " : "\n"
	}'
}

# six_samples IDX PART [LNOISE]: samples per face for `six --samples`, as precise on the
# offsets as the helper's default flat run, from the model's noise (LNOISE=1: the low
# noise density, which the helper turns on where the driver offers it; mainline has no
# such attribute). The helper calibrates at 800 Hz, where every mode oversamples by 2,
# so one sample has sigma^2 = density^2 x 800 / 2 plus a twelfth of a count squared of
# quantization at 2 g. Its default flat count is N = (3 sigma / 0.2 mg)^2: 3 sigma of the
# mean within 0.2 mg, which the +/-977 ug of rounding to an OFF LSB leaves inside
# RESIDUAL_MAX_UG. A six-position offset is the mean over the four faces on which that
# axis reads 0 g, so k N per face averages 4 k N samples (sigma^2 / 4 k N: the written
# registers). The check after the write (c = (3 sigma / 0.49 mg)^2 = 0.17 N samples, a
# quarter LSB) joins the estimate the helper's residual limit is judged on, as in flat,
# for a variance of sigma^2 (k N / 4 + c) / (k N + c)^2. With k = 0.4 that is
# 0.268 / 0.323 = 0.83 sigma^2 / N, and the registers' own 0.63 sigma^2 / N: both below
# flat's sigma^2 / N, so the residual checks stay as tight against the noise as flat's,
# at two fifths of the default's samples.
six_samples() {
	local _c _d
	_c=$(part_counts_per_g "$2" 2) || return 1
	_d=$(sim_get "$1" noise_ug_rthz | awk -v l="${3:-0}" '{ print l ? $2 : $1 }') || return 1
	calc %d 'int(0.4 * 9 * (d * d * 400 + q * q / 12) / (200 * 200)) + 1' d="$_d" q="$((1000000 / _c))"
}

# board_up IDX SEED TAG: part IDX becomes the seeded realistic board SEED (boards.sh);
# its parameters in BOARD.
board_up() {
	BOARD=$(realistic_board "$2")
	sim_set "$1" seed "$2"
	board_set "$1" "$BOARD" || { not_ok "$3: the board's parameters reach the model" "$BOARD"; return 1; }
	log "$3: board $2: bias_ug | gain_ppm | cross_ppm $BOARD"
}

# check_level IDX TAG PARAMS: flat's target, the reading lying exactly level less
# (0, 0, 1 g) (level_reading, boards.sh), is within RESIDUAL_MAX_UG on every axis.
check_level() {
	set -- "$1" "$2" $(level_reading "$3" $(sim_get "$1" truth_offset_ug))
	log "$2: level reading less 1 g (ug) $3 $4 $5"
	check_range "$2: X level reading within +/-$RESIDUAL_MAX_UG ug" -$RESIDUAL_MAX_UG $RESIDUAL_MAX_UG "$3"
	check_range "$2: Y level reading within +/-$RESIDUAL_MAX_UG ug" -$RESIDUAL_MAX_UG $RESIDUAL_MAX_UG "$4"
	check_range "$2: Z level reading within +/-$RESIDUAL_MAX_UG ug" -$RESIDUAL_MAX_UG $RESIDUAL_MAX_UG "$5"
}

# check_truth IDX TAG [EX EY EZ]: the model's effective 0 g offset is within
# RESIDUAL_MAX_UG of EX EY EZ ug (default 0 0 0: what six reaches, on exact or
# tilted faces alike with the midpoint).
check_truth() {
	local _i=$1 _tag=$2 _e="${3:-0} ${4:-0} ${5:-0}"
	set -- $(sim_get "$_i" truth_offset_ug) $_e
	log "$_tag: truth_offset_ug $1 $2 $3, expected $4 $5 $6"
	check_near "$_tag: true X offset within +/-$RESIDUAL_MAX_UG ug of $4" "$4" "$1" $RESIDUAL_MAX_UG
	check_near "$_tag: true Y offset within +/-$RESIDUAL_MAX_UG ug of $5" "$5" "$2" $RESIDUAL_MAX_UG
	check_near "$_tag: true Z offset within +/-$RESIDUAL_MAX_UG ug of $6" "$6" "$3" $RESIDUAL_MAX_UG
}

# off_regs IDX: OFF_X OFF_Y OFF_Z as signed decimals from the model's dump.
off_regs() {
	for _r in 0x2f 0x30 0x31; do
		_v=$(sim_reg "$1" "$_r") || return 1
		[ "$_v" -ge 128 ] && _v=$((_v - 256))
		printf '%s ' "$_v"
	done
	echo
}

# run_cal LOG ARGS...: runs the helper with its stdout and stderr in LOG, shows the
# log's last lines and the run time as comments, and returns the helper's status.
run_cal() {
	_log=$1
	shift
	_t0=$(now_s)
	"$CAL" --store "$STORE" "$@" >"$_log" 2>&1
	_rc=$?
	log "iio-accel-cal $* -> exit $_rc after $(awk -v a="$_t0" -v b="$(now_s)" 'BEGIN { print b - a }') s"
	grep -v '^  ' "$_log" | tail -n 12 | sed 's/^/#   /'
	return $_rc
}

# The project's driver on the model: DEV is the IIO device of the first part. PARTS is
# one part at 0x1c (index 0), or two, comma-separated, at 0x1c and 0x1d (index 0, 1).
helper_drv_up() { # parts [model args...]
	local _parts=$1 _addrs=0x1c _i=0 _p
	shift
	case $_parts in *,*) _addrs=0x1c,0x1d ;; esac
	sim_load parts="$_parts" addrs="$_addrs" "$@" || return 1
	if ! modprobe mma845x_i2c; then
		not_ok "load mma845x_i2c" "modprobe failed"
		return 1
	fi
	for _p in $(echo "$_parts" | tr ',' ' '); do
		if ! wait_for 5 iio_dev_by_name "mma$_p"; then
			not_ok "mma$_p: an IIO device appears" "none named mma$_p"
			return 1
		fi
		# The scenarios read the part's registers through the model: keep it powered, or
		# runtime PM may show them at their power-off defaults until the driver resumes it.
		echo on >"/sys/bus/i2c/devices/$(sim_info $_i client)/power/control" || return 1
		_i=$((_i + 1))
	done
	DEV=$(iio_dev_by_name "mma${_parts%%,*}")
	return 0
}

# in_pair FUNC "ARGS0" "ARGS1": FUNC ARGS0 and FUNC ARGS1 (split into words) at once, on
# two parts of one model: most of a helper run is waiting for samples at 800 Hz, which
# two runs do side by side. Each output goes to a file, printed in that order once both
# are done, and their checks count in this scenario's totals. FUNC keeps its own files
# apart by its arguments.
in_pair() {
	local _f=$1 _p0 _p1 _o
	# shellcheck disable=SC2086 # the arguments are split on purpose
	(BENCH_TMP_TAG=.pair0; $_f $2) >/tmp/pair.0.out 2>&1 &
	_p0=$!
	# shellcheck disable=SC2086
	(BENCH_TMP_TAG=.pair1; $_f $3) >/tmp/pair.1.out 2>&1 &
	_p1=$!
	wait $_p0
	wait $_p1
	for _o in /tmp/pair.0.out /tmp/pair.1.out; do
		cat "$_o"
		BENCH_PASSED=$((BENCH_PASSED + $(grep -c '^ok - ' "$_o")))
		BENCH_FAILED=$((BENCH_FAILED + $(grep -c '^not ok - ' "$_o")))
	done
}

helper_drv_down() {
	modprobe -r mma845x_i2c
	modprobe -r mma845x_core
	sim_unload
}

# off_writes IDX: how many times OFF_X was written (0 when never).
off_writes() {
	sim_counter "$1" writes_0x2f 2>/dev/null || echo 0
}

# json_field LOGFILE KEY: the bracketed array after "KEY": on the last line of a --log
# file, as space-separated numbers.
json_array() {
	tail -n 1 "$1" | sed -n "s/.*\"$2\":\[\([^]]*\)\].*/\1/p" | tr ',' ' '
}

# off_x_written IDX BASE: OFF_X of part IDX was written since it had BASE writes.
off_x_written() {
	[ "$(off_writes "$1")" -gt "$2" ]
}

# tilt_seen IDX COUNT: part IDX made 128 samples (two of the helper's 64-sample
# stillness windows at 800 Hz) since its samples_generated read COUNT.
tilt_seen() {
	[ "$(sim_counter "$1" samples_generated)" -ge $(($2 + 128)) ]
}

# mainline_attach_pair PART0 PART1 [model args...]: mainline_attach's board (accel.sh:
# NAKs as -EIO, rails held on, runtime PM on) with two parts on one model, PART0 at
# 0x1c (index 0) and PART1 at 0x1d (index 1), Debian's mma8452 bound to both.
mainline_attach_pair() {
	local _p0=$1 _p1=$2 _i _r _p _c _tries
	shift 2
	sim_load parts="$_p0,$_p1" addrs=0x1c,0x1d nak_errno=5 "$@" || return 1
	for _i in 0 1; do
		for _r in vdd vddio; do
			sim_set $_i supply_test $_r 1 ||
				{ not_ok "model holds $_r of part $_i on" "supply_test write failed"; return 1; }
		done
	done
	if ! modprobe mma8452; then
		not_ok "modprobe mma8452" "modprobe failed"
		return 1
	fi
	_i=0
	for _p in "$_p0" "$_p1"; do
		_c=$(sim_info $_i client)
		_tries=1
		while ! wait_for 0.3 iio_dev_by_name "mma$_p"; do
			if [ $_tries -ge 30 ]; then
				not_ok "mma8452 probes the simulated MMA${_p}Q" "no IIO device named mma$_p after $_tries probes"
				return 1
			fi
			echo "$_c" >/sys/bus/i2c/drivers/mma8452/bind 2>/dev/null
			_tries=$((_tries + 1))
		done
		[ $_tries -eq 1 ] || log "mma$_p: mainline's probe succeeded at attempt $_tries"
		echo on >"/sys/bus/i2c/devices/$_c/power/control" || return 1
		_i=$((_i + 1))
	done
	return 0
}

# Unbinds both clients first, as mainline_detach does.
mainline_detach_pair() {
	local _i _c
	for _i in 0 1; do
		_c=$(sim_info $_i client)
		[ -e "/sys/bus/i2c/drivers/mma8452/$_c" ] && echo "$_c" >/sys/bus/i2c/drivers/mma8452/unbind
	done
	modprobe -r mma8452
	sim_unload
}

# stalling IDX: the stall the model opened at a register write (stall_after_write) is on:
# every transfer waits for it to end.
stalling() {
	case $(sim_get "$1" stall_after_write) in
	"stalling 0") return 1 ;;
	stalling*) return 0 ;;
	esac
	return 1
}
