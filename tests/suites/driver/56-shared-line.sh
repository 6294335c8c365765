# Two 8451Q on one open-drain interrupt line (the model's shared_line, the
# clients' drive-open-drain): both drivers share the interrupt, both capture
# at 800 Hz through the FIFO at the same time, and each raises a transient
# event. Every scan reaches its own device, the line neither stalls, storms
# nor sits active at idle, the outputs never fight, and the kernel never
# finds the interrupt unhandled.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 27

T=$EV_TRACE
cnt() { sim_counter "$1" "$2"; } # PART COUNTER
# dev_of PART: the IIO device of the client the model made for PART
dev_of() {
	for _d in /sys/bus/i2c/devices/"$(sim_info "$1" client)"/iio:device*; do
		[ -e "$_d/name" ] && { echo "$_d"; return 0; }
	done
	return 1
}
# never_unhandled: the kernel log since this scenario started (not empty: the
# model's load is in it) has no spurious-interrupt report
never_unhandled() {
	_l=$(dmesg | awk -v mark="$BENCH_DMESG_MARK" 'index($0, mark) { n = NR; next } n')
	[ -n "$_l" ] && ! printf '%s\n' "$_l" | grep -q -e 'nobody cared' -e 'Disabling IRQ'
}
buf_on() { echo 1 >"$1/buffer/enable" && echo 1 >"$2/buffer/enable"; }
# ev_seen CODE: an event with CODE is in the trace
ev_seen() { grep -q "code=$1\$" "$T/trace"; }
# the transient codes of X and Y, rising
EV_X=0x101010300000000
EV_Y=0x101020300000000

drv_up mma8451 parts=8451,8451 addrs=0x1c,0x1d shared_line=1 drive_open_drain=1 || exit 1
check "part 1 has an IIO device too" wait_for 5 dev_of 1
DEV0=$(dev_of 0)
DEV1=$(dev_of 1)
irq=$(sim_info 0 int1_irq)
check_eq "both clients are on one interrupt" "$irq" "$(sim_info 1 int1_irq)"
# holds CLIENT: CLIENT's driver is among the interrupt's handlers (in probe order)
holds() { grep "^ *$irq:" /proc/interrupts | grep -q -w "$1"; }
check "part 0's driver holds it" holds "$(sim_info 0 client)"
check "part 1's driver shares it" holds "$(sim_info 1 client)"

for p in 0 1; do
	eval "DEV=\$DEV$p"
	sim_set $p noise_ug_rthz 0 0
	# keep both parts powered: each power-up resets CTRL_REG3 to push-pull
	echo 60000 >"/sys/bus/i2c/devices/$(sim_info $p client)/power/autosuspend_delay_ms"
	put in_accel_sampling_frequency 800
	enable_scan
	buffer_source fifo
	wake
	check_eq "part $p: CTRL_REG3 open drain, active low" 1 "$(sim_reg $p 0x2c)"
done
sim_set 0 reset_counters 1
sim_set 1 reset_counters 1

# both capture at once
g0=$(cnt 0 samples_generated)
g1=$(cnt 1 samples_generated)
check "both buffers start" buf_on "$DEV0" "$DEV1"
sleep 3
echo 0 >"$DEV0/buffer/enable"
echo 0 >"$DEV1/buffer/enable"
# the parts stay active until they suspend: count what they made before reading
gen0=$(($(cnt 0 samples_generated) - g0))
gen1=$(($(cnt 1 samples_generated) - g1))
for p in 0 1; do
	eval "DEV=\$DEV$p gen=\$gen$p"
	avail=$(cat "$DEV/buffer/data_available")
	rm -f /tmp/s$p.bin
	[ "${avail:-0}" -gt 0 ] &&
		dd if="/dev/$(basename "$DEV")" of=/tmp/s$p.bin bs=$((avail * 16)) count=1 2>/dev/null
	set -- $(scan_stats /tmp/s$p.bin 2 2>/dev/null)
	log "part $p: ${1:-0} scans of $gen generated, irqs_int1 $(cnt $p irqs_int1)"
	# as in 55-irq-wiring: a quarter of what was made under TCG (and some), no gap
	# of 0.5 s
	check_range "part $p: its scans arrived" $((gen / 4 + 1)) "$gen" "${1:-0}"
	check_range "part $p: the capture did not stall" 0 500000 "${10:-1000000}"
	check_eq "part $p: z is 1 g in every scan" "4096 4096" "${6:-} ${7:-}"
done

# a transient on each part in turn: X on part 0, Y on part 1
ev_probe_on
for p in 0 1; do
	eval "DEV=\$DEV$p"
	put in_accel_sampling_frequency 100
	put events/in_accel_mag_rising_value 8
	put events/in_accel_mag_rising_period 0.02
done
DEV=$DEV0
put events/in_accel_x_mag_rising_en 1
DEV=$DEV1
put events/in_accel_y_mag_rising_en 1
sleep 0.3
: >"$T/trace"
sim_set 0 orientation +X
check "part 0's transient event (X) fired" wait_for 5 ev_seen $EV_X
check_fail "part 1 pushed nothing for it" ev_seen $EV_Y
sim_set 0 orientation +Z
sleep 0.3
: >"$T/trace"
sim_set 1 orientation +Y
check "part 1's transient event (Y) fired" wait_for 5 ev_seen $EV_Y
check_fail "part 0 pushed nothing for it" ev_seen $EV_X
sim_set 1 orientation +Z
DEV=$DEV0
put events/in_accel_x_mag_rising_en 0
DEV=$DEV1
put events/in_accel_y_mag_rising_en 0
ev_probe_off

for p in 0 1; do
	check_eq "part $p: no interrupt storm" 0 "$(cnt $p irq_storms)"
	check_eq "part $p: the line was never active at idle" 0 "$(cnt $p irq_idle_active)"
	check_eq "part $p: no output fought the other" 0 "$(cnt $p irq_line_contention)"
	check_eq "part $p: no write while active" 0 "$(violations $p)"
	echo 2000 >"/sys/bus/i2c/devices/$(sim_info $p client)/power/autosuspend_delay_ms"
done
check "the kernel never found the line unhandled (nobody cared)" never_unhandled
drv_down
dmesg_clean "dmesg clean"
bench_end
