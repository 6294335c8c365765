# Software reset (not acknowledged, deaf for reset_busy_us, then defaults),
# power_loss, the vdd/vddio regulators and their consumer mapping, clients
# made by the module (software node) or through new_device.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/chipsim/common.inc
plan 42

A=0x1c
setup_regs() {
	standby_write $A 0x19 0x0e 0x01 0x2f 0x05 0x2d 0x01
}
at_defaults() { # what setup_regs changed is back at its default
	[ "$(sim_reg 0 0x2a) $(sim_reg 0 0x0e) $(sim_reg 0 0x2f) $(sim_reg 0 0x2d) $(sim_reg 0 0x2b)" = "0 0 0 0 0" ]
}

# 3 s deaf: the read after the RST write must land inside it, and on the debug kernel
# beside other guests one came more than 400 ms after the write.
chip_load parts=8451 reset_busy_us=3000000 || exit 1
setup_regs
check_fail "the RST write is not acknowledged" wr $A 0x2b 0x40
check_fail "the part NAKs during reset_busy_us" rd $A 0x0d
check_eq "resets counts it" 1 "$(sim_counter 0 resets)"
check "the part answers again afterwards" wait_for 6 rd $A 0x0d
check "every changed register is back at its default" at_defaults
check_eq "RST cleared itself" 0 "$(rd $A 0x2b)"
check_eq "no data after reset: standby" 0 "$(rd $A 0x0b)"
sim_unload

chip_load parts=8451 || exit 1
setup_regs
check_fail "default reset: the write NAKs" wr $A 0x2b 0x40
sleep 0.05
check_eq "after 50 ms (model: 1 ms deaf) WHO_AM_I answers" 26 "$(rd $A 0x0d)"
check "defaults after the default reset" at_defaults

setup_regs
wr $A 0x2a 0x00
wr $A 0x09 0x40
check "power_loss takes 1" sim_set 0 power_loss 1
check "power_loss restores the defaults" at_defaults
check_eq "power_loss cleared F_SETUP" 0 "$(rd $A 0x09)"
check_eq "power_cycles counts it" 1 "$(sim_counter 0 power_cycles)"
check_fail "power_loss refuses 0" sim_set 0 power_loss 0
check_eq "a refused power_loss changed nothing" 1 "$(sim_counter 0 power_cycles)"
check_fail "supply_test needs a client the module made" sim_set 0 supply_test vdd 0
bus=$BUS
check "new_device makes a client on the adapter" sh -c "echo mma8451 0x1c > /sys/bus/i2c/devices/i2c-$bus/new_device"
check_eq "the client has the given name" mma8451 "$(cat /sys/bus/i2c/devices/$bus-001c/name)"
check "delete_device removes it" sh -c "echo 0x1c > /sys/bus/i2c/devices/i2c-$bus/delete_device"
sim_unload

# clients made by the module, with their software node and supplies
modprobe mma845x_sim parts=8451,8452 addrs=0x1c,0x1d int_pins=3,2 label=board-accel \
	mount_matrix=0,1,0,1,0,0,0,0,-1 || exit 1
wait_for 5 test -e "$(sim_path 1 info)"
BUS=$(sim_info 0 bus)
c0=$(sim_info 0 client)
c1=$(sim_info 1 client)
check_eq "client 0 is named after the bus and address" "$BUS-001c" "$c0"
check_eq "client 0 has its I2C id" mma8451 "$(cat /sys/bus/i2c/devices/$c0/name)"
check_eq "client 1 has its I2C id" mma8452 "$(cat /sys/bus/i2c/devices/$c1/name)"
check "client 0 carries a software node" test -e "/sys/bus/i2c/devices/$c0/software_node"
check_eq "int_pins=2 leaves INT1 unwired" 0 "$(sim_info 1 int1_irq)"
check "and gives INT2 an irq" test "$(sim_info 1 int2_irq)" -gt 0
reg_by_name() {
	for r in /sys/class/regulator/regulator.*; do
		[ "$(cat "$r/name")" = "$1" ] && echo "$r" && return 0
	done
	return 1
}
vdd=$(reg_by_name mma845x-sim.0-vdd)
vddio=$(reg_by_name mma845x-sim.0-vddio)
check "both supplies of part 0 are registered" test -n "$vdd" -a -n "$vddio"
check_eq "vdd is on at boot" enabled "$(cat "$vdd/state")"
check "supply_test takes the client's vdd" sim_set 0 supply_test vdd 1
check_eq "the consumer mapping found it: one user" 1 "$(cat "$vdd/num_users")"
standby_write $A 0x19 0x0e 0x01
pc=$(sim_counter 0 power_cycles)
check "vdd off through the consumer" sim_set 0 supply_test vdd 0
check_eq "regulator state follows" disabled "$(cat "$vdd/state")"
check_fail "with vdd off the part NAKs" rd $A 0x0d
check_eq "part 1 on its own supplies still answers" 42 "$(rd 0x1d 0x0d)"
sim_set 0 supply_test vdd 1
check_eq "vdd on again: the part answers" 26 "$(rd $A 0x0d)"
check_eq "and powered up at its defaults" "0 0" "$(rd $A 0x2a) $(rd $A 0x0e)"
check_eq "power_cycles counted the cycle" $((pc + 1)) "$(sim_counter 0 power_cycles)"
sim_set 0 supply_test vddio 0
check_fail "vddio off alone also silences it" rd $A 0x0d
check_fail "supply_test refuses an unknown supply" sim_set 0 supply_test vbat 0
check "rmmod while the model holds a supply" sim_unload
check "nothing is left of the regulators" sh -c '! grep -l mma845x-sim /sys/class/regulator/*/name'
dmesg_clean "no kernel warnings"
bench_end
