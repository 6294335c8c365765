# The interrupt wiring a board may have: the line's trigger type from firmware
# (none, level low or high, edge falling or rising) and a push-pull or open-drain
# output. Each captures at 800 Hz through the data-ready trigger and the FIFO and
# raises an event, with IPOL matching the line and no stall, storm or idle-active
# line, and on a level line no unmask that finds the handler's own source still set.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 105

T=$EV_TRACE

# wiring TYPE OD IPOL: IPOL is what CTRL_REG3 bit 1 must read
wiring() {
	type=$1 od=$2 ipol=$3 w="$1/$([ "$2" = 1 ] && echo open-drain || echo push-pull)"
	drv_up mma8451 parts=8451 irq_type=$type drive_open_drain=$od || return 1
	sim_set 0 noise_ug_rthz 0 0
	put in_accel_sampling_frequency 800
	# The part powers up with IPOL=0 and the line's level is then wrong until the
	# driver writes CTRL_REG3: keep it powered, and count from the configured state.
	pm=/sys/bus/i2c/devices/$(sim_info 0 client)/power
	echo 60000 >"$pm/autosuspend_delay_ms"
	wake
	sim_set 0 reset_counters 1
	ctrl3=$(sim_reg 0 0x2c)
	check_eq "$w: CTRL_REG3 IPOL $ipol, PP_OD $od" $((ipol * 2 + od)) "$ctrl3"
	enable_scan
	for mode in trigger fifo; do
		buffer_source $mode
		capture 2 /tmp/w.bin
		set -- $(scan_stats /tmp/w.bin 2)
		log "$w $mode: $1 scans of $CAP_GENERATED generated, irqs $(counter irqs_int1) left_asserted $(counter irq_left_asserted) while_masked $(counter irq_while_masked)"
		# A stalled line stops the capture for good. Under TCG on a loaded host the
		# data-ready trigger misses samples (they are counted as overruns), so a
		# quarter of what was made, and no gap of half a second.
		check_range "$w $mode: scans arrived" $((CAP_GENERATED / 4)) "$CAP_GENERATED" "${1:-0}"
		check_range "$w $mode: the capture did not stall" 0 500000 "${10:-1000000}"
		check_eq "$w $mode: z is 1 g in every scan" "4096 4096" "${6:-} ${7:-}"
	done
	ev_probe_on
	i0=$(counter irqs_int1) la0=$(counter irq_left_asserted) wm0=$(counter irq_while_masked)
	put in_accel_sampling_frequency 100
	put events/in_accel_mag_rising_value 8
	put events/in_accel_mag_rising_period 0.02
	put events/in_accel_x_mag_rising_en 1
	sleep 0.3
	: >"$T/trace"
	sim_set 0 orientation +X
	check "$w: the transient event fired" wait_for 5 grep -q 'code=0x101010300000000' "$T/trace"
	log "$w events: irqs $(($(counter irqs_int1) - i0)) left_asserted $(($(counter irq_left_asserted) - la0)) while_masked $(($(counter irq_while_masked) - wm0))"
	sim_set 0 orientation +Z
	put events/in_accel_x_mag_rising_en 0
	ev_probe_off
	check_eq "$w: no interrupt storm" 0 "$(counter irq_storms)"
	check_eq "$w: the line was never active at idle" 0 "$(counter irq_idle_active)"
	check_eq "$w: no write while active" 0 "$(violations)"
	# A level line the handler masked comes back unmasked still active only when a
	# source asserted anew while it was masked (each mode enables one source, and the
	# handler clears the one it was called for); a handler that leaves its source
	# set is left asserted without that. Edge lines are never left asserted.
	case $type in none | level-*)
		check "$w: every unmask that found the line active followed a new assertion while masked" \
			test "$(counter irq_left_asserted)" -le "$(counter irq_while_masked)" ;;
	esac
	echo 2000 >"$pm/autosuspend_delay_ms"
	drv_down
}

wiring none 0 0
wiring level-low 0 0
wiring level-high 0 1
wiring edge-falling 0 0
wiring edge-rising 0 1
wiring level-low 1 0
wiring edge-falling 1 0
# open drain active high: the part pulls the line low at rest and lets the pull-up
# raise it when asserted
wiring level-high 1 1
wiring edge-rising 1 1
dmesg_clean "dmesg clean"
bench_end
