# An abort after one check: 1 passed, and one failure naming the exit status and the
# two checks it skipped.
. /bench/tests/lib/bench.sh
plan 3
ok "first"
exit 3
