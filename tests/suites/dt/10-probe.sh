# The generic overlay on the bench board: the chip model builds its part from the
# overlay's node, the i2c core instantiates the client, and the driver binds to it
# by its OF modalias with Debian's mma8452 blacklisted, as Documentation/devicetree.md
# tells a user to do. Then: the interrupt, the supplies, mount-matrix and label.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 31

node=/proc/device-tree/mma845x-sim/i2c/accelerometer@1c
check "the overlay's node is in the booted tree" test -e "$node/compatible"
sim_load || exit 1
client=$(sim_info 0 client)
check_eq "the model made its part from the node: an 8451" 8451 "$(sim_info 0 part)"
check_eq "at the node's address" 0x1c "$(sim_info 0 addr)"
check "the i2c core instantiated the client from the node" \
	test "$(readlink -f "/sys/bus/i2c/devices/$client/of_node")" = "$(readlink -f "$node")"
read -r modalias <"/sys/bus/i2c/devices/$client/modalias"
check_eq "the client's modalias is the OF one" "of:NaccelerometerT(null)Cfsl,mma8451" "$modalias"

check "without a blacklist the modalias would load Debian's mma8452 too" \
	grep -q "^alias of:N\\*T\\*Cfsl,mma8451 mma8452\$" "/lib/modules/$(uname -r)/modules.alias"
mkdir -p /etc/modprobe.d
echo "blacklist mma8452" >/etc/modprobe.d/mma845x.conf
check "modprobe by the modalias" modprobe "$modalias"
check "the client binds to mma845x" wait_for 5 test -e "/sys/bus/i2c/devices/$client/driver"
check_eq "bound to mma845x, by of_match" mma845x \
	"$(basename "$(readlink "/sys/bus/i2c/devices/$client/driver")")"
check_fail "Debian's mma8452, blacklisted, is not loaded" test -e /sys/module/mma8452
check "an IIO device appears" wait_for 5 iio_dev_by_name mma8451
DEV=$(iio_dev_by_name mma8451) || exit 1

check_eq "label from the overlay" accel-main "$(attr label)"
check_eq "in_accel_mount_matrix from the overlay" "0, -1, 0; 1, 0, 0; 0, 0, 1" \
	"$(attr in_accel_mount_matrix)"
iio_info >/tmp/iio_info.txt 2>&1
check "iio_info shows the device with the overlay's label" \
	sh -c "grep -A12 'mma8451' /tmp/iio_info.txt | grep -q 'label.*accel-main'"

# the interrupt: the overlay's line 12 of &gpio is the model's INT1 of part 0
irq=$(sim_info 0 int1_irq)
check_range "INT1 is wired to a virtual interrupt" 1 100000 "$irq"
line=$(grep "^ *$irq:" /proc/interrupts)
log "$line"
check "the driver holds it on the model's controller, line 12, level" \
	sh -c "echo '$line' | grep -q 'mma845x-sim *12 *Level'"
check_eq "every source routed to INT1" 1 $(($(sim_reg 0 0x2e) & 1))
check_eq "active low (IPOL=0), as IRQ_TYPE_LEVEL_LOW says" 0 $(($(sim_reg 0 0x2c) & 2))
enable_scan
i0=$(sim_counter 0 irqs_int1)
check "a buffer capture through the data-ready interrupt" capture 1 /tmp/dt.bin
set -- $(scan_stats /tmp/dt.bin 2)
check_range "samples arrived" 50 "$CAP_GENERATED" "$1"
check_range "each came on INT1" 50 100000 $(($(sim_counter 0 irqs_int1) - i0))
check_eq "nothing on INT2" 0 "$(sim_counter 0 irqs_int2)"

# the supplies: the overlay's vdd-supply and vddio-supply are the model's two rails
for rail in sim-3v3 sim-1v8; do
	dir=$(grep -l "^$rail\$" /sys/class/regulator/*/name | head -n 1)
	dir=${dir%/name}
	check_eq "$rail: one user, the driver" 1 "$(cat "$dir/num_users")"
done
# Idle, the driver's runtime suspend cuts both rails, which powers the part off;
# a read switches them on again and the part comes back from its power-on reset.
rail_is() { # NODE STATE: the model's record of a rail, "on=1" or "on=0"
	cat "$BENCH_SIM_DEBUGFS/rails" | grep -q "^$1 $2 "
}
cycles0=$(sim_counter 0 power_cycles)
for rail in rail-3v3 rail-1v8; do
	check "$rail: off once the driver suspends" wait_for 8 rail_is "$rail" on=0
done
check "a raw read works after the suspend" attr in_accel_z_raw
for rail in rail-3v3 rail-1v8; do
	check "$rail: on again for the read" rail_is "$rail" on=1
	log "$(cat "$BENCH_SIM_DEBUGFS/rails" | grep "^$rail ")"
done
check_eq "the part went through one power cycle" $((cycles0 + 1)) "$(sim_counter 0 power_cycles)"
dmesg_clean "probe from the device tree"
drv_down
