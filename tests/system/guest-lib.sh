# Sourced by every full-system stage (Debian's /bin/sh, dash): the busybox bench's
# check library and the helper suite's board helpers, plus the board and the host.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

# The production store, as installed, not the helper suite's scratch one.
CAL=/usr/bin/iio-accel-cal
STORE=/var/lib/iio-accel-cal
# What one boot leaves for the next (the model forgets everything at power-off).
BENCH_STATE=/var/lib/bench
PART=8451
DEV_NAME=mma$PART
BOARD_SEED=4242
mkdir -p "$BENCH_STATE"

# host_ask WHAT: tells the host runner the guest waits for it, prints its one-line
# answer. Fails when the answer does not come within 600 s.
host_ask() {
	# Straight to the line: a caller's $(...) must not swallow the question.
	echo "# bench-ask $1" >"$BENCH_TTY"
	read -r _answer <"$BENCH_TTY" || return 1
	printf '%s\n' "$_answer"
}

# board_up: waits for the IIO device udev created, sets DEV and CLIENT, and keeps the
# part powered so the model's registers show what the driver wrote.
board_up() {
	if ! wait_for 60 iio_dev_by_name "$DEV_NAME"; then
		not_ok "$DEV_NAME: the IIO device appears at boot" "none within 60 s"
		return 1
	fi
	DEV=$(iio_dev_by_name "$DEV_NAME")
	CLIENT=$(sim_info 0 client)
	echo on >"/sys/bus/i2c/devices/$CLIENT/power/control"
}

# store_file: the saved calibration of the board (not the six-position state).
store_file() {
	for _f in "$STORE"/*.json; do
		case $_f in *.six-state.json | *.unfinished-run.json) continue ;; esac
		[ -f "$_f" ] && echo "$_f" && return 0
	done
	return 1
}

# store_lsb FILE: the calibbias registers the file holds, space-separated.
store_lsb() {
	tr -d ' \n' <"$1" | sed -n 's/.*"calibbias_lsb":\[\([^]]*\)\].*/\1/p' | tr ',' ' '
}

# restore_unit: the installed unit udev started for the board's IIO device (DEV).
restore_unit() {
	echo "iio-accel-cal-restore@$(basename "$DEV").service"
}

# wait_restored: waits up to 30 s for the restore unit to have run and finished, prints
# "UNIT RESULT STATUS" (e.g. "... success 0"), its journal lines as comments.
wait_restored() {
	_u=$(restore_unit)
	_n=0
	while [ $_n -lt 300 ]; do
		if [ "$(systemctl show -P ExecMainStartTimestampMonotonic "$_u")" != 0 ] &&
			[ "$(systemctl show -P ActiveState "$_u")" != activating ]; then
			break
		fi
		sleep 0.1
		_n=$((_n + 1))
	done
	journalctl -b -q -o cat -u "$_u" | sed 's/^/#   /' >&2
	echo "$_u $(systemctl show -P Result "$_u") $(systemctl show -P ExecMainStatus "$_u")"
}

# check_restored DESC: the restore unit ran at this boot and succeeded; its journal and
# result are shown as comments.
check_restored() {
	_unit=$(wait_restored)
	log "restore unit: $_unit"
	check "$1" sh -c "echo '$_unit' | grep -q ' success 0\$'"
}
