# A setup that fails prints its own `not ok`: the chip model refuses a part it does not
# model, sim_load says so, and the scenario stops. 0 passed; 2 failed: that line, and
# the exit with the check it skipped.
. /bench/tests/lib/bench.sh
plan 2
sim_load parts=9999 || exit 1
ok "unreachable: the model loaded a part it does not model"
bench_end
