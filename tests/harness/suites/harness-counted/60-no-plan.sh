# No plan in a suite that requires one: 1 passed, 1 failed.
. /bench/tests/lib/bench.sh
ok "the only check"
bench_end
