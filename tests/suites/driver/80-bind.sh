# 50 unbind/bind cycles while the buffer captures (data-ready and FIFO in turn),
# module removal during capture, buffer disable during capture, and an unbind with
# an event armed, after which the rebound device must still runtime suspend.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 13

D=/sys/bus/i2c/drivers/mma845x

# capturing IRQS: irqs_int1 has moved past IRQS; 500 polls 10 ms apart (5 s or more)
# through counter, which reads the model with shell builtins.
capturing() {
	_n=0
	while [ "$(counter irqs_int1)" -le "$1" ]; do
		[ $_n -ge 500 ] && return 1
		sleep 0.01
		_n=$((_n + 1))
	done
}
drv_up mma8451 parts=8451 || exit 1
client=$(sim_info 0 client)
sim_set 0 noise_ug_rthz 0 0

good=0
i=0
while [ $i -lt 50 ]; do
	DEV=$(iio_dev_by_name mma8451) || break
	enable_scan || break
	[ $((i % 2)) = 1 ] && echo >"$DEV/trigger/current_trigger"
	echo 800 >"$DEV/in_accel_sampling_frequency"
	irqs=$(counter irqs_int1)
	echo 1 >"$DEV/buffer/enable" || break
	# unbind once the capture is live: the part has interrupted the driver since the
	# enable (data-ready or FIFO watermark), within 5 s or the loop stops short of 50
	capturing "$irqs" || break
	echo "$client" >"$D/unbind" || break
	echo "$client" >"$D/bind" || break
	wait_for 5 iio_dev_by_name mma8451 || break
	good=$((good + 1))
	i=$((i + 1))
done
check_eq "50 unbind/bind cycles during capture" 50 $good
DEV=$(iio_dev_by_name mma8451)
check_eq "the device works after them" 4096 "$(attr in_accel_z_raw)"

enable_scan
echo 1 >"$DEV/buffer/enable"
sleep 0.1
# Nothing holds the module while the buffer runs from sysfs with no reader: removal
# unbinds the device, which stops the capture on the way out.
check "module removal during capture goes through" modprobe -r mma845x_i2c
check_fail "the device is gone" iio_dev_by_name mma8451
modprobe mma845x_i2c
wait_for 5 iio_dev_by_name mma8451
DEV=$(iio_dev_by_name mma8451)
enable_scan
check "buffer enable again" sh -c "echo 1 > $DEV/buffer/enable"
sleep 0.2
check "buffer disable during capture" sh -c "echo 0 > $DEV/buffer/enable"
check_range "the capture holds samples" 1 100000 "$(cat "$DEV/buffer/data_available")"

# An armed event keeps the part measuring (a runtime PM reference); unbinding must
# give that back, or the rebound device never suspends.
pm=/sys/bus/i2c/devices/$client/power
check "event armed before the unbind" put events/in_accel_x_mag_rising_en 1
echo "$client" >"$D/unbind"
echo "$client" >"$D/bind"
wait_for 5 iio_dev_by_name mma8451
DEV=$(iio_dev_by_name mma8451)
check_eq "rebound: no event armed" 0 "$(attr events/in_accel_x_mag_rising_en)"
echo 200 >"$pm/autosuspend_delay_ms"
attr in_accel_z_raw >/dev/null
check "rebound: the device runtime suspends" wait_for 6 grep -qx suspended "$pm/runtime_status"
check_eq "no write while active" 0 "$(violations)"
drv_down
check "all unloaded" sh -c '! grep -q "^mma845x_core " /proc/modules'
dmesg_clean "dmesg clean"
bench_end
