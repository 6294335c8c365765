# Mainline's 2 s runtime autosuspend, with runtime PM left to the driver. Its raw read
# polls STATUS before it resumes the device. This asserts what the part does while
# suspended and after, and says in # lines what mainline made of it.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
plan 14

part=8451
cpg=$(part_counts_per_g "$part" 2)

# quick_autosuspend: mainline's 2 s autosuspend delay is checked, then shortened to
# 200 ms until the suspend is seen: what follows depends on the suspend, not its delay.
quick_autosuspend() {
	check_eq "mainline's autosuspend delay is 2 s" 2000 "$(cat "${rpm%/*}/autosuspend_delay_ms")"
	echo 200 >"${rpm%/*}/autosuspend_delay_ms"
}

log "shared rails: suspend is standby, the part keeps power"
MAINLINE_RPM=auto
mainline_attach "$part" || { sim_unload; exit 1; }
sigma=$(sim_sigma_counts 0 "$part" 2 4)
tol=$(calc %.1f '5 * s + 1' s="$sigma") # one sample, 5 sigma
rpm=/sys/bus/i2c/devices/$MAINLINE_CLIENT/power/runtime_status
sim_set 0 orientation +Z
dev_write in_accel_x_calibbias 20
# A raw read resumes the part and waits for a fresh conversion, so the output registers
# hold a sample with the offset in them before the suspend: on a slow guest the 2 s
# delay may have run out before the write, and then nothing converted after it.
read -r _ <"$MAINLINE_DEV/in_accel_x_raw"
quick_autosuspend
check "the driver autosuspends within 4 s" wait_for 4 grep -qx suspended "$rpm"
echo 2000 >"${rpm%/*}/autosuspend_delay_ms"
check_eq "suspended: the part is in standby (CTRL_REG1 ACTIVE = 0)" 0 $(($(sim_reg 0 0x2a) & 1))
check_eq "suspended: OFF_X keeps 20 (the rails stayed on)" 20 "$(sim_reg 0 0x2f)"
# Turned while in standby: the part converts nothing, so its output registers keep
# the sample from before (X near 0 g + 20 OFF LSB = 160 counts).
sim_set 0 orientation +X
msb=$(sim_reg 0 0x01)
lsb=$(sim_reg 0 0x02)
held=$(((((msb << 8) | lsb) ^ 0x8000) - 0x8000))
check_near "standby: OUT_X still holds the pre-suspend sample (counts)" 160 $((held / 4)) "$tol"
first=$(cat "$MAINLINE_DEV/in_accel_x_raw" 2>&1)
log "mainline's first read after the autosuspend returned '$first': STATUS.ZYXDR was still set, so it resumed and read a fresh sample"
check_eq "the read resumed the device" active "$(cat "$rpm")"
read -r _ <"$MAINLINE_DEV/in_accel_x_raw"
check_near "after the resume the part converts again: X reads +1 g + 20 OFF LSB" $((cpg + 160)) \
	"$(cat "$MAINLINE_DEV/in_accel_x_raw")" "$tol"
mainline_detach

log "switched rails: suspend cuts the part's power"
MAINLINE_BOARD=switched-supplies
mainline_attach "$part" || { sim_unload; exit 1; }
rpm=/sys/bus/i2c/devices/$MAINLINE_CLIENT/power/runtime_status
dev_write in_accel_x_calibbias 20
quick_autosuspend
check "the driver autosuspends within 4 s" wait_for 4 grep -qx suspended "$rpm"
echo 2000 >"${rpm%/*}/autosuspend_delay_ms"
check_eq "suspended: the part sees both rails off" "vdd=0 vddio=0" "$(sim_get 0 supply_test)"
sim_set 0 reset_counters 1
first=$(cat "$MAINLINE_DEV/in_accel_x_raw" 2>&1)
log "mainline's read while the rails are off: '$first' ($(sim_counter 0 transfers) transfer(s)): it polls STATUS before resuming, and the unpowered part NAKs"
check_eq "the unpowered part returned no data byte" 0 "$(sim_counter 0 bytes_read)"
log "runtime status after that read: $(cat "$rpm")"
echo on >"/sys/bus/i2c/devices/$MAINLINE_CLIENT/power/control"
check_eq "forcing runtime PM on powers the part again" "vdd=1 vddio=1" "$(sim_get 0 supply_test)"
check_eq "after that power cycle OFF_X is at its reset value 0" 0 "$(sim_reg 0 0x2f)"
log "mainline now reports calibbias $(dev_read in_accel_x_calibbias) (read back from the part): the calibration is gone"
mainline_detach
unset MAINLINE_BOARD MAINLINE_RPM
dmesg_clean "no kernel warnings"
bench_end
