# wakeup-source: with an event armed and the device allowed to wake the system, system
# sleep leaves the part powered and measuring, masks only its data interrupts and arms
# its line with enable_irq_wake(); its line fires during the sleep and the event
# reaches the reader.
# With wakeup disabled from sysfs, or without the property, sleep cuts the supplies as
# in 65-sleep. The sleep is the PM core's device test mode, as there.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

T=$EV_TRACE
plan 20
# fires_in_sleep IRQ: hard interrupts of line IRQ between the end of the devices'
# suspend and the start of their resume, from the power and irq tracepoints in one
# trace.
fires_in_sleep() {
	awk -v irq="irq=$1 " '/suspend_resume: dpm_suspend\[[0-9]+\] end/ { asleep = 1; next }
	     /suspend_resume: dpm_resume\[[0-9]+\] begin/ { asleep = 0; next }
	     asleep && /irq_handler_entry:/ && index($0, irq) { n++ }
	     END { print n + 0 }' "$T/trace"
}

# events_from_sleep: events pushed from the end of the devices' suspend to the end of
# the thaw: during the sleep where the handler thread may preempt the test delay (7.x),
# at the resume where it cannot (6.1).
events_from_sleep() {
	awk '/suspend_resume: dpm_suspend\[[0-9]+\] end/ { on = 1; next }
	     /suspend_resume: thaw_processes\[[0-9]+\] end/ { on = 0; next }
	     on && /mma845x_ev:/ { n++ }
	     END { print n + 0 }' "$T/trace"
}

# arm_event: the transient event on x at 100 Hz, from a vibration well over its 0.5 g
# threshold, so it keeps firing for as long as the part measures.
arm_event() {
	put in_accel_sampling_frequency 100
	put events/in_accel_mag_rising_value 8
	put events/in_accel_mag_rising_period 0.02
	put events/in_accel_x_mag_rising_en 1
}

wakeup=""
if drv_up mma8451 parts=8451 wakeup_source=1; then
	pm=/sys/bus/i2c/devices/$(sim_info 0 client)/power
	read -r wakeup <"$pm/wakeup" || wakeup=missing
	check_eq "wakeup-source: power/wakeup reads enabled" enabled "$wakeup"
	ev_probe_on
	irq=$(sim_info 0 int1_irq)
	echo 1 >"$T/events/power/suspend_resume/enable"
	echo 1 >"$T/events/irq/irq_handler_entry/enable"
	arm_event
	sim_set 0 vibration "800000 10000"
	ctrl4=$(sim_reg 0 0x2d)
	cycles=$(sim_counter 0 power_cycles)
	made=$(sim_counter 0 samples_generated)
	: >"$T/trace"
	check "wakeup-source: system sleep ($SLEEP_MODE, device test) returns" sleep_test
	check_eq "wakeup-source: the line was armed for wake once" 1 "$(counter irq_wake_enables)"
	check_eq "wakeup-source: and disarmed on resume" 1 "$(counter irq_wake_disables)"
	check_eq "wakeup-source: the supplies stayed on" "$cycles" "$(sim_counter 0 power_cycles)"
	# 100 Hz through the 1 s of sleep, less what TCG on a loaded host slips
	check_range "wakeup-source: the part measured through the sleep" $((made + 50)) 100000000 \
		"$(sim_counter 0 samples_generated)"
	n=$(fires_in_sleep "$irq")
	log "wakeup-source: line $irq fired $n times while the devices slept"
	check_range "wakeup-source: the armed line fired during the sleep" 1 100000 "$n"
	check_range "wakeup-source: its event reached the reader as the system resumed" 1 100000 \
		"$(events_from_sleep)"
	check_eq "wakeup-source: CTRL_REG4 as before the sleep" "$ctrl4" "$(sim_reg 0 0x2d)"
	: >"$T/trace"
	check "wakeup-source: events still fire after resume" \
		wait_for 5 grep -q 'mma845x_ev:' "$T/trace"

	# The user's choice in sysfs wins over the property.
	echo disabled >"$pm/wakeup"
	wakes=$(counter irq_wake_enables)
	cycles=$(sim_counter 0 power_cycles)
	: >"$T/trace"
	check "wakeup disabled: system sleep returns" sleep_test
	check_eq "wakeup disabled: the line stayed quiet during the sleep" 0 "$(fires_in_sleep "$irq")"
	check_eq "wakeup disabled: the line was not armed for wake" "$wakes" "$(counter irq_wake_enables)"
	check_range "wakeup disabled: the supplies were cut" $((cycles + 1)) 1000 \
		"$(sim_counter 0 power_cycles)"
	check_eq "wakeup disabled: CTRL_REG4 restored" "$ctrl4" "$(sim_reg 0 0x2d)"
	sim_set 0 vibration "0 0"
	put events/in_accel_x_mag_rising_en 0
	echo 0 >"$T/events/power/suspend_resume/enable"
	echo 0 >"$T/events/irq/irq_handler_entry/enable"
	ev_probe_off
	drv_down
fi

if drv_up mma8451 parts=8451; then
	pm=/sys/bus/i2c/devices/$(sim_info 0 client)/power
	wakeup=absent
	[ -e "$pm/wakeup" ] && read -r wakeup <"$pm/wakeup"
	check_range "no wakeup-source: power/wakeup absent or disabled ($wakeup)" 1 1 \
		"$(case $wakeup in absent | disabled) echo 1 ;; *) echo 0 ;; esac)"
	arm_event
	cycles=$(sim_counter 0 power_cycles)
	check "no wakeup-source: system sleep returns" sleep_test
	check_eq "no wakeup-source: the line was not armed for wake" 0 "$(counter irq_wake_enables)"
	check_range "no wakeup-source: the supplies were cut" $((cycles + 1)) 1000 \
		"$(sim_counter 0 power_cycles)"
	put events/in_accel_x_mag_rising_en 0
	drv_down
fi
dmesg_clean "dmesg clean"
bench_end
