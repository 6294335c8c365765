# With a device-tree board the tree describes the parts: parameters that would
# describe them too are refused with a message, and nothing is left loaded.
. /bench/tests/lib/bench.sh

plan 8

check_fail "parts= beside the device tree is refused" modprobe mma845x_sim parts=8452
check "the error says why" sh -c 'dmesg | grep -q "the device tree describes the parts"'
check_fail "nothing stays loaded" test -e /sys/module/mma845x_sim
check_fail "label= is refused too" modprobe mma845x_sim label=other
# and the board still comes up afterwards, then goes away whole
sim_load || exit 1
check_eq "the board's part is there" 8451 "$(sim_info 0 part)"
sim_unload
check_fail "unloaded: no adapter left" grep -qx mma845x-sim /sys/bus/i2c/devices/*/name
check "and loads again" sim_load
sim_unload
dmesg_clean "refusals"
