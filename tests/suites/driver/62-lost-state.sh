# Power lost behind the driver's back while nothing reads raw values. A running
# buffer (FIFO and data-ready trigger) notices its interrupts stop, replays the
# configuration (calibbias included) and goes on. With only an event armed nothing
# polls the part: a loss nobody reports is found by the next access, and one the
# supply reports (an under-voltage notification) at once.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/driver/common.inc

plan 36

loss_logged_after() { [ "$(losses_logged)" -gt "$1" ]; } # COUNT-BEFORE

drv_up mma8451 parts=8451 || exit 1
sim_set 0 noise_ug_rthz 0 0
put in_accel_sampling_frequency 100
put in_accel_z_calibbias 32
z=$(attr in_accel_z_raw)
check_eq "z is 1 g plus 32/512 g" $((4096 + 32 * 8)) "$z"
enable_scan
configured=$(cfg_regs)

for mode in fifo trigger; do
	buffer_source $mode
	check "$mode: capture starts" put buffer/enable 1
	check "$mode: 100 conversions" wait_samples 0 100
	before=$(attr buffer/data_available)
	check_range "$mode: capture runs before the loss" 50 100000 "$before"
	# what the buffer holds now was taken before the loss: leave it out
	dd if="/dev/$(basename "$DEV")" of=/dev/null bs=$((before * 16)) count=1 2>/dev/null
	logged=$(losses_logged)
	sim_set 0 power_loss 1
	# The part converts nothing between the loss and the replay, so the model's
	# count after the driver has said so is what the buffer can have gained since.
	check "$mode: the driver finds and logs the loss" wait_for 10 loss_logged_after "$logged"
	check "$mode: 200 conversions after the replay" wait_samples 0 200
	check "$mode: capture stops" put buffer/enable 0
	after=$(attr buffer/data_available)
	log "$mode: $before scans before the loss, $after after it"
	# all 200, less what may still sit in the part: one FIFO watermark (32)
	check_range "$mode: capture went on after the power loss" 168 100000 "$after"
	check_eq "$mode: OFF_Z is back in the part" 32 "$(sim_reg 0 0x31)"
	rm -f /tmp/lost.bin
	[ "$after" -gt 0 ] && dd if="/dev/$(basename "$DEV")" of=/tmp/lost.bin bs=$((after * 16)) count=1 2>/dev/null
	set -- $(scan_stats /tmp/lost.bin 2)
	log "$mode: stats $*"
	# a few scans may have left before the loss; none without the calibbias after it
	check_eq "$mode: z is 1 g plus calibbias in every scan after the loss" "$z $z" "${6:-} ${7:-}"
	check_eq "$mode: every configuration register restored" "$configured" "$(cfg_regs)"
done

# an armed transient event after a power loss
E=$DEV/events
T=$EV_TRACE
ev_probe_on
put events/in_accel_mag_rising_value 8
put events/in_accel_mag_rising_period 0.02
check "event: transient x on" put events/in_accel_x_mag_rising_en 1
check "event: 50 conversions armed" wait_samples 0 50
# 1000 conversions at 100 Hz are 10 s of the part's clock, a poll's time many times over
transfers=$(sim_counter 0 transfers)
check "event: 1000 conversions armed, the board still" wait_samples 0 1000
check_eq "event: no bus transfer while armed and still" 0 \
	$(($(sim_counter 0 transfers) - transfers))
logged=$(losses_logged)
sim_set 0 power_loss 1
check_eq "event: an unreported loss: the next raw read is right" "$z" "$(attr in_accel_z_raw)"
check "event: ... and that read found and logged the loss" loss_logged_after "$logged"
check "event: 10 conversions after the replay" wait_samples 0 10
: >"$T/trace"
sim_set 0 orientation +X
check "event: the transient fired after the power loss" \
	wait_for 5 grep -q 'code=0x101010300000000' "$T/trace"
check_eq "event: OFF_Z is back in the part" 32 "$(sim_reg 0 0x31)"
sim_set 0 orientation +Z
check "event: 50 conversions back at +Z" wait_samples 0 50
logged=$(losses_logged)
sim_set 0 power_loss 2
check "event: a loss the supply reports is found without an access" \
	wait_for 10 loss_logged_after "$logged"
check "event: 10 conversions after that replay" wait_samples 0 10
: >"$T/trace"
sim_set 0 orientation +X
check "event: the transient fired after the reported loss" \
	wait_for 5 grep -q 'code=0x101010300000000' "$T/trace"
put events/in_accel_x_mag_rising_en 0
ev_probe_off
sim_set 0 orientation +Z
check_eq "no write while active" 0 "$(violations)"
drv_down
dmesg_clean "dmesg clean"
bench_end
