# Buffered capture at 800 Hz for 10 s, through the data-ready trigger and through
# the 8451Q FIFO: the samples arrive with the right values and times, and every
# sample the model made is either in the buffer or reported lost.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 37

SECONDS_RUN=10

# check_capture MODE FILE SHIFT COUNTS_PER_G: the model ran noise-free and flat.
check_capture() {
	stats=$(scan_stats "$2" "$3")
	set -- "$1" $stats "$4"
	mode=$1 n=$2
	if [ $# -ne 12 ]; then
		not_ok "$mode: the capture parses" "stats: '$stats'"
		return 1
	fi
	lost=$((CAP_GENERATED - n))
	log "$mode: $n scans of $CAP_GENERATED generated ($lost missing; model: $CAP_OVERWRITTEN overwritten, $CAP_UNREAD unread, $CAP_UNWATCHED unwatched), overruns reported $CAP_OVERRUNS; stats: $*"
	# Every sample the model made is in the buffer or counted lost by the model, but for
	# those at the stop that no counter sees: the sample in the registers when the
	# interrupt went off and one read as the buffer stopped (2), with 2 of margin (the
	# FIFO's remainder is drained at the stop, Documentation/driver.md). However slow
	# the kernel is to start, the samples made before count as unwatched. Seen: 0 or 1
	# uncounted, on a Debian and on the debug kernel.
	slack=4
	counted=$((CAP_OVERWRITTEN + CAP_UNREAD + CAP_UNWATCHED))
	check_range "$mode: every sample is in the buffer or counted lost by the model ($counted, slack $slack)" \
		$((CAP_GENERATED - counted - slack)) "$CAP_GENERATED" "$n"
	check_rate "$mode" 800 $SECONDS_RUN
	check_range "$mode: no more scans than samples" 1 "$CAP_GENERATED" "$n"
	check_eq "$mode: x is 0 in every scan" "0 0" "$3 $4"
	check_eq "$mode: y is 0 in every scan" "0 0" "$5 $6"
	check_eq "$mode: z is 1 g in every scan" "${12} ${12}" "$7 $8"
	# The mean spacing is the span over n - 1 gaps. The span holds 1250 us for each gap,
	# each sample lost inside it (all lost ones but the unwatched and the slack, which
	# lie outside) and each conversion the model skipped while the guest stalled; 25 us
	# (2 %) is the timestamps' own spread, as with nothing lost.
	outside=$((CAP_UNWATCHED + slack))
	inside_min=$((lost > outside ? lost - outside : 0))
	inside_max=$((lost > 0 ? lost + CAP_SLIPPED : CAP_SLIPPED))
	gaps=$((n > 1 ? n - 1 : 1))
	check_range "$mode: mean spacing is 1250 us times the conversions per gap ($lost lost, $CAP_SLIPPED slipped)" \
		$((1250 * (gaps + inside_min) / gaps - 25)) $((1250 * (gaps + inside_max) / gaps + 25)) "$9"
	check_range "$mode: timestamps increase" 0.001 100000 "${10}"
	# A sample lost while the capture ran (overwritten in the FIFO, or unread with the
	# interrupt on) sets the part's overflow flag, which the driver must report; how
	# many a loaded host loses varies, so this is one check either way (with none to
	# report it cannot fail, and the next check still bounds the reports).
	need=$((CAP_OVERWRITTEN + CAP_UNREAD > 0 ? 1 : 0))
	check_range "$mode: the samples lost were reported ($CAP_OVERWRITTEN overwritten, $CAP_UNREAD unread)" \
		"$need" 1000000 "$CAP_OVERRUNS"
	# each overrun stands for one sample lost at least
	check_range "$mode: no more overruns reported than samples lost" 0 \
		$((lost > 0 ? lost + CAP_OVERWRITTEN : CAP_OVERWRITTEN)) "$CAP_OVERRUNS"
}

drv_up mma8451 parts=8451 || exit 1
sim_set 0 noise_ug_rthz 0 0
check "800 Hz accepted" put in_accel_sampling_frequency 800
check "scan: x y z timestamp" enable_scan
check "timestamps on the monotonic clock" put current_timestamp_clock monotonic
check_eq "data-ready trigger is the default" mma8451-dev0 "$(cat "$DEV/trigger/current_trigger")"

sim_set 0 reset_counters 1
check "triggered capture runs" capture $SECONDS_RUN /tmp/trig.bin
check_capture triggered /tmp/trig.bin 2 4096
log "triggered: $(sim_counter 0 irqs_int1) interrupts, $(sim_counter 0 transfers) transfers"

check "no trigger selects the FIFO" sh -c "echo > $DEV/trigger/current_trigger"
check "watermark 16" sh -c "echo 16 > $DEV/buffer/watermark"
check_eq "hwfifo off before enable" 0 "$(cat "$DEV/buffer/hwfifo_enabled")"
check_eq "hwfifo_watermark is 0 while the FIFO is off" 0 "$(cat "$DEV/buffer/hwfifo_watermark")"
check "FIFO capture starts" sh -c "echo 1 > $DEV/buffer/enable"
check_eq "hwfifo_enabled while running" 1 "$(cat "$DEV/buffer/hwfifo_enabled")"
check_eq "hwfifo_watermark follows the buffer watermark" 16 "$(cat "$DEV/buffer/hwfifo_watermark")"
echo 0 >"$DEV/buffer/enable"
dd if="/dev/$(basename "$DEV")" of=/dev/null bs=$(($(cat "$DEV/buffer/data_available") * 16 + 16)) count=1 2>/dev/null
sim_set 0 reset_counters 1
check "FIFO capture runs" capture $SECONDS_RUN /tmp/fifo.bin
check_capture fifo /tmp/fifo.bin 2 4096
# One check whether or not the part overflowed (it does under load): an overflow must
# have been reported.
check_range "fifo: an overflow was reported ($CAP_OVERWRITTEN overwritten)" \
	$((CAP_OVERWRITTEN > 0 ? 1 : 0)) 1000000 "$CAP_OVERRUNS"
irqs=$(sim_counter 0 irqs_int1)
log "fifo: $irqs interrupts, $(sim_counter 0 transfers) transfers for $CAP_GENERATED samples"
check_range "fifo: at most one interrupt per 15 samples" 1 $((CAP_GENERATED / 15)) "$irqs"
check_eq "no write while active" 0 "$(violations)"
drv_down
dmesg_clean "dmesg clean"
bench_end
