# The guest library's checks really fail: each is run once the failing way in a
# subshell and its output must be a `not ok` line.
. /bench/tests/lib/bench.sh
plan 30

# Runs a library call in a subshell; prints its first result line (comments skipped).
first_line() {
	(eval "$1") 2>&1 | grep -v '^#' | head -n 1
}

expect_not_ok() {
	line=$(first_line "$2")
	case $line in
	"not ok - "*) ok "$1" ;;
	*) not_ok "$1" "got: $line" ;;
	esac
}
expect_ok() {
	line=$(first_line "$2")
	case $line in
	"ok - "*) ok "$1" ;;
	*) not_ok "$1" "got: $line" ;;
	esac
}

expect_ok "check passes on exit 0" 'check x true'
expect_not_ok "check fails on exit 1" 'check x false'
expect_ok "check_fail passes on exit 1" 'check_fail x false'
expect_not_ok "check_fail fails on exit 0" 'check_fail x true'
expect_ok "check_eq passes on equal strings" 'check_eq x abc abc'
expect_not_ok "check_eq fails on different strings" 'check_eq x abc abd'
expect_ok "check_near passes inside the tolerance" 'check_near x 100 102.5 3'
expect_not_ok "check_near fails outside the tolerance" 'check_near x 100 103.5 3'
expect_not_ok "check_near fails below the tolerance" 'check_near x 100 96 3'
expect_not_ok "check_near fails on an empty value" 'check_near x 0 "" 3'
expect_not_ok "check_near fails on text" 'check_near x 0 abc 3'
expect_ok "check_range passes inside" 'check_range x -5 5 -5'
expect_not_ok "check_range fails outside" 'check_range x -5 5 5.01'
expect_not_ok "check_range fails on text" 'check_range x -5 5 none'
expect_not_ok "not_ok prints not ok" 'not_ok x why'
expect_not_ok "plan refuses a count that is not a number" 'plan 3x'
check_eq "plan prints the TAP plan line" "1..12" "$(plan 12)"

# Exit statuses follow the verdict.
(check x false) >/dev/null
check_eq "a failed check returns 1" 1 "$?"
(check_near x 1 1 0) >/dev/null
check_eq "a passed check returns 0" 0 "$?"

check "wait_for succeeds when the condition holds" wait_for 1 true
start=$(cut -d' ' -f1 /proc/uptime)
wait_for 0.5 false
rc=$?
end=$(cut -d' ' -f1 /proc/uptime)
check_eq "wait_for fails when the condition never holds" 1 "$rc"
check_range "wait_for 0.5 gives up after about half a second" 0.4 3 \
	"$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')"

check_eq "calc evaluates with variables" 7.50 "$(calc %.2f 'a * b' a=2.5 b=3)"
check_eq "root(2) to 9 places" 1.414213562 "$(calc %.9f 'root(2)')"
check_eq "root of a small number" 0.0300 "$(calc %.4f 'root(0.0009)')"
check_eq "root(0) is 0" 0 "$(calc %d 'root(0)')"

echo 1234 >/tmp/lib-mean
check_eq "iio_mean of a constant" 1234.000 "$(iio_mean /tmp/lib-mean 5)"
echo oops >/tmp/lib-mean
check_fail "iio_mean rejects a non-number" iio_mean /tmp/lib-mean 2

# dmesg_clean must see a warning logged after the scenario started.
expect_ok "dmesg_clean passes on a clean log" 'dmesg_clean x'
printf '<4>WARNING: bench library self-test, not a real problem\n' >/dev/kmsg
expect_not_ok "dmesg_clean fails after a WARNING" 'dmesg_clean x'
bench_end
