# Every writable attribute and event setting written while a buffer runs, through
# the data-ready trigger on each part and through the 8451Q FIFO: a write the
# driver (or the IIO core) refuses fails with EBUSY and changes nothing; a write
# Documentation/driver.md allows during capture (the event settings) takes effect.
# Afterwards the driver's register cache still matches the part, the capture still
# delivers scans, and once it stops every refused write works.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

# Cut-offs of the high-pass filters at 100 Hz in normal mode (the rate and mode
# after probe; a capture here never changes them).
HPF_100HZ="4.000000 2.000000 1.000000 0.500000"

# attrs_busy PART: what the driver refuses while the buffer runs, in write order
# (the scale before low noise, so that the post-capture pass sets a valid pair).
attrs_busy() {
	echo in_accel_scale in_accel_sampling_frequency in_accel_oversampling_ratio
	[ "$1" != 8453 ] && echo in_accel_filter_high_pass_3db_frequency
	echo in_accel_x_calibbias in_accel_y_calibbias in_accel_z_calibbias in_accel_low_noise_en
}
# What the IIO core refuses while the buffer runs (the trigger in FIFO mode: the
# driver's validate_trigger).
ATTRS_CORE_BUSY="current_timestamp_clock buffer/length buffer/watermark
scan_elements/in_accel_x_en scan_elements/in_accel_y_en scan_elements/in_accel_z_en
scan_elements/in_timestamp_en trigger/current_trigger"
# The raw values: writable files (the IIO core gives every channel attribute a
# store once the driver writes any), refused with EINVAL during capture and after:
# the driver names no write format for them, so the core refuses before it asks
# the driver to write.
ATTRS_RAW="in_accel_x_raw in_accel_y_raw in_accel_z_raw"
# What works during capture: the driver core's uevent, and the event settings.
ATTRS_EV_EN="events/in_accel_x_mag_rising_en events/in_accel_y_mag_rising_en
events/in_accel_z_mag_rising_en events/in_accel_x_thresh_rising_en
events/in_accel_y_thresh_rising_en events/in_accel_z_thresh_rising_en
events/in_accel_x&y&z_mag_falling_en"
ATTRS_EV_VAL="events/in_accel_mag_rising_value events/in_accel_mag_rising_period
events/in_accel_mag_rising_high_pass_filter_3db events/in_accel_thresh_rising_value
events/in_accel_thresh_rising_period events/in_accel_x&y&z_mag_falling_value
events/in_accel_x&y&z_mag_falling_period"

# all_attrs PART: every attribute the scenario writes during capture.
all_attrs() {
	attrs_busy "$1"
	echo $ATTRS_CORE_BUSY uevent $ATTRS_EV_EN $ATTRS_EV_VAL
}
count_words() {
	set -- $*
	echo $#
}

# writable: every writable file of the device the scenario looks at, relative to
# DEV (buffer/enable is the capture's own switch: it only stops it).
writable() {
	find "$DEV/" -maxdepth 1 -type f -perm -200
	for _d in events buffer scan_elements trigger; do
		[ -d "$DEV/$_d" ] && find "$DEV/$_d/" -maxdepth 1 -type f -perm -200
	done
}
writable_rel() {
	writable | sed "s|^$DEV/*||; s|//*|/|g" | sort | tr '\n' ' '
}

# The helpers below set variables instead of printing: a command substitution forks,
# several milliseconds each under TCG, and this scenario makes hundreds of writes.

# rd NAME: RD is the attribute's value (uevent: the device's DEVNAME line, since it
# reads back the device's properties, not what was written); empty when unreadable.
rd() {
	RD=
	if [ "$1" = uevent ]; then
		while read -r _l; do
			case $_l in DEVNAME=*) RD=$_l ;; esac
		done <"$DEV/uevent"
		return 0
	fi
	read -r RD <"$DEV/$1"
}

# other FROM VALUE...: NV is the first VALUE that is not FROM.
other() {
	_from=$1
	shift
	for NV in "$@"; do
		[ "$NV" != "$_from" ] && return 0
	done
	NV=
	return 1
}

# newval NAME: NV is a valid value for NAME that differs from its current one.
newval() {
	rd "$1"
	_cur=$RD
	case $1 in
	in_accel_scale | in_accel_oversampling_ratio)
		rd "${1}_available"
		other "$_cur" $RD ;;
	# not 800 Hz, where every mode oversamples 2 and the ratio has no other value
	in_accel_sampling_frequency) other "$_cur" 50.000000 12.500000 ;;
	*_raw) NV=0 ;;
	in_accel_filter_high_pass_3db_frequency)
		rd "${1}_available"
		other "$_cur" 0.000000 $RD ;;
	*_calibbias) other "$_cur" 5 0 ;;
	in_accel_low_noise_en | *_en) other "$_cur" 1 0 ;;
	current_timestamp_clock) other "$_cur" monotonic realtime ;;
	uevent) NV=change ;;
	buffer/length) NV=$((_cur * 2)) ;;
	buffer/watermark) other "$_cur" 8 2 ;;
	trigger/current_trigger) other "$_cur" "" "$TRIG" ;;
	*_value) other "$_cur" 8 4 ;;
	*_mag_rising_period) other "$_cur" 0.020000 0.030000 ;;
	*_period) other "$_cur" 0.050000 0.060000 ;;
	*_high_pass_filter_3db) other "$_cur" $HPF_100HZ ;;
	*) NV= ;;
	esac
}

# try NAME VALUE: one write(2) of VALUE; TRY_ERR holds the shell's message. The
# builtin echo reports a failed write as "write error: <strerror>" (printf says
# nothing), so EBUSY shows as "Device or resource busy".
TRY_FILE=/tmp/.busy_err.$$
try() {
	TRY_ERR=
	echo "$2" >"$DEV/$1" 2>"$TRY_FILE" && return 0
	read -r TRY_ERR <"$TRY_FILE"
	return 1
}

# busy_write NAME: the write fails with EBUSY and the attribute keeps its value.
busy_write() {
	rd "$1"
	_was=$RD
	newval "$1"
	if try "$1" "$NV"; then
		not_ok "$TAG: $1 '$NV' refused" "the write succeeded during capture"
	else
		case $TRY_ERR in
		*"resource busy"*) ok "$TAG: $1 '$NV' refused with EBUSY" ;;
		*) not_ok "$TAG: $1 '$NV' refused with EBUSY" "got: $TRY_ERR" ;;
		esac
	fi
	rd "$1"
	check_eq "$TAG: ... $1 still reads '$_was'" "$_was" "$RD"
}

# refused NAME: the write fails with EINVAL.
refused() {
	newval "$1"
	if try "$1" "$NV"; then
		not_ok "$TAG: $1 refused with EINVAL" "the write succeeded"
		return
	fi
	case $TRY_ERR in
	*"Invalid argument"*) ok "$TAG: $1 refused with EINVAL" ;;
	*) not_ok "$TAG: $1 refused with EINVAL" "got: $TRY_ERR" ;;
	esac
}

# each FUNC NAME...: FUNC NAME for every NAME.
each() {
	_f=$1
	shift
	for _a in "$@"; do
		"$_f" "$_a"
	done
}

# ok_write NAME: the write works during capture and reads back.
ok_write() {
	newval "$1"
	_want=$NV
	[ "$1" = uevent ] && _want=DEVNAME=${DEV##*/}
	if try "$1" "$NV"; then
		ok "$TAG: $1 '$NV' accepted during capture"
	else
		not_ok "$TAG: $1 '$NV' accepted during capture" "$TRY_ERR"
	fi
	rd "$1"
	check_eq "$TAG: ... $1 reads back '$_want'" "$_want" "$RD"
}

# after_write NAME: once capture stopped, the write works.
after_write() {
	newval "$1"
	if try "$1" "$NV"; then
		ok "$TAG: after capture $1 '$NV' accepted"
	else
		not_ok "$TAG: after capture $1 '$NV' accepted" "$TRY_ERR"
	fi
}

# cache_matches: every register the driver caches reads the same through the
# driver (IIO direct register access: regmap's cache, no bus transfer) as in the
# model. Volatile registers are left out, and on the 8452Q/8453Q the FIFO ones.
CACHED="0x0e 0x0f 0x11 0x12 0x13 0x14 0x15 0x17 0x18 0x1d 0x1f 0x20 0x21
0x23 0x24 0x25 0x26 0x27 0x28 0x29 0x2a 0x2b 0x2c 0x2d 0x2e 0x2f 0x30 0x31"
cache_matches() {
	_da=/sys/kernel/debug/iio/${DEV##*/}/direct_reg_access
	_diff=
	# the model's registers in one read: part_0xNN=0xVV
	while read -r _r _m; do
		eval "part_${_r%:}=$_m"
	done <"$BENCH_SIM_DEBUGFS/0/regs"
	for _r in $1 $CACHED; do
		printf '%s\n' "$_r" >"$_da" || return 1
		read -r _c <"$_da" || return 1
		eval "_m=\$part_$_r"
		[ "$((_c))" -eq "$((_m))" ] || _diff="$_diff $_r:cache=$_c,part=$_m"
	done
	[ -z "$_diff" ] && return 0
	echo "differ:$_diff"
	return 1
}

# scans_at_least N: the buffer holds N scans or more.
scans_at_least() {
	rd buffer/data_available
	[ "$RD" -ge "$1" ]
}

# run_capture PART MODE HPF: one capture (trigger or fifo) with the data filter on
# (HPF=on, 1 Hz) or off, every write during it, then every refused write after it.
run_capture() {
	P=$1 TAG="$1 $2"
	drv_up "mma$P" parts="$P" || exit 1
	sim_set 0 noise_ug_rthz 0 0
	enable_scan
	# the part's data-ready trigger, selected after probe
	TRIG=$(attr trigger/current_trigger)
	if [ "$2" = fifo ]; then
		buffer_source fifo
		fifo_regs="0x09 0x0a" need=32
	else
		fifo_regs= need=10
		[ "$P" = 8451 ] && fifo_regs="0x09 0x0a"
	fi
	[ "$3" = on ] && put in_accel_filter_high_pass_3db_frequency 1
	if [ "$2" = trigger ]; then
		check_eq "$TAG: writable attributes are the ones this scenario writes" \
			"$(for a in $(all_attrs "$P") $ATTRS_RAW buffer/enable; do echo "$a"; done | sort | tr '\n' ' ')" \
			"$(writable_rel)"
	fi
	check "$TAG: capture starts" put buffer/enable 1 || exit 1

	each busy_write $(attrs_busy "$P") $ATTRS_CORE_BUSY
	each refused $ATTRS_RAW
	ok_write uevent
	for a in $ATTRS_EV_EN; do
		ok_write "$a"
		# one detector set at a time: motion and freefall exclude each other
		echo 0 >"$DEV/$a"
	done
	for a in $ATTRS_EV_VAL; do
		# the transient cut-off is the data filter's too: refused while that is on
		case $a:$3 in
		*_high_pass_filter_3db:on) busy_write "$a" ;;
		*) ok_write "$a" ;;
		esac
	done

	check "$TAG: the driver's cache matches the part during capture" cache_matches "$fifo_regs"
	n=$(attr buffer/data_available)
	[ "$n" -gt 0 ] && dd if="/dev/${DEV##*/}" of=/dev/null bs=$((n * 16)) count=1 2>/dev/null
	check "$TAG: $need scans arrive after the writes" wait_for 5 scans_at_least $need
	check "$TAG: capture stops" put buffer/enable 0

	each after_write $(attrs_busy "$P") $ATTRS_CORE_BUSY
	each refused $ATTRS_RAW
	check "$TAG: the cache matches the part after the writes" cache_matches "$fifo_regs"
	check_eq "$TAG: no write while active" 0 "$(violations)"
	drv_down
	rm -f "$TRY_FILE"
}

# Per capture: start, stop, the cache during capture and after, the scans after the
# writes, the violation counter; two checks per write during capture, one per write
# the driver or the core refused, again after capture; the raw values once during
# capture and once after.
per_capture() {
	_w=$(count_words "$(all_attrs "$1")")
	_b=$(count_words "$(attrs_busy "$1") $ATTRS_CORE_BUSY")
	_r=$(count_words "$ATTRS_RAW")
	echo $((6 + 2 * _w + _b + 2 * _r))
}
# 8451: trigger with the data filter on, FIFO with it off, and the attribute list
# once; 8452: trigger with the filter on; 8453 (no data filter): trigger.
plan $((2 * $(per_capture 8451) + $(per_capture 8452) + $(per_capture 8453) + 3 + 1))

run_capture 8451 trigger on
run_capture 8451 fifo off
run_capture 8452 trigger on
run_capture 8453 trigger off
dmesg_clean "dmesg clean"
bench_end
