# STANDBY/ACTIVE write rules, the violation counter, burst reads with the
# parts' auto-increment (normal and F_READ), burst writes, transfer counters.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/chipsim/common.inc
plan 40

A=0x1c
viol() { sim_counter 0 active_write_violations; }

chip_load parts=8451 || exit 1
sim_set 0 noise_ug_rthz 0 0

wr $A 0x2a 0x39
check_eq "SYSMOD reads WAKE while active" 1 "$(rd $A 0x0b)"
wr $A 0x0e 0x01
check_eq "XYZ_DATA_CFG write while active is ignored" 0 "$(rd $A 0x0e)"
check_eq "... and counted as a violation" 1 "$(viol)"
wr $A 0x2f 0x05
check_eq "OFF_X write while active is ignored" 0 "$(rd $A 0x2f)"
check_eq "... and counted" 2 "$(viol)"
wr $A 0x2a 0x3b
check_eq "CTRL_REG1 keeps DR/F_READ while active" $((0x39)) "$(rd $A 0x2a)"
check_eq "... and counts the attempt" 3 "$(viol)"
wr $A 0x2b 0x02
check_eq "CTRL_REG2.MODS cannot change while active" 0 "$(rd $A 0x2b)"
check_eq "... counted" 4 "$(viol)"
wr $A 0x2d 0x01
check_eq "CTRL_REG4 cannot change while active" 0 "$(rd $A 0x2d)"
wr $A 0x09 0x40
check_eq "the FIFO may be switched on while active" $((0x40)) "$(rd $A 0x09)"
wr $A 0x09 0x80
check_eq "but not from circular straight to fill" $((0x40)) "$(rd $A 0x09)"
wr $A 0x09 0x00
check_eq "and may be switched off while active" 0 "$(rd $A 0x09)"
check_eq "violations so far: 6" 6 "$(viol)"
wr $A 0x2a 0x38
check_eq "clearing ACTIVE alone is no violation" 6 "$(viol)"
check_eq "SYSMOD reads STANDBY" 0 "$(rd $A 0x0b)"
check_eq "standby kept DR=1.56 Hz" $((0x38)) "$(rd $A 0x2a)"
wr $A 0x2a 0x39
wr $A 0x2a 0x00
check_eq "writing 0 while active is the standby transition, taken whole" "0 6" "$(rd $A 0x2a) $(viol)"
wr $A 0x2a 0x38
wr $A 0x0e 0x01
wr $A 0x2f 0x05
check_eq "XYZ_DATA_CFG takes a write in standby" 1 "$(rd $A 0x0e)"
check_eq "OFF_X takes a write in standby" 5 "$(rd $A 0x2f)"
wr $A 0x0d 0x00
check_eq "WHO_AM_I ignores writes" $((0x1a)) "$(rd $A 0x0d)"
check_eq "no violation in standby" 6 "$(viol)"
check_eq "writes_0x0e counts both writes" 2 "$(sim_counter 0 writes_0x0e)"
check_eq "writes_0x2a counts CTRL_REG1 writes" 6 "$(sim_counter 0 writes_0x2a)"

# burst reads, FIFO off: STATUS X Y Z, then the address wraps to STATUS
standby_write $A 0x19 0x0e 0x00 0x2f 0x00
check "a sample arrives at 100 Hz" wait_for 5 drdy $A
set -- $(burst $A 0x00 8)
check_eq "burst from 0x00 returns 8 bytes" 8 $#
check "STATUS has ZYXDR before the read" test $(($1 & 8)) -ne 0
check_eq "burst X/Y/Z at +Z, 2 g" "0 0 4096" "$(s14 $2 $3 14) $(s14 $4 $5 14) $(s14 $6 $7 14)"
check_eq "the address wrapped to STATUS, now clear" 0 "$8"

standby_write $A 0x1b
check "a sample arrives with F_READ" wait_for 5 drdy $A
set -- $(burst $A 0x00 6)
check_eq "F_READ burst: STATUS, X/Y/Z MSB, STATUS, X MSB" "0 0 64 0 0" "$2 $3 $4 $5 $6"
set -- $(burst $A 0x31 3)
check_eq "after OFF_Z the address goes to WHO_AM_I" "0 26 0" "$*"

wr $A 0x2a 0x00
i2ctransfer -y "$BUS" w4@$A 0x2f 0x01 0x02 0xfd
check_eq "burst write fills OFF_X..OFF_Z" "1 2 253" "$(burst $A 0x2f 3)"
check_eq "writes_0x31 counted the burst" 1 "$(sim_counter 0 writes_0x31)"

sim_set 0 reset_counters 1
rd $A 0x0d >/dev/null
check_eq "one read: one transfer" 1 "$(sim_counter 0 transfers)"
check_eq "one read: one byte written (the address)" 1 "$(sim_counter 0 bytes_written)"
check_eq "one read: one byte read" 1 "$(sim_counter 0 bytes_read)"
check_eq "reset_counters dropped writes_0x2a" "" "$(grep writes_0x2a "$(sim_path 0 counters)")"
check_fail "reset_counters takes only 1" sim_set 0 reset_counters 2
sim_unload
dmesg_clean "no kernel warnings"
bench_end
