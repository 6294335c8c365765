# A part that stays deaf after its software reset: the probe gives up within its
# polls, says so and leaves no device behind; a bind once the part's resets are
# short again works.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 8
D=/sys/bus/i2c/drivers/mma845x
# 400 ms deaf, against the driver's 20 polls of 1 to 1.5 ms
if sim_load parts=8451 reset_busy_us=400000; then
	client=$(sim_info 0 client)
	if modprobe "$DRV_MODULE"; then
		ok "the driver loads with the probe failing"
	else
		not_ok "the driver loads with the probe failing" "modprobe failed"
	fi
	check_eq "the part was reset once" 1 "$(sim_counter 0 resets)"
	check "the probe said why" sh -c "dmesg | grep -q '$client.*no answer after software reset'"
	check_fail "no IIO device for the refused part" iio_dev_by_name mma8451
	check_fail "the client is not bound" test -e "$D/$client"
	# a part that recovers: its next reset is short, as a healthy part's
	echo 1000 >/sys/module/mma845x_sim/parameters/reset_busy_us
	check "a bind after the part recovered" wait_for 5 sh -c "echo $client > $D/bind"
	check "and its device appears" wait_for 5 iio_dev_by_name mma8451
	drv_down
else
	not_ok "setup" "the chip model did not load"
fi
dmesg_clean "dmesg clean"
bench_end
