# More checks than planned: 2 passed, and one failure for the surplus.
. /bench/tests/lib/bench.sh
plan 1
ok "first"
ok "one too many"
bench_end
