# A killed run: SIGKILL cannot be caught, so a helper killed while it samples leaves the
# device's buffer enabled and every setting refused with EBUSY. The next run must find
# the buffer's holder gone, disable it, say so and succeed, wherever the kill fell in
# flat and in six. A live program holding the buffer is named and refused, and SIGHUP
# (a closed terminal) rolls back as SIGINT does.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

# kill_at DELAY LOG ARGS...: starts the helper, SIGKILLs it after DELAY seconds.
kill_at() {
	local _d=$1 _log=$2 _pid
	shift 2
	"$CAL" --store "$STORE" "$@" >"$_log" 2>&1 &
	_pid=$!
	sleep "$_d"
	kill -9 "$_pid" 2>/dev/null
	wait "$_pid" 2>/dev/null
}

buffer_enabled() {
	cat "$DEV/buffer/enable" 2>/dev/null || echo 0
}

killed_runs() { # part idx
	local part=$1 idx=$2 tag="mma$1 killed" d stale=0 face
	sim_set "$idx" orientation +Z
	sim_set "$idx" bias_ug 41000 -37000 22000
	for d in 0.05 0.2 0.4 0.6 0.8 1.0 1.3 1.7 2.2; do
		kill_at "$d" /tmp/kill.flat.log -d "mma$part" flat
		[ "$(buffer_enabled)" = 1 ] && stale=$((stale + 1))
		run_cal /tmp/after.flat.log -d "mma$part" flat
		check_eq "$tag: flat after a SIGKILL of flat at ${d} s exits 0" 0 $?
		check_eq "$tag: the buffer is disabled after it" 0 "$(buffer_enabled)"
	done
	check_truth "$idx" "$tag flat"
	run_cal /tmp/kill.six.log -d "mma$part" six --clear
	for d in 0.05 0.3 0.6 0.9 1.2 1.6; do
		face=+X
		sim_set "$idx" orientation "$face"
		kill_at "$d" /tmp/kill.six.log -d "mma$part" six --face "$face"
		[ "$(buffer_enabled)" = 1 ] && stale=$((stale + 1))
		run_cal /tmp/after.six.log -d "mma$part" six --face "$face"
		check_eq "$tag: six --face after a SIGKILL of six at ${d} s exits 0" 0 $?
	done
	log "$tag: $stale of 15 kills left the buffer enabled"
	check "$tag: some kill fell while the buffer was enabled" test "$stale" -gt 0
	run_cal /tmp/kill.six.log -d "mma$part" six --clear
}

live_holder() { # part idx
	local part=$1 idx=$2 tag="mma$1 live holder" pid k named=0 rc
	# A vibrating board: the first run keeps sampling, buffer after buffer, until killed.
	sim_set "$idx" vibration 40000 3000
	"$CAL" --store /tmp/other-store -d "mma$part" --timeout 30 flat >/tmp/holder.log 2>&1 &
	pid=$!
	sleep 0.5
	for k in 1 2 3 4 5 6 7 8; do
		run_cal /tmp/second.log -d "mma$part" --timeout 2 flat
		rc=$?
		[ $rc -ne 0 ] || { not_ok "$tag: a second run beside a live holder is refused" "exit 0"; break; }
		if grep -q "in use by pid $pid (iio-accel-cal)" /tmp/second.log; then
			named=1
			break
		fi
	done
	check_eq "$tag: the refusal names the live holder" 1 "$named"
	kill -INT "$pid"
	wait "$pid"
	sim_set "$idx" vibration 0 0
}

sighup() { # part idx
	local part=$1 idx=$2 tag="mma$1 SIGHUP" pid before rc
	sim_set "$idx" orientation +Z
	sim_set "$idx" bias_ug 60000 -20000 10000
	before=$(off_regs "$idx")
	# 20000 samples: 25 s at 800 Hz, killed long before the end.
	"$CAL" --store "$STORE" -d "mma$part" --samples 20000 flat >/tmp/hup.log 2>&1 &
	pid=$!
	# A non-tty shows an average's progress only when it ends: wait for the stillness
	# line, then a second into the 25 s average.
	wait_for 10 grep -q "waiting for the board" /tmp/hup.log
	sleep 1
	kill -HUP "$pid"
	wait "$pid"
	rc=$?
	grep -v '^  ' /tmp/hup.log | tail -n 6 | sed 's/^/#   /'
	check_eq "$tag: exits 4 (interrupted)" 4 "$rc"
	check "$tag: says it was interrupted" grep -q interrupted /tmp/hup.log
	check_eq "$tag: the registers are as found" "$before" "$(off_regs "$idx")"
	check_eq "$tag: the buffer is disabled" 0 "$(buffer_enabled)"
}

if helper_drv_up 8451; then
	killed_runs 8451 0
	live_holder 8451 0
	sighup 8451 0
	helper_drv_down
fi
dmesg_clean "no kernel warnings"
bench_end
