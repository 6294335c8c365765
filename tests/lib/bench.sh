# Guest-side test library: every scenario sources it first (busybox sh + awk only;
# busybox sh has `local`, which keeps helpers from clobbering each other's variables).
# It prints the TAP-style lines the host counts:
#   ok - DESC          not ok - DESC # WHY          # comment
# Every check returns 0 when it passed and 1 when it failed, so a scenario can stop
# early with `check ... || exit 1` when the rest would be meaningless (the non-zero
# exit counts as one more failure on the host).

BENCH_SIM_DEBUGFS=/sys/kernel/debug/mma845x_sim
# A subshell that runs checks beside another one sets BENCH_TMP_TAG: $$ is the same in
# both, and their temporary files must not be.
BENCH_PASSED=0
BENCH_FAILED=0

log() {
	printf '# %s\n' "$*"
}

# plan N: the number of checks this scenario runs, as a TAP plan line, printed before
# the first. The host fails a scenario that runs another number, so a check that a
# failed setup or an early exit skipped is still seen. Where the count depends on the
# part, the scenario adds it up from the parts it loads.
plan() {
	case $1 in
	'' | *[!0-9]*)
		not_ok "plan" "'$1' is not a number of checks"
		exit 1
		;;
	esac
	printf '1..%d\n' "$1"
}

ok() {
	BENCH_PASSED=$((BENCH_PASSED + 1))
	printf 'ok - %s\n' "$1"
	return 0
}

not_ok() {
	BENCH_FAILED=$((BENCH_FAILED + 1))
	# A newline inside WHY would start a line the host does not understand.
	printf 'not ok - %s # %s\n' "$1" "$(printf '%s' "$2" | tr '\n' ' ')"
	return 1
}

# Shows a failed command's output as comments, a few lines of it.
_bench_show_output() {
	sed -n '1,8s/^/#   /p' "$1"
}

check() {
	local _desc _out _rc
	_desc=$1
	shift
	_out=/tmp/.bench_check.$$${BENCH_TMP_TAG:-}
	"$@" >"$_out" 2>&1
	_rc=$?
	if [ "$_rc" -eq 0 ]; then
		rm -f "$_out"
		ok "$_desc"
		return 0
	fi
	_bench_show_output "$_out"
	rm -f "$_out"
	not_ok "$_desc" "exit $_rc from: $*"
}

check_fail() {
	local _desc _out _rc
	_desc=$1
	shift
	_out=/tmp/.bench_check.$$${BENCH_TMP_TAG:-}
	"$@" >"$_out" 2>&1
	_rc=$?
	rm -f "$_out"
	if [ "$_rc" -ne 0 ]; then
		ok "$_desc"
		return 0
	fi
	not_ok "$_desc" "expected failure, but it succeeded: $*"
}

check_eq() {
	if [ "$2" = "$3" ]; then
		ok "$1"
		return 0
	fi
	not_ok "$1" "expected '$2', got '$3'"
}

# True when every argument is a decimal number (integer, fraction or exponent form).
_bench_numeric() {
	local _n
	for _n in "$@"; do
		printf '%s\n' "$_n" | grep -Eq '^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$' ||
			return 1
	done
	return 0
}

check_near() {
	if ! _bench_numeric "$2" "$3" "$4"; then
		not_ok "$1" "not numbers: expected '$2', actual '$3', tolerance '$4'"
		return 1
	fi
	if awk -v e="$2" -v a="$3" -v t="$4" 'BEGIN { d = a - e; if (d < 0) d = -d; exit !(d <= t) }'; then
		ok "$1"
		return 0
	fi
	not_ok "$1" "expected $2 +/- $4, got $3 (off by $(awk -v e="$2" -v a="$3" 'BEGIN { print a - e }'))"
}

check_range() {
	if ! _bench_numeric "$2" "$3" "$4"; then
		not_ok "$1" "not numbers: range '$2'..'$3', actual '$4'"
		return 1
	fi
	if awk -v lo="$2" -v hi="$3" -v a="$4" 'BEGIN { exit !(a >= lo && a <= hi) }'; then
		ok "$1"
		return 0
	fi
	not_ok "$1" "expected $2..$3, got $4"
}

# ---------------------------------------------------------------- the chip model
sim_load() {
	local _out
	_out=/tmp/.bench_sim.$$
	if ! modprobe mma845x_sim "$@" >"$_out" 2>&1; then
		_bench_show_output "$_out"
		rm -f "$_out"
		not_ok "load mma845x_sim $*" "modprobe failed"
		return 1
	fi
	rm -f "$_out"
	if ! wait_for 5 test -e "$BENCH_SIM_DEBUGFS/0/info"; then
		not_ok "load mma845x_sim $*" "no $BENCH_SIM_DEBUGFS/0/info after loading"
		return 1
	fi
	log "mma845x_sim loaded: $*"
	return 0
}

sim_unload() {
	modprobe -r mma845x_sim
}

sim_path() {
	printf '%s\n' "$BENCH_SIM_DEBUGFS/$1/$2"
}

sim_set() {
	local _idx _file
	_idx=$1
	_file=$2
	shift 2
	# One write(2) call, so the model sees the whole value at once.
	printf '%s\n' "$*" >"$BENCH_SIM_DEBUGFS/$_idx/$_file"
}

sim_get() {
	cat "$BENCH_SIM_DEBUGFS/$1/$2"
}

# sim_counter, sim_info and sim_reg read the model with shell builtins only: no process
# start (several ms each under TCG) for what scenarios call hundreds of times.
sim_counter() {
	local _n _v
	while read -r _n _v; do
		[ "$_n" = "$2" ] && { printf '%s\n' "$_v"; return 0; }
	done <"$BENCH_SIM_DEBUGFS/$1/counters"
	return 1
}

sim_info() {
	local _line _kv
	while read -r _line; do
		for _kv in $_line; do
			case $_kv in "$2="*) printf '%s\n' "${_kv#*=}"; return 0 ;; esac
		done
	done <"$BENCH_SIM_DEBUGFS/$1/info"
	return 1
}

# Value of register REG (0xNN or decimal) from the model's side-effect-free dump, as a
# decimal number.
sim_reg() {
	local _want _r _v
	case $2 in
	0[xX][0-9a-fA-F] | 0[xX][0-9a-fA-F][0-9a-fA-F] | [0-9] | [1-9][0-9]) _want=$(($2)) ;;
	*) return 1 ;;
	esac
	while read -r _r _v; do
		if [ "$((${_r%:}))" -eq "$_want" ]; then
			echo "$((_v))"
			return 0
		fi
	done <"$BENCH_SIM_DEBUGFS/$1/regs"
	return 1
}

# ---------------------------------------------------------------- IIO
iio_dev_by_name() {
	local _dev
	for _dev in /sys/bus/iio/devices/iio:device*; do
		[ -e "$_dev/name" ] || continue
		if [ "$(cat "$_dev/name")" = "$1" ]; then
			printf '%s\n' "$_dev"
			return 0
		fi
	done
	return 1
}

# Mean of N reads of an integer sysfs attribute; fails on an unreadable value.
iio_mean() {
	local _i _sum _v
	_i=0
	_sum=0
	while [ "$_i" -lt "$2" ]; do
		read -r _v <"$1" || return 1
		case $_v in '' | *[!0-9-]*) return 1 ;; esac
		_sum=$((_sum + _v))
		_i=$((_i + 1))
	done
	awk -v s="$_sum" -v n="$2" 'BEGIN { printf "%.3f\n", s / n }'
}

# ---------------------------------------------------------------- helpers
# Debian's busybox awk is built without libm: no sqrt(), exp() or "^" with fractions.
# root(x) is Newton's square root, which needs only the four operations.
BENCH_AWK_ROOT='function root(x,   r, i) {
	if (x <= 0) return 0
	r = x < 1 ? 1 : x
	for (i = 0; i < 200 && r * r - x > x * 1e-12; i++) r = (r + x / r) / 2
	return r
}'

# calc FORMAT EXPR [name=value ...]: evaluates an awk expression (root() available).
calc() {
	local fmt=$1 expr=$2 vars= _kv
	shift 2
	for _kv in "$@"; do
		vars="$vars -v $_kv"
	done
	# shellcheck disable=SC2086 # each name=value is one word by construction
	awk $vars "$BENCH_AWK_ROOT"' BEGIN { printf "'"$fmt"'\n", '"$expr"' }'
}

wait_for() {
	local _tries
	_tries=$(awk -v s="$1" 'BEGIN { printf "%d", s * 10 }')
	shift
	while :; do
		"$@" >/dev/null 2>&1 && return 0
		[ "$_tries" -le 0 ] && return 1
		_tries=$((_tries - 1))
		sleep 0.1
	done
}

# The kernel log since this scenario sourced the library must carry no sign of trouble.
# Without the start mark (the ring buffer wrapped, or someone cleared it) nothing says
# what the scenario logged, so that fails too.
dmesg_clean() {
	local _out
	_out=/tmp/.bench_dmesg.$$
	if ! dmesg | grep -qF "$BENCH_DMESG_MARK"; then
		not_ok "$1" "the kernel log no longer holds the scenario's start mark"
		return 1
	fi
	dmesg | awk -v mark="$BENCH_DMESG_MARK" 'index($0, mark) { n = NR; lines = "" ; next }
		n { lines = lines $0 "\n" } END { printf "%s", lines }' |
		grep -E 'WARNING|BUG|Oops|Call Trace|general protection|Unable to handle' >"$_out"
	if [ ! -s "$_out" ]; then
		rm -f "$_out"
		ok "$1"
		return 0
	fi
	_bench_show_output "$_out"
	rm -f "$_out"
	not_ok "$1" "kernel log has warnings since the scenario started"
}

# Closes a scenario: a summary comment, and exit status 0 because the checks already
# carry the verdict (only an abort should make the exit status count).
bench_end() {
	log "$(basename "$0"): $BENCH_PASSED passed, $BENCH_FAILED failed"
	exit 0
}

BENCH_DMESG_MARK="mma845x-bench: start $$ $(basename "$0")"
printf '<6>%s\n' "$BENCH_DMESG_MARK" >/dev/kmsg 2>/dev/null
