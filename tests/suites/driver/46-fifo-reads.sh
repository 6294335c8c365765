# The FIFO read path: samples leave the part whole on an adapter that offers only
# SMBus I2C-block transfers (32 bytes, not a multiple of a 6-byte sample), and a
# flush that takes fewer samples than the FIFO holds stamps them by the FIFO's
# real fill, not as if the oldest had just been taken.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 17

# SMBus-only adapter: 800 Hz FIFO capture, watermark 32 (a 192-byte drain)
drv_up mma8451 parts=8451 smbus_only=1 || exit 1
sim_set 0 noise_ug_rthz 0 0
check "smbus: 800 Hz accepted" put in_accel_sampling_frequency 800
check "smbus: scan x y z timestamp" enable_scan
check "smbus: no trigger selects the FIFO" sh -c "echo > $DEV/trigger/current_trigger"
check "smbus: watermark 32" put buffer/watermark 32
check "smbus: FIFO capture runs" capture 3 /tmp/smbus.bin
set -- $(scan_stats /tmp/smbus.bin 2)
log "smbus: $1 scans of $CAP_GENERATED generated; stats: $*"
check_range "smbus: most samples arrived" $((CAP_GENERATED / 2)) "$CAP_GENERATED" "$1"
check_eq "smbus: x is 0 in every scan" "0 0" "$2 $3"
check_eq "smbus: y is 0 in every scan" "0 0" "$4 $5"
check_eq "smbus: z is 1 g in every scan" "4096 4096" "$6 $7"
check_eq "smbus: raw z is 1 g" 4096 "$(attr in_accel_z_raw)"
drv_down

# Partial flushes: at 50 Hz with watermark 16 the FIFO interrupt comes every 320 ms;
# between them a reader that wants one scan makes the core flush one sample out of
# the several the FIFO holds.
drv_up mma8451 parts=8451 || exit 1
sim_set 0 noise_ug_rthz 0 0
put in_accel_sampling_frequency 50
enable_scan
put current_timestamp_clock monotonic
echo >"$DEV/trigger/current_trigger"
put buffer/watermark 16
rm -f /tmp/flush.bin
check "flush: FIFO capture starts" put buffer/enable 1
chr=/dev/$(basename "$DEV")
i=0
while [ $i -lt 12 ]; do
	# take what the buffer holds, let the FIFO fill for ~5 samples, then ask for one
	n=$(attr buffer/data_available)
	[ "$n" -gt 0 ] && dd if="$chr" bs=$((n * 16)) count=1 2>/dev/null >>/tmp/flush.bin
	sleep 0.1
	dd if="$chr" bs=16 count=1 2>/dev/null >>/tmp/flush.bin
	i=$((i + 1))
done
put buffer/enable 0
n=$(attr buffer/data_available)
[ "$n" -gt 0 ] && dd if="$chr" bs=$((n * 16)) count=1 2>/dev/null >>/tmp/flush.bin
set -- $(scan_stats /tmp/flush.bin 2)
log "flush: $1 scans; spacing mean $8 us, min $9 us, max ${10} us"
check_range "flush: scans captured" 20 100000 "$1"
check_eq "flush: z is 1 g in every scan" "4096 4096" "$6 $7"
# 20 ms a sample. Where in its period the newest sample was taken is unknown, so
# two batches may meet up to a period off; a scan stamped as if taken at its
# flush is several periods off.
check_range "flush: no two scans closer than 0.3 of a period" 6000 100000 "$9"
check_range "flush: no two scans further apart than 2 periods" 0 40000 "${10}"
check_eq "no write while active" 0 "$(violations)"
drv_down
dmesg_clean "dmesg clean"
bench_end
