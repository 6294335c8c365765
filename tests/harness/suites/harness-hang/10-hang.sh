# One check, then a hang: 1 passed; 2 failed (did not finish with 1 of 2 run, and the
# timeout).
. /bench/tests/lib/bench.sh
plan 2
ok "the check before the hang"
sleep 100000
ok "unreachable: the scenario hangs above"
bench_end
