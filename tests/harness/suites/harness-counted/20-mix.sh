# A failed check among passed ones: 3 passed, 1 failed.
. /bench/tests/lib/bench.sh
plan 4
ok "first"
check "true passes" true
check "false fails, as this self-test wants" false
ok "last"
bench_end
