# Interrupt sources and their latch-and-clear rules (DRDY, FF_MT, TRANSIENT),
# routing to INT1/INT2, and the emulated lines: edge and level requests, the
# storm guard, and a trigger type that IPOL makes active at idle.
# irq_test stands in for a driver: a oneshot threaded handler that only counts.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/chipsim/common.inc
plan 50

A=0x1c
c() { sim_counter 0 "$1"; }
int_src() { rd $A 0x0c; }
src_has() { [ $(($(int_src) & $1)) -ne 0 ]; }
handled_at_least() { [ "$(c irq_test_handled)" -ge "$1" ]; }
at_least() { [ "$(c "$1")" -ge "$2" ]; } # COUNTER N

chip_load parts=8451 int_pins=3 || exit 1
sim_set 0 noise_ug_rthz 0 0
check "both pins have an irq" test "$(sim_info 0 int1_irq)" -gt 0 -a "$(sim_info 0 int2_irq)" -gt 0

# DRDY: latched until the data is read
standby_write $A 0x39 0x2d 0x01 0x2e 0x01
check "DRDY appears in INT_SOURCE" wait_for 3 src_has 1
# In standby no conversion can set SRC_DRDY again between the read and the check (at
# 1.56 Hz a starved guest took over 640 ms for that pair).
wr $A 0x2a 0x38
check_eq "standby keeps SRC_DRDY" 1 "$(int_src)"
burst $A 0x01 6 >/dev/null
check_eq "reading X/Y/Z cleared SRC_DRDY" 0 "$(int_src)"
standby_write $A 0x39 0x2d 0x00
check "a data sample is ready" wait_for 3 drdy $A
check_eq "a disabled source stays out of INT_SOURCE" 0 "$(int_src)"
check_eq "no consumer, no interrupts" "0 0" "$(c irqs_int1) $(c irqs_int2)"

# edge-falling on the default active-low line: one interrupt per assertion
standby_write $A 0x00 0x2d 0x01 0x2e 0x01
burst $A 0x01 6 >/dev/null
sim_set 0 reset_counters 1
check "irq_test takes edge-falling" sim_set 0 irq_test edge-falling
check_eq "irq_test reads back" edge-falling "$(sim_get 0 irq_test)"
wr $A 0x2a 0x29
check "the first sample interrupts" wait_for 3 handled_at_least 1
check "six more samples converted, none read" wait_samples 0 6
check_eq "an unread sample keeps the line low: no second edge" 1 "$(c irqs_int1)"
for n in 2 3; do
	burst $A 0x01 6 >/dev/null
	check "read, next sample: interrupt $n" wait_for 3 handled_at_least $n
done
check_eq "DRDY routed to INT1 never reached INT2" 0 "$(c irqs_int2)"
wr $A 0x2a 0

# level-low with a source nobody clears: the line re-fires on every unmask
sim_set 0 reset_counters 1
sim_set 0 irq_test level-low
wr $A 0x2a 0x29
check "an uncleared level line trips the storm guard" wait_for 5 at_least irq_storms 1
check "the oneshot thread ran on every re-fire" test "$(c irq_test_handled)" -ge 1000
check "one interrupt per fire, counted" test "$(c irqs_int1)" -ge "$(c irq_test_handled)"
check "every re-fire came from an unmask that found the line still low" at_least irq_left_asserted 1000
wr $A 0x2a 0
burst $A 0x01 6 >/dev/null
sim_set 0 irq_test none

# level-high while IPOL=0 and nothing enabled: active at idle
standby_write $A 0x00 0x2d 0x00
sim_set 0 reset_counters 1
sim_set 0 irq_test level-high
check_eq "level-high against IPOL=0 is counted as active at idle" 2 "$(c irq_idle_active)"
check "and storms" wait_for 5 at_least irq_storms 1
sim_set 0 irq_test none
wr $A 0x2c 0x02
idle0=$(c irq_idle_active)
n1=$(c irqs_int1)
sim_set 0 irq_test level-high
# The part is in standby: no clock to wait on. The model decides at the request
# whether the requested level is on the line (irq_idle_active); a line it finds
# inactive has nothing that could fire it later.
check_eq "with IPOL=1 level-high is not active at idle" "$idle0" "$(c irq_idle_active)"
check_eq "and quiet" "$n1" "$(c irqs_int1)"
sim_set 0 irq_test none

# routing to INT2
standby_write $A 0x00 0x2c 0x00 0x2d 0x01 0x2e 0x00
burst $A 0x01 6 >/dev/null
sim_set 0 reset_counters 1
sim_set 0 irq_test edge-falling
wr $A 0x2a 0x29
check "CTRL_REG5=0 routes DRDY to INT2" wait_for 3 at_least irqs_int2 1
check_eq "and not to INT1" 0 "$(c irqs_int1)"
sim_set 0 irq_test none

# freefall/motion: motion above 1.008 g on Z, latched until FF_MT_SRC is read
standby_write $A 0x19 0x2d 0x04 0x2e 0x04 0x15 0xe0 0x17 0x10 0x18 0x00
check "20 samples at 1 g" wait_samples 0 20
check_eq "1 g is below a 1.008 g motion threshold" 0 "$(rd $A 0x16)"
sim_set 0 orientation 0 0 1500000
check "1.5 g on Z raises FF_MT" wait_for 3 src_has 4
sim_set 0 orientation +Z
check "10 samples back at 1 g" wait_samples 0 10
check_eq "FF_MT_SRC latched EA and ZHE" $((0xa0)) "$(rd $A 0x16)"
check_eq "reading FF_MT_SRC cleared it" 0 "$(rd $A 0x16)"
check_eq "and SRC_FF_MT in INT_SOURCE" 0 "$(int_src)"
sim_set 0 orientation 0 0 -1500000
check "-1.5 g on Z raises FF_MT" wait_for 3 src_has 4
check_eq "ZHP marks the negative direction" $((0xb0)) "$(rd $A 0x16)"
sim_set 0 orientation 0 0 0
standby_write $A 0x00 0x15 0xb8 0x17 0x03 0x18 250
# at 100 Hz in normal mode the debounce counts one step per sample: 250 of them are
# 2.5 s, where a starved debug guest took 1.2 s from activation to its read.
# Activation restarts the count, so a try whose read came too late is run again.
freefall_early() {
	for _try in 1 2 3; do
		wr $A 0x2a 0 && rd $A 0x16 >/dev/null || return 1
		_ff0=$(c samples_generated)
		wr $A 0x2a 0x19 || return 1
		wait_samples 0 30 || return 1
		ff_src=$(rd $A 0x16) || return 1
		ff_seen=$(($(c samples_generated) - _ff0))
		[ "$ff_seen" -ge 250 ] || return 0
	done
	echo "# every try read after the debounce had run out" >&2
	return 1
}
check "30 samples into the debounce" freefall_early
check "freefall needs 250 samples of debounce: nothing after $ff_seen" \
	test "$ff_src" -eq 0 -a "$ff_seen" -lt 250
check "freefall (all axes below 0.189 g) after the debounce" wait_for 5 src_has 4
check_eq "freefall sets EA" $((0x80)) "$(rd $A 0x16)"
standby_write $A 0x00 0x18 40
rd $A 0x16 >/dev/null
wr $A 0x2a 0x29
check "at 12.5 Hz the debounce steps every 20 ms: 40 counts within 10 samples" \
	wait_for 2.5 src_has 4
sim_set 0 orientation +Z

# transient: high-passed, so only the step passes
standby_write $A 0x19 0x15 0x00 0x2d 0x20 0x2e 0x20 0x1d 0x18 0x1f 0x08 0x20 0x00
check "20 samples of static 1 g" wait_samples 0 20
check_eq "static 1 g is no transient" 0 "$(rd $A 0x1e)"
sim_set 0 orientation 0 0 2000000
check "a 1 g step on Z is a transient" wait_for 3 src_has 32
check_eq "TRANSIENT_SRC: EA and ZTRANSE" $((0x60)) "$(rd $A 0x1e)"
# at 100 Hz the 4 Hz cutoff keeps 0.8 of the step per sample: below the 0.5 g
# threshold after 4 samples, so after 50 nothing can latch again
check "50 samples for the step to decay" wait_samples 0 50
rd $A 0x1e >/dev/null
check "20 more samples" wait_samples 0 20
check_eq "once the step has decayed nothing new latches" 0 "$(rd $A 0x1e)"
standby_write $A 0x19 0x1d 0x19
check "10 samples with the filter bypassed" wait_samples 0 10
rd $A 0x1e >/dev/null
check "with HPF_BYP static gravity keeps re-latching" wait_for 3 src_has 32

sim_set 0 irq_test level-low
check "unloading while active with a requested line" sim_unload
dmesg_clean "no kernel warnings"
bench_end
