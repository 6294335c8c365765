# Probe: each part by its id, a WHO_AM_I that differs from the match (warned, and
# the match trusted, as firmware naming a fallback part expects), the interrupt pin
# from interrupt-names, a part without interrupt, and a client made by hand.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 38

for part in 8451 8452 8453; do
	drv_up mma$part parts=$part || exit 1
	# read at once: a runtime suspend and resume 2 s later resets it again
	check_eq "$part: software reset at probe" 1 "$(sim_counter 0 resets)"
	check "$part: in_accel_x_raw reads" attr in_accel_x_raw
	check_range "$part: z reads about +1 g" 0.9 1.1 \
		"$(awk -v r="$(attr in_accel_z_raw)" -v s="$(attr in_accel_scale)" 'BEGIN { print r * s / 9.80665 }')"
	check_eq "$part: bound to the mma845x driver" mma845x \
		"$(basename "$(readlink "/sys/bus/i2c/devices/$(sim_info 0 client)/driver")")"
	check_eq "$part: every source routed to INT1" 1 $(($(sim_reg 0 0x2e) & 1))
	check_eq "$part: active-low push-pull line (IPOL=0, PP_OD=0)" 0 "$(sim_reg 0 0x2c)"
	check_eq "$part: no write while active" 0 "$(violations)"
	drv_down
done

# another part behind the matched id: the 8452's 12 bits, left-justified, read
# as the 8451's 14 give the same acceleration at the 8451's scale
sim_load parts=8452 client_names=mma8451 || exit 1
modprobe "$DRV_MODULE"
check "8452 matched as mma8451: an IIO device named by the match" \
	wait_for 5 iio_dev_by_name mma8451
DEV=$(iio_dev_by_name mma8451)
check "the warning names both WHO_AM_I values" \
	sh -c 'dmesg | grep -q "WHO_AM_I is 0x2a, not mma8451.s 0x1a: going on as mma8451"'
check_range "8452 as mma8451: z reads about +1 g" 0.9 1.1 \
	"$(awk -v r="$(attr in_accel_z_raw)" -v s="$(attr in_accel_scale)" 'BEGIN { print r * s / 9.80665 }')"
check_fail "8452 as mma8451: no FIFO offered, since the part has none" \
	test -e "$DEV/buffer/hwfifo_enabled"
drv_down

# INT2 by interrupt-names
drv_up mma8451 parts=8451 int_pins=2 || exit 1
check_eq "INT2: every source routed to INT2" 0 $(($(sim_reg 0 0x2e) & 1))
enable_scan
check "INT2: capture runs" capture 1 /tmp/int2.bin
set -- $(scan_stats /tmp/int2.bin 2)
# the driver's default rate is 100 Hz; what arrived is bounded by what the model
# made, not by the nominal second, which a loaded host stretches
check_rate "INT2: the part converted" 100 1
check_range "INT2: samples arrived" 50 "$CAP_GENERATED" "$1"
check_range "INT2: on the INT2 line" 50 1000 "$(sim_counter 0 irqs_int2)"
check_eq "INT2: nothing on INT1" 0 "$(sim_counter 0 irqs_int1)"
drv_down

# no interrupt wired: raw reads only, no events, no FIFO mode
drv_up mma8451 parts=8451 int_pins=0 || exit 1
check "no IRQ: raw reads work" attr in_accel_z_raw
check_fail "no IRQ: no events" test -e "$DEV/events/in_accel_x_mag_rising_en"
check_fail "no IRQ: no data-ready trigger" test -e "/sys/bus/iio/devices/trigger0"
enable_scan
check_fail "no IRQ: buffer without a trigger refused" sh -c "echo 1 > $DEV/buffer/enable"
drv_down

# a client made through new_device has no software node: defaults everywhere
sim_load instantiate=0 parts=8453 || exit 1
modprobe "$DRV_MODULE"
echo mma8453 0x1c >"/sys/bus/i2c/devices/i2c-$(sim_info 0 bus)/new_device"
check "new_device: the driver binds" wait_for 5 iio_dev_by_name mma8453
DEV=$(iio_dev_by_name mma8453)
check "new_device: raw reads work" attr in_accel_z_raw
echo 0x1c >"/sys/bus/i2c/devices/i2c-$(sim_info 0 bus)/delete_device"
drv_down
dmesg_clean "dmesg clean"
bench_end
