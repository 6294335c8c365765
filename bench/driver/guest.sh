# Guest half of bench/driver/run: this driver and Debian's mma8452 on the same
# simulated MMA8451Q, 800 Hz buffered capture, sysfs raw reads and a quiet bus (nothing
# open, or a motion event armed on a still board), one "# result" line per
# configuration, counted by the chip model.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh

SECONDS_RUN=${SECONDS_RUN:-10}
RAW_READS=${RAW_READS:-200}

QUIET_CONVERSIONS=${QUIET_CONVERSIONS:-1000}

cnt() { # NAME [PART]
	while read -r _n _v; do
		[ "$_n" = "$1" ] && { echo "$_v"; return 0; }
	done <"$BENCH_SIM_DEBUGFS/${2:-0}/counters"
	echo 0
}

# The quiet cases need a clock that runs while part 0 may be suspended: part 1 of the
# model, a client no driver matches, set converting at 100 Hz over the bus.
CLOCK_PART="parts=8451,8451 addrs=0x1c,0x1d client_names=mma8451,bench-clock"
# clock_wait N: until the clock part has made N more conversions; the guard (60 s of
# the guest's time) only ends a dead clock, which the result's rc then reports.
clock_wait() {
	_until=$(($(cnt samples_generated 1) + $1))
	_guard=0
	while [ "$(cnt samples_generated 1)" -lt "$_until" ] && [ $_guard -lt 600 ]; do
		sleep 0.1
		_guard=$((_guard + 1))
	done
}

clock_start() {
	modprobe i2c-dev 2>/dev/null
	i2cset -y "$(sim_info 1 bus)" 0x1d 0x2a 0x19 ||
		{ not_ok "clock part converts" "i2cset failed"; return 1; }
}

snapshot() { # PREFIX: stores the counters the benchmark needs in PREFIX_*
	for _c in transfers bytes_read bytes_written irqs_int1 irqs_int2 samples_generated samples_overwritten; do
		eval "${1}_$_c=$(cnt $_c)"
	done
}

delta() { # NAME: after minus before
	eval "echo \$((a_$1 - b_$1))"
}

# bench_capture DRIVER MODE: one 10 s capture at 800 Hz on DEV.
bench_capture() {
	for e in in_accel_x_en in_accel_y_en in_accel_z_en in_timestamp_en; do
		echo 1 >"$DEV/scan_elements/$e"
	done
	echo 16384 >"$DEV/buffer/length"
	echo 800 >"$DEV/in_accel_sampling_frequency"
	case $2 in
	fifo)
		echo >"$DEV/trigger/current_trigger"
		echo 16 >"$DEV/buffer/watermark"
		;;
	*)
		echo "$TRIG" >"$DEV/trigger/current_trigger"
		echo 1 >"$DEV/buffer/watermark"
		;;
	esac
	cat "$DEV/in_accel_x_raw" >/dev/null
	snapshot b
	if ! echo 1 >"$DEV/buffer/enable"; then
		echo "# result driver=$1 mode=$2 rc=1"
		return
	fi
	# The run lasts SECONDS_RUN of the model's clock (its conversions), not of the
	# guest's, which TCG on a shared host stretches; the guard only ends a dead run.
	_want=$((b_samples_generated + SECONDS_RUN * 800))
	_guard=0
	while [ "$(cnt samples_generated)" -lt "$_want" ] && [ $_guard -lt $((SECONDS_RUN * 20)) ]; do
		sleep 0.1
		_guard=$((_guard + 1))
	done
	echo 0 >"$DEV/buffer/enable"
	snapshot a
	got=$(cat "$DEV/buffer/data_available")
	dd if="/dev/$(basename "$DEV")" of=/dev/null bs=$((got * 16 + 16)) count=1 2>/dev/null
	echo "# result driver=$1 mode=$2 samples=$got generated=$(delta samples_generated)" \
		"overwritten=$(delta samples_overwritten) irqs=$(($(delta irqs_int1) + $(delta irqs_int2)))" \
		"transfers=$(delta transfers) bytes=$(($(delta bytes_read) + $(delta bytes_written))) rc=0"
}

# bench_raw DRIVER: RAW_READS reads of in_accel_x_raw, one after the other.
bench_raw() {
	echo 100 >"$DEV/in_accel_sampling_frequency"
	cat "$DEV/in_accel_x_raw" >/dev/null
	snapshot b
	i=0
	while [ $i -lt "$RAW_READS" ]; do
		read -r _v <"$DEV/in_accel_x_raw" || break
		i=$((i + 1))
	done
	snapshot a
	echo "# result driver=$1 mode=raw reads=$i transfers=$(delta transfers)" \
		"bytes=$(($(delta bytes_read) + $(delta bytes_written))) rc=$([ $i = "$RAW_READS" ] && echo 0 || echo 1)"
}

# bench_quiet DRIVER CASE: bus transfers to part 0 while the clock part makes
# QUIET_CONVERSIONS conversions (10 s at 100 Hz) with nothing open (idle), or with
# a transient (motion) event armed on x and the board still (motion).
bench_quiet() {
	sim_set 0 noise_ug_rthz 0 0
	if [ "$2" = motion ]; then
		echo 8 >"$DEV/events/in_accel_mag_rising_value" &&
			echo 1 >"$DEV/events/in_accel_x_mag_rising_en" ||
			{ echo "# result driver=$1 mode=$2 rc=1"; return; }
	fi
	# long enough for a driver's autosuspend (2 s) to have happened
	clock_wait 300
	b_transfers=$(cnt transfers)
	_start=$(cnt samples_generated 1)
	clock_wait "$QUIET_CONVERSIONS"
	a_transfers=$(cnt transfers)
	_clock=$(($(cnt samples_generated 1) - _start))
	[ "$2" = motion ] && echo 0 >"$DEV/events/in_accel_x_mag_rising_en"
	echo "# result driver=$1 mode=$2 clock=$_clock transfers=$((a_transfers - b_transfers))" \
		"rc=$([ "$_clock" -ge "$QUIET_CONVERSIONS" ] && echo 0 || echo 1)"
}

# Mainline needs the board the mainline suite gives it (tests/lib/accel.sh): supplies
# held on, runtime PM off, probe retried past its reset race.
for driver in ours mainline; do
	if [ $driver = ours ]; then
		sim_load $CLOCK_PART || exit 1
		modprobe mma845x_i2c || { not_ok "ours: load" "modprobe failed"; sim_unload; continue; }
		wait_for 5 iio_dev_by_name mma8451 || { not_ok "ours: device" "no mma8451"; continue; }
		DEV=$(iio_dev_by_name mma8451)
	else
		mainline_attach 8451 $CLOCK_PART || continue
		DEV=$MAINLINE_DEV
	fi
	TRIG=mma8451-dev${DEV##*iio:device}
	ok "$driver: bound, trigger $TRIG"
	clock_start || continue
	bench_quiet $driver idle
	bench_quiet $driver motion
	bench_capture $driver trigger
	[ $driver = ours ] && bench_capture $driver fifo
	bench_raw $driver
	if [ $driver = ours ]; then
		modprobe -r mma845x_i2c
		modprobe -r mma845x_core
		sim_unload
	else
		mainline_detach
	fi
done
dmesg_clean "dmesg clean after both drivers"
bench_end
