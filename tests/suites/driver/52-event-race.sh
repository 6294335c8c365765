# Two first enables of an event at once, from two processes, while the part is
# runtime suspended: both enables hold, and once both are off again the part
# autosuspends (no runtime PM reference is left behind).
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 32

drv_up mma8451 parts=8451 || exit 1
E=$DEV/events
pm=/sys/bus/i2c/devices/$(sim_info 0 client)/power
echo 200 >"$pm/autosuspend_delay_ms"
suspended() {
	grep -qx suspended "$pm/runtime_status"
}
usage() {
	cat "$pm/runtime_usage" 2>/dev/null || echo n/a
}

round=1
while [ $round -le 5 ]; do
	check "round $round: suspended before the enables" wait_for 5 suspended
	echo 1 >"$E/in_accel_x_mag_rising_en" &
	echo 1 >"$E/in_accel_y_mag_rising_en" &
	wait
	check_eq "round $round: both transient enables read 1" "1 1" \
		"$(cat "$E/in_accel_x_mag_rising_en") $(cat "$E/in_accel_y_mag_rising_en")"
	# TRANSIENT_CFG: ELE (0x10), YTEFE (0x04), XTEFE (0x02)
	check_eq "round $round: the part has both axes armed" 22 "$(sim_reg 0 0x1d)"
	check_eq "round $round: the part is awake while armed" active "$(cat "$pm/runtime_status")"
	echo 0 >"$E/in_accel_x_mag_rising_en" &
	echo 0 >"$E/in_accel_y_mag_rising_en" &
	wait
	check_eq "round $round: both read 0 again" "0 0" \
		"$(cat "$E/in_accel_x_mag_rising_en") $(cat "$E/in_accel_y_mag_rising_en")"
	check "round $round: the part autosuspends once nothing is armed (usage $(usage))" wait_for 5 suspended
	round=$((round + 1))
done
echo 2000 >"$pm/autosuspend_delay_ms"
check_eq "no write while active" 0 "$(violations)"
drv_down
dmesg_clean "dmesg clean"
bench_end
