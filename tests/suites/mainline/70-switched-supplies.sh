# On a board where vdd/vddio are the part's own switchable rails, mainline's probe
# runtime-suspends the device before its autosuspend delay is set (pm_runtime_enable()
# comes before pm_runtime_use_autosuspend()), which cuts the rails; its resume restores
# only CTRL_REG1. This asserts what the part holds after that power cycle.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
plan 9

part=8451
MAINLINE_BOARD=switched-supplies
sim_load parts="$part" addrs=0x1c nak_errno=5 || exit 1
sim_set 0 reset_counters 1
modprobe mma8452
if ! wait_for 3 iio_dev_by_name "mma$part"; then
	not_ok "mainline probes with switched supplies" "no IIO device"
	sim_unload
	exit 1
fi
MAINLINE_DEV=$(iio_dev_by_name "mma$part")
MAINLINE_CLIENT=$(sim_info 0 client)
echo on >"/sys/bus/i2c/devices/$MAINLINE_CLIENT/power/control"
check_range "the rails were cut and restored during probe (power_cycles)" 1 10 "$(sim_counter 0 power_cycles)"
check_range "mainline wrote TRANSIENT_THS (0x1f) before the cut" 1 10 "$(sim_counter 0 writes_0x1f)"
log "mainline wrote TRANSIENT_THS=0x7f, CTRL_REG4, CTRL_REG5 before its probe-time suspend; the resume rewrote only CTRL_REG1"
check_eq "TRANSIENT_THS is back at its reset value 0 after the power cycle" 0 "$(sim_reg 0 0x1f)"
check_eq "CTRL_REG5 is back at 0: every interrupt source routed to INT2" 0 "$(sim_reg 0 0x2e)"
check_eq "CTRL_REG1 holds what the resume wrote: 50 Hz, active" $((0x21)) "$(sim_reg 0 0x2a)"

# With DRDY routed to the unwired INT2, a data-ready trigger sees no interrupt on INT1.
num=${MAINLINE_DEV##*iio:device}
dev_write trigger/current_trigger "mma$part-dev$num"
for el in in_accel_x_en in_accel_y_en in_accel_z_en; do
	dev_write "scan_elements/$el" 1
done
sim_set 0 reset_counters 1
dev_write buffer/enable 1
sleep 1
check_eq "DRDY is enabled in CTRL_REG4" 1 $(($(sim_reg 0 0x2d) & 1))
check_eq "CTRL_REG5 routes DRDY to INT2" 0 $(($(sim_reg 0 0x2e) & 1))
check_eq "so INT1 stays quiet for a second at 50 Hz" 0 "$(sim_counter 0 irqs_int1)"
dev_write buffer/enable 0
mainline_detach
dmesg_clean "no kernel warnings"
bench_end
