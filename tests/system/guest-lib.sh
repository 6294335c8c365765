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

# The packages the image carries (tests/system/image.sh): previous/, new/, kernel/.
DEBS=/bench/debs
PKGS="mma845x-dkms iio-accel-cal"
export DEBIAN_FRONTEND=noninteractive

# deb_version DIR: the version of the packages in DIR (both are built together).
deb_version() {
	dpkg-deb -f "$1"/mma845x-dkms_*_all.deb Version
}

# apt_local DESC ARGS...: `apt ARGS -y` with its output as comments, one check that
# it exits 0; prints how long it took on fd 3 when that is open.
apt_local() {
	_desc=$1
	shift
	_t0=$(now_s)
	apt "$@" -y --no-install-recommends >/tmp/apt.out 2>&1
	_rc=$?
	_apt_s=$(calc %.1f 'b - a' a="$_t0" b="$(now_s)")
	grep -v -e '^WARNING: apt does not have a stable CLI' -e '^$' /tmp/apt.out | tail -n 25 |
		sed 's/^/#   /'
	check_eq "$_desc (exit 0, $_apt_s s)" 0 "$_rc"
}

# dkms_seconds VERSION KERNEL: how long DKMS's build of the driver took, from the start
# time its make.log opens with to the log's last write.
dkms_seconds() {
	_log=/var/lib/dkms/mma845x/$1/$2/x86_64/log/make.log
	[ -f "$_log" ] || _log=/var/lib/dkms/mma845x/$1/build/make.log
	_start=$(sed -n '2p' "$_log" 2>/dev/null)
	_a=$(date -d "$_start" +%s 2>/dev/null) || { echo nan; return; }
	echo $(($(stat -c %Y "$_log") - _a))
}

# check_dkms_built VERSION KERNEL: DKMS built and installed the driver VERSION for
# KERNEL, and depmod knows it; a failed build shows DKMS's own log.
check_dkms_built() {
	_st=$(dkms status -m mma845x -v "$1" -k "$2" 2>&1)
	log "dkms status: $_st"
	if ! check "DKMS: mma845x/$1 is installed for $2" sh -c "echo '$_st' | grep -q ': installed'"; then
		for _l in /var/lib/dkms/mma845x/"$1"/build/make.log /var/lib/dkms/mma845x/"$1"/"$2"/*/log/make.log; do
			[ -f "$_l" ] && tail -n 30 "$_l" | sed "s|^|#   DKMS failure, $_l: |"
		done
		return 1
	fi
	for _m in mma845x_core mma845x_i2c; do
		check "$_m.ko is under /lib/modules/$2/updates/dkms" \
			sh -c "ls /lib/modules/$2/updates/dkms/$_m.ko* >/dev/null"
	done
	check_eq "modinfo -k $2: mma845x_i2c is version $1" "$1" \
		"$(modinfo -k "$2" -F version mma845x_i2c 2>&1)"
}

# check_installed DIR: both packages of DIR are installed at their version, the helper
# says so too, and DKMS built the driver for the running kernel.
check_installed() {
	_v=$(deb_version "$1")
	for _p in $PKGS; do
		check_eq "$_p is installed at $_v" "install ok installed $_v" \
			"$(dpkg-query -W -f '${Status} ${Version}' "$_p" 2>&1)"
	done
	check "iio-accel-cal --version says $_v" sh -c "'$CAL' --version | grep -qF '$_v'"
	check_dkms_built "$_v" "$(uname -r)"
	echo "# bench-figure dkms_build_seconds=$(dkms_seconds "$_v" "$(uname -r)") apt_install_seconds=$_apt_s"
}

# store_sha: the checksum of the saved calibration's file, or "none".
store_sha() {
	_f=$(store_file) && sha256sum <"$_f" | cut -d' ' -f1 || echo none
}

# any_installed PKG...: true when dpkg has one of PKG installed.
any_installed() {
	dpkg-query -W -f '${Status}\n' "$@" 2>/dev/null | grep -qx 'install ok installed'
}

# install_fresh DIR: the first install on a board that has neither package, both of
# DIR's files in one apt run, then check_installed.
install_fresh() {
	check_fail "the board has neither package before the first install" any_installed $PKGS
	apt_local "apt install ./mma845x-dkms_*.deb ./iio-accel-cal_*.deb ($(deb_version "$1"))" \
		install "$1"/mma845x-dkms_*.deb "$1"/iio-accel-cal_*.deb || return 1
	check_installed "$1"
}
