# Helpers for the driver suite (sourced after bench.sh).
# DEV is the IIO device directory of the driver bound to simulated part 0.

DRV_MODULE=mma845x_i2c

# drv_up PART_NAME SIM_ARGS...: loads the model with SIM_ARGS, then the driver, and
# sets DEV to the IIO device named PART_NAME.
drv_up() {
	_name=$1
	shift
	sim_load "$@" || return 1
	if ! modprobe "$DRV_MODULE"; then
		not_ok "load $DRV_MODULE" "modprobe failed"
		return 1
	fi
	if ! wait_for 5 iio_dev_by_name "$_name"; then
		not_ok "$_name: an IIO device appears" "none named $_name"
		return 1
	fi
	DEV=$(iio_dev_by_name "$_name")
	return 0
}

drv_down() {
	modprobe -r "$DRV_MODULE"
	modprobe -r mma845x_core
	sim_unload
}

# attr NAME: one attribute of DEV. The shell's own read makes one attempt: busybox
# cat falls back from sendfile to read on an error and so reads twice.
attr() {
	read -r _v <"$DEV/$1" || return 1
	printf '%s\n' "$_v"
}

# put NAME VALUE: writes an attribute; the exit status is the write's.
put() {
	printf '%s\n' "$2" >"$DEV/$1"
}

# violations IDX: the model's write-while-active counter.
violations() {
	sim_counter "${1:-0}" active_write_violations
}

# Axis letter to OFF_x register.
off_reg() {
	case $1 in x) echo 0x2f ;; y) echo 0x30 ;; z) echo 0x31 ;; esac
}

# Signed value of an 8-bit register from the model's dump.
sim_reg_s8() {
	_v=$(sim_reg "$1" "$2") || return 1
	[ "$_v" -ge 128 ] && _v=$((_v - 256))
	echo "$_v"
}

# enable_scan: all three axes and the timestamp in the scan, and a buffer that holds
# 20 s at 800 Hz (the default holds two scans).
enable_scan() {
	for _e in in_accel_x_en in_accel_y_en in_accel_z_en in_timestamp_en; do
		echo 1 >"$DEV/scan_elements/$_e" || return 1
	done
	echo 16384 >"$DEV/buffer/length"
}

# counter NAME: a model counter of part 0 with shell builtins only, so that no
# process start (tens of ms under TCG) widens a measured window.
counter() {
	while read -r _n _v; do
		[ "$_n" = "$1" ] && { echo "$_v"; return 0; }
	done <"$BENCH_SIM_DEBUGFS/0/counters"
	return 1
}

# sample_counters: the model's sample counters from one read of its counters file, so
# that they agree with one another: _gen, _slip, _ovw, _unr, _unw (samples_generated,
# _slipped, _overwritten, _unread, _unwatched).
sample_counters() {
	_gen='' _slip='' _ovw='' _unr='' _unw=''
	while read -r _n _v; do
		case $_n in
		samples_generated) _gen=$_v ;;
		samples_slipped) _slip=$_v ;;
		samples_overwritten) _ovw=$_v ;;
		samples_unread) _unr=$_v ;;
		samples_unwatched) _unw=$_v ;;
		esac
	done <"$BENCH_SIM_DEBUGFS/0/counters"
	[ -n "$_gen" ] && [ -n "$_slip" ] && [ -n "$_ovw" ] && [ -n "$_unr" ] && [ -n "$_unw" ]
}

# capture SECONDS FILE: runs the buffer for SECONDS, then saves every scan it holds
# to FILE in one read (the buffer must be long enough for the whole run). What the
# model made meanwhile: CAP_GENERATED samples, of which CAP_OVERWRITTEN lost in its
# FIFO, CAP_UNREAD lost with the data-ready interrupt on (replaced before all three axes
# were read) and CAP_UNWATCHED made with neither on (before the driver started the
# capture and after it stopped it); CAP_SLIPPED conversions it skipped while the guest
# stalled. CAP_OVERRUNS: the losses the driver reported. CAP_ELAPSED: guest seconds
# around it all.
capture() {
	rm -f "$2"
	read -r _r0 <"$DEV/buffer/overruns"
	# The guest's clock is read before the counters here and after them at the end, so
	# that CAP_ELAPSED spans every sample counted (check_rate).
	read -r _t0 _ </proc/uptime
	sample_counters || return 1
	_g0=$_gen _s0=$_slip _o0=$_ovw _u0=$_unr _w0=$_unw
	echo 1 >"$DEV/buffer/enable" || return 1
	sleep "$1"
	echo 0 >"$DEV/buffer/enable" || return 1
	sample_counters || return 1
	read -r _t1 _ </proc/uptime
	CAP_GENERATED=$((_gen - _g0))
	CAP_SLIPPED=$((_slip - _s0))
	CAP_OVERWRITTEN=$((_ovw - _o0))
	CAP_UNREAD=$((_unr - _u0))
	CAP_UNWATCHED=$((_unw - _w0))
	# /proc/uptime counts whole hundredths: the span may be 0.01 s longer
	CAP_ELAPSED=$(awk -v a="$_t0" -v b="$_t1" 'BEGIN { printf "%.2f", b - a + 0.01 }')
	read -r _r1 <"$DEV/buffer/overruns"
	CAP_OVERRUNS=$((_r1 - _r0))
	_avail=$(cat "$DEV/buffer/data_available") || return 1
	[ "$_avail" -gt 0 ] || return 1
	dd if="/dev/$(basename "$DEV")" of="$2" bs=$((_avail * 16)) count=1 2>/dev/null
}

# check_rate DESC HZ SECONDS: after capture SECONDS, the model converted at HZ the
# whole time the buffer ran. The part is active from the enable to the disable, so
# for at least SECONDS and at most CAP_ELAPSED; samples it skipped while a loaded
# host stalled the guest count too, so the bound holds however slow the host is.
check_rate() {
	check_range "$1: $((CAP_GENERATED + CAP_SLIPPED)) samples ($CAP_SLIPPED slipped) at $2 Hz in $3 to $CAP_ELAPSED s" \
		$(($2 * $3 - 1)) "$(awk -v r="$2" -v t="$CAP_ELAPSED" 'BEGIN { printf "%d", r * t + 1 }')" \
		$((CAP_GENERATED + CAP_SLIPPED))
}

# scan_stats FILE SHIFT: 16-byte scans (three big-endian s16, padding, s64 ns) ->
# "count xmin xmax ymin ymax zmin zmax dt_mean_us dt_min_us dt_max_us".
# busybox awk has no ^ operator: the shift goes in as a divisor. od reads 16-bit words
# in the guest's order (little-endian on every bench architecture): each sample word
# has its bytes swapped back, and the timestamp is its four words, lowest first.
scan_stats() {
	od -An -v -t u2 -w16 "$1" | awk -v div=$((1 << $2)) '
		function s16(w,   v) { v = (w % 256) * 256 + int(w / 256); if (v >= 32768) v -= 65536; return int(v / div) }
		NF == 8 {
			x = s16($1); y = s16($2); z = s16($3); t = (($8 * 65536 + $7) * 65536 + $6) * 65536 + $5
			if (n == 0) { xmin = xmax = x; ymin = ymax = y; zmin = zmax = z; t0 = t }
			if (x < xmin) xmin = x; if (x > xmax) xmax = x
			if (y < ymin) ymin = y; if (y > ymax) ymax = y
			if (z < zmin) zmin = z; if (z > zmax) zmax = z
			if (n > 0) { d = (t - tp) / 1000; if (n == 1 || d < dmin) dmin = d; if (n == 1 || d > dmax) dmax = d }
			tp = t; n++
		}
		END { printf "%d %d %d %d %d %d %d %.1f %.1f %.1f\n", n, xmin, xmax, ymin, ymax, zmin, zmax,
			(n > 1 ? (tp - t0) / 1000 / (n - 1) : 0), dmin, dmax }'
}

# wake: a raw read resumes the part, which replays the configuration into it.
wake() {
	attr in_accel_x_raw >/dev/null
}

# resume: the same without waiting for a sample (which after a rate change takes two
# periods, 1.3 s at 1.56 Hz): IIO's direct register access takes the same runtime PM
# reference as a raw read, then reads WHO_AM_I.
resume() {
	_da=/sys/kernel/debug/iio/${DEV##*/}/direct_reg_access
	printf '0x0d\n' >"$_da" && read -r _ <"$_da"
}

# cfg_regs: the model's configuration registers (everything but data and status),
# read after waking the part (CFG_WAKE=resume: without the raw read), as one line.
cfg_regs() {
	${CFG_WAKE:-wake} || return 1
	while read -r _r _v; do
		_r=${_r%:}
		case $_r in 0x00 | 0x0[1-6bc] | 0x10) ;; *) printf '%s=%s ' "$_r" "$_v" ;; esac
	done <"$BENCH_SIM_DEBUGFS/0/regs"
	echo
}

# counts_per_g PART FS_INDEX
counts_per_g() {
	case $1 in 8451) _c=4096 ;; 8452) _c=1024 ;; 8453) _c=256 ;; esac
	echo $((_c >> $2))
}

# buffer_source fifo|trigger: the buffer runs from the 8451Q FIFO at watermark 16
# (no trigger) or from the part's data-ready trigger.
buffer_source() {
	if [ "$1" = fifo ]; then
		echo >"$DEV/trigger/current_trigger" && put buffer/watermark 16
	else
		echo "$(attr name)-dev0" >"$DEV/trigger/current_trigger"
	fi
}

# ev_probe_on / ev_probe_off: busybox cannot read the IIO event descriptor, so a
# kprobe on iio_push_event (in industrialio, loaded with the driver) records every
# event code the driver pushes in the trace buffer, as code=0x...
EV_TRACE=/sys/kernel/debug/tracing
ev_probe_on() { kprobe_on mma845x_ev 'iio_push_event code=$arg2:x64'; }
ev_probe_off() { kprobe_off mma845x_ev; }

# kprobe_on NAME 'SYMBOL FETCHARGS': a kprobe event recording into the trace buffer;
# kprobe_stop NAME stops its recording, and kprobe_off NAME stops and removes it. The
# trace prints a removed event's records no more, so read them before kprobe_off.
kprobe_on() {
	echo "p:$1 $2" >>"$EV_TRACE/kprobe_events" &&
		echo 1 >"$EV_TRACE/events/kprobes/$1/enable" &&
		echo 1 >"$EV_TRACE/tracing_on"
}
kprobe_stop() { echo 0 >"$EV_TRACE/events/kprobes/$1/enable"; }
kprobe_off() {
	kprobe_stop "$1"
	echo "-:$1" >>"$EV_TRACE/kprobe_events"
}

# losses_logged: how many times the kernel log says the driver found a lost part.
losses_logged() { dmesg | grep -c "lost its configuration"; }

# sleep_test: one system sleep through the PM core's device test mode (pm_test=devices:
# every device is suspended and resumed, the platform does not sleep), in SLEEP_MODE.
# The devices stay suspended for pm_test_delay (5 s by default); nothing here depends
# on how long, so 1 s. The status is that of the pm_test write or of the sleep.
SLEEP_MODE=mem
grep -qw mem /sys/power/state 2>/dev/null || SLEEP_MODE=freeze
sleep_test() {
	_delay=/sys/module/suspend/parameters/pm_test_delay _delay_was=
	echo devices >/sys/power/pm_test || return 1
	[ -w "$_delay" ] && { read -r _delay_was <"$_delay"; echo 1 >"$_delay"; }
	echo "$SLEEP_MODE" >/sys/power/state
	_rc=$?
	echo none >/sys/power/pm_test
	[ -n "$_delay_was" ] && echo "$_delay_was" >"$_delay"
	return $_rc
}
