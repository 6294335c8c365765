# Two parts whose device-tree interrupts name the same line: the chip model wires
# both INT1 pins to that one line, both drivers share the interrupt (open drain),
# and a capture on one part interrupts both handlers without a spurious report.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc
plan 19

cnt() { sim_counter "$1" "$2"; } # PART COUNTER
bound() { test -e "/sys/bus/i2c/devices/$(sim_info "$1" client)/driver"; } # PART
dev_of() { # PART: the IIO device of the part's client
	for _d in /sys/bus/i2c/devices/"$(sim_info "$1" client)"/iio:device*; do
		[ -e "$_d/name" ] && { echo "$_d"; return 0; }
	done
	return 1
}
suspended() { # PART
	read -r _s <"/sys/bus/i2c/devices/$(sim_info "$1" client)/power/runtime_status" &&
		[ "$_s" = suspended ]
}
never_unhandled() {
	_l=$(dmesg | awk -v mark="$BENCH_DMESG_MARK" 'index($0, mark) { n = NR; next } n')
	[ -n "$_l" ] && ! printf '%s\n' "$_l" | grep -q -e 'nobody cared' -e 'Disabling IRQ'
}

sim_load || exit 1
check_eq "two 8451 from the tree" "8451 8451" "$(sim_info 0 part) $(sim_info 1 part)"
irq=$(sim_info 0 int1_irq)
check_range "part 0's INT1 has an interrupt" 1 100000 "$irq"
check_eq "part 1's INT1 is the same interrupt" "$irq" "$(sim_info 1 int1_irq)"
check "the model's line 12 carries both pins" \
	grep -q '^12 .*pins=0.INT1=[hlz],1.INT1=[hlz]$' "$BENCH_SIM_DEBUGFS/lines"
modprobe "$DRV_MODULE"
check "part 0's client binds" wait_for 5 bound 0
check "part 1's client binds" wait_for 5 bound 1
line=$(grep "^ *$irq:" /proc/interrupts)
log "$line"
# holds CLIENT: the interrupt's /proc/interrupts line is the model's line 12, level,
# with CLIENT among its handlers (in the order the drivers probed)
holds() { echo "$line" | grep "mma845x-sim *12 *Level " | grep -q -w "$1"; }
check "part 0's driver holds it, on line 12, level" holds "$(sim_info 0 client)"
check "part 1's driver shares it" holds "$(sim_info 1 client)"
DEV=$(dev_of 0) || exit 1
wake
check_eq "part 0: open drain, active low (PP_OD=1, IPOL=0)" 1 "$(sim_reg 0 0x2c)"
check_eq "part 1: open drain, active low (PP_OD=1, IPOL=0)" 1 "$(sim_reg 1 0x2c)"
sim_set 0 reset_counters 1
sim_set 1 reset_counters 1

# part 0 alone captures (common.inc's capture counts part 0's samples): every
# delivery of the line reaches both handlers
enable_scan
# part 1 converts until its driver's autosuspend (2 s after its probe) puts it in standby
check "part 1 idles before the capture" wait_for 10 suspended 1
s1=$(cnt 1 samples_generated)
check "part 0 captures through the data-ready interrupt" capture 1 /tmp/a.bin
set -- $(scan_stats /tmp/a.bin 2)
check_range "part 0's samples arrived" 50 "$CAP_GENERATED" "$1"
n0=$(cnt 0 irqs_int1)
check_range "the line fired for them" 50 100000 "$n0"
check_eq "part 1 counts the same deliveries of the shared line" "$n0" "$(cnt 1 irqs_int1)"
check_eq "part 1 made no sample meanwhile" 0 $(($(cnt 1 samples_generated) - s1))
check_eq "no storm, no contention" "0 0 0 0" \
	"$(cnt 0 irq_storms) $(cnt 1 irq_storms) $(cnt 0 irq_line_contention) $(cnt 1 irq_line_contention)"
check "the kernel never found the line unhandled" never_unhandled
drv_down
dmesg_clean "dmesg clean"
bench_end
