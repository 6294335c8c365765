# A check that vanished: 3 planned, 2 run, a clean exit. The host counts 2 passed and
# one failure for the shortfall.
. /bench/tests/lib/bench.sh
plan 3
ok "first"
ok "second"
bench_end
