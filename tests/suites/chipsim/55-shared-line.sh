# Two parts' INT1 on one line (shared_line=1), as a board ties two open-drain
# outputs together: the line is low while either part pulls it (a wired-OR of
# the active-low interrupt), push-pull outputs fighting are counted, and the
# host's view of the line (irq_while_masked, irq_left_asserted) is counted.
# irq_test on both parts stands in for two drivers sharing the interrupt.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/chipsim/common.inc
plan 44

A=0x1c
B=0x1d
c() { sim_counter "$1" "$2"; } # PART COUNTER
at_least() { [ "$(c "$1" "$2")" -ge "$3" ]; } # PART COUNTER N
# level: the level the host sees on line 0 (the lines file: "0 virq=.. level=L ...")
level() {
	while read -r _hw _virq _lvl _; do
		[ "$_hw" = 0 ] && { echo "${_lvl#level=}"; return 0; }
	done <"$BENCH_SIM_DEBUGFS/lines"
	return 1
}
level_is() { [ "$(level)" = "$1" ]; }
# motion on Z above 1.008 g, latched (ELE) until FF_MT_SRC is read, on INT1;
# CTRL_REG3=$2 (1: open drain, 0: push-pull)
setup() { # ADDR CTRL3
	standby_write "$1" 0x19 0x2c "$2" 0x2d 0x04 0x2e 0x04 0x15 0xe0 0x17 0x10 0x18 0x00
}
# assert PART ADDR: a 1.5 g jolt latches the part's motion source
assert() {
	sim_set "$1" orientation 0 0 1500000
	wait_for 3 src_has "$2" 4
	_r=$?
	sim_set "$1" orientation +Z
	return $_r
}
# release ADDR: reading FF_MT_SRC clears the latch and the pin
release() {
	rd "$1" 0x16 >/dev/null
}
src_has() { [ $(($(rd "$1" 0x0c) & $2)) -ne 0 ]; } # ADDR BITS
fires() { c 0 irqs_int1; }

chip_load parts=8451,8451 addrs=$A,$B shared_line=1 || exit 1
sim_set 0 noise_ug_rthz 0 0
sim_set 1 noise_ug_rthz 0 0
i0=$(sim_info 0 int1_irq)
check "part 0's INT1 has an irq" test "$i0" -gt 0
check_eq "part 1's INT1 is the same interrupt" "$i0" "$(sim_info 1 int1_irq)"
check "the lines file shows both pins on line 0" grep -q '^0 .*pins=0.INT1=h,1.INT1=h$' "$BENCH_SIM_DEBUGFS/lines"

# wired-OR truth table, both open drain, an edge-falling handler on each part
setup $A 0x01
setup $B 0x01
sim_set 0 reset_counters 1
sim_set 1 reset_counters 1
check "irq_test shares the line: part 0" sim_set 0 irq_test edge-falling
check "irq_test shares the line: part 1" sim_set 1 irq_test edge-falling
check_eq "neither part asserting: the pull-up holds the line high" 1 "$(level)"
check "part 0 asserts" assert 0 $A
check_eq "part 0 asserting pulls the line low" 0 "$(level)"
check "and fires the line" wait_for 3 at_least 0 irqs_int1 1
check "both handlers ran" wait_for 3 at_least 1 irq_test_handled 1
check "part 1 asserting as well" assert 1 $B
release $A
check_eq "part 0 released, part 1 still holds the line low" 0 "$(level)"
release $B
check "both released: the line is high again" wait_for 3 level_is 1
check_eq "one falling edge for the overlapping assertions" 1 "$(fires)"
check_eq "every part on the line counts its deliveries" 1 "$(c 1 irqs_int1)"
check "part 1 alone asserting fires the line" assert 1 $B
check "a second edge" wait_for 3 at_least 0 irqs_int1 2
release $B
check "released again" wait_for 3 level_is 1
n=$(fires)
sleep 0.3
check_eq "neither asserting leaves the line idle" "$n" "$(fires)"
check_eq "open drain never fights" "0 0" "$(c 0 irq_line_contention) $(c 1 irq_line_contention)"
check_eq "an edge line that is never masked: nothing while masked" "0 0" \
	"$(c 0 irq_while_masked) $(c 1 irq_while_masked)"
check_eq "and an edge is never left asserted" "0 0" \
	"$(c 0 irq_left_asserted) $(c 1 irq_left_asserted)"
check_eq "the line was never active at idle" "0 0" "$(c 0 irq_idle_active) $(c 1 irq_idle_active)"

# level-low with part 0's handler holding the line masked for 5 s (room for the
# i2c-tools calls below under a loaded host)
sim_set 1 irq_test none
sim_set 0 irq_test none
sim_set 0 irq_test_hold_ms 5000
check_eq "irq_test_hold_ms reads back" 5000 "$(sim_get 0 irq_test_hold_ms)"
sim_set 0 irq_test level-low
sim_set 1 irq_test level-low
sim_set 0 reset_counters 1
sim_set 1 reset_counters 1
assert 0 $A
check "part 0 fires the level line" wait_for 3 at_least 0 irqs_int1 1
check "part 1's handler ran" wait_for 3 at_least 1 irq_test_handled 1
# the delivery masked the line; part 0's thread holds it masked
release $A
check "part 0 cleared while masked: the line went high" wait_for 3 level_is 1
check "part 1 asserting while the line is masked is counted" assert 1 $B
check_eq "once, on both parts" "1 1" "$(c 0 irq_while_masked) $(c 1 irq_while_masked)"
check "on unmask the line is still low: left asserted" wait_for 8 at_least 0 irq_left_asserted 1
release $B
check "released" wait_for 3 level_is 1
sim_set 0 irq_test none
sim_set 1 irq_test none
sim_set 0 irq_test_hold_ms 0
sim_set 0 reset_counters 1
sim_set 0 irq_test level-low
sim_set 0 irq_test_hold_ms 3000
assert 0 $A
check "a cleared source" wait_for 3 at_least 0 irqs_int1 1
release $A
check "the line is high before the thread returns" wait_for 3 level_is 1
check "the thread returned" wait_for 6 at_least 0 irq_test_handled 1
check "and the line is unmasked" wait_for 3 grep -q '^0 .* masked=0 ' "$BENCH_SIM_DEBUGFS/lines"
check_eq "not left asserted" 0 "$(c 0 irq_left_asserted)"
check_eq "nothing raised while masked" 0 "$(c 0 irq_while_masked)"
sim_set 0 irq_test none
sim_set 0 irq_test_hold_ms 0

# push-pull outputs driving opposite levels
setup $A 0x00
setup $B 0x00
sim_set 0 reset_counters 1
sim_set 1 reset_counters 1
check_eq "two push-pull outputs at rest agree" "0 0" \
	"$(c 0 irq_line_contention) $(c 1 irq_line_contention)"
assert 0 $A
check_eq "part 0 pulling low against part 1 driving high is contention" "1 1" \
	"$(c 0 irq_line_contention) $(c 1 irq_line_contention)"
check_eq "the low level wins" 0 "$(level)"
release $A
setup $B 0x01
assert 0 $A
check_eq "push-pull low against an open drain at rest: no contention" 1 "$(c 0 irq_line_contention)"
release $A
setup $A 0x01
setup $B 0x00
assert 0 $A
check_eq "open drain pulling low against push-pull high is contention too" 2 "$(c 0 irq_line_contention)"
release $A

check "unloading with a shared line" sim_unload
dmesg_clean "no kernel warnings"
bench_end
