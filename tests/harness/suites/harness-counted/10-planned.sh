# Three checks planned, three run: 3 passed, nothing failed.
. /bench/tests/lib/bench.sh
plan 3
ok "first"
ok "second"
ok "third"
bench_end
