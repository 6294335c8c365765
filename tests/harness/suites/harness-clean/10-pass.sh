# Two checks planned, two run: 2 passed, 0 failed, exit status 0.
. /bench/tests/lib/bench.sh
plan 2
ok "first"
check "true passes" true
bench_end
