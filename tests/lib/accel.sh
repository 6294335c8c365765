# Accelerometer helpers shared by the suites; source after bench.sh.
# Part facts come from mma845x-facts.md; the noise figure from the chip model.

# Output counts per g of PART (8451, 8452, 8453) at full scale G (2, 4 or 8).
part_counts_per_g() {
	local _c
	case $1 in
	8451) _c=4096 ;;
	8452) _c=1024 ;;
	8453) _c=256 ;;
	*) return 1 ;;
	esac
	case $2 in
	2) echo "$_c" ;;
	4) echo $((_c / 2)) ;;
	8) echo $((_c / 4)) ;;
	*) return 1 ;;
	esac
}

# Output counts one OFF_X/Y/Z register LSB (1/512 g) moves the output by, as a decimal.
part_counts_per_off_lsb() {
	local _c
	_c=$(part_counts_per_g "$1" "$2") || return 1
	awk -v c="$_c" 'BEGIN { printf "%g\n", c / 512 }'
}

# Standard deviation in counts of one output sample of the model, at full scale G and
# oversampling ratio OSR: the model specifies its noise density at normal mode, 400 Hz
# (OSR 4) over ODR/2, so one output averaged over OSR conversions has
# sigma = density x sqrt(800 / OSR) (Documentation/chip-model.md). The density is read
# from the model, so a scenario that changes it gets the matching tolerance.
sim_sigma_counts() { # idx part range_g osr [lnoise]
	local _c _d
	_c=$(part_counts_per_g "$2" "$3") || return 1
	_d=$(sim_get "$1" noise_ug_rthz | awk -v l="${5:-0}" '{ print l ? $2 : $1 }') || return 1
	calc %.4f 'd * root(800 / osr) * 1e-6 * c' d="$_d" osr="$4" c="$_c"
}

# Reads N fresh samples of one IIO attribute and prints "mean stdev" (stdev over N-1).
attr_stats() { # file n
	local _i _vals _v
	_i=0
	_vals=
	while [ "$_i" -lt "$2" ]; do
		read -r _v <"$1" || return 1
		case $_v in '' | *[!0-9-]*) return 1 ;; esac
		_vals="$_vals $_v"
		_i=$((_i + 1))
	done
	printf '%s\n' "$_vals" | awk "$BENCH_AWK_ROOT"' {
		for (i = 1; i <= NF; i++) s += $i
		m = s / NF
		for (i = 1; i <= NF; i++) q += ($i - m) * ($i - m)
		printf "%.3f %.3f\n", m, (NF > 1 ? root(q / (NF - 1)) : 0)
	}'
}

# The uptime clock in seconds, as a decimal.
now_s() {
	cut -d' ' -f1 /proc/uptime
}

# ---------------------------------------------------------------- Debian's mma8452 on the model
# Loads the model with one PART at 0x1c and Debian's mma8452, waits for its IIO device
# and sets MAINLINE_DEV and MAINLINE_CLIENT. The board it builds, unless told otherwise:
# - the adapter reports a NAK as -EIO (nak_errno=5), as some real adapters do: mainline
#   polls CTRL_REG2 100-200 us after setting RST and retries only on -EIO, so with
#   -ENXIO its probe fails whenever the part is still booting (10-probe shows it);
# - vdd and vddio are shared rails that stay on (the model holds them through
#   supply_test): mainline runtime-suspends during its own probe and cuts its supplies,
#   and after that power cycle it restores only CTRL_REG1 (60-supplies shows it);
# - runtime PM is held on (power/control = on): mainline polls STATUS before resuming
#   the device, so after its 2 s autosuspend reads fail (70-autosuspend shows it).
# MAINLINE_BOARD="switched-supplies" leaves the supplies to the driver; MAINLINE_NAK
# sets nak_errno; MAINLINE_RPM=auto leaves runtime PM alone.
mainline_attach() { # part [model args...]
	local _part=$1 _tries _rails
	shift
	sim_load parts="$_part" addrs=0x1c nak_errno="${MAINLINE_NAK:-5}" "$@" || return 1
	MAINLINE_CLIENT=$(sim_info 0 client)
	if [ "${MAINLINE_BOARD:-shared-supplies}" = shared-supplies ]; then
		for _rails in vdd vddio; do
			sim_set 0 supply_test "$_rails" 1 ||
				{ not_ok "model holds $_rails on" "supply_test write failed"; return 1; }
		done
	fi
	if ! modprobe mma8452; then
		not_ok "modprobe mma8452" "modprobe failed"
		return 1
	fi
	MAINLINE_PROBES=1
	while ! wait_for 0.3 iio_dev_by_name "mma$_part"; do
		if [ "$MAINLINE_PROBES" -ge "${MAINLINE_BIND_TRIES:-30}" ]; then
			dmesg | tail -n 5 | sed 's/^/#   /'
			not_ok "mma8452 probes the simulated MMA${_part}Q" "no IIO device named mma$_part after $MAINLINE_PROBES probes"
			return 1
		fi
		echo "$MAINLINE_CLIENT" >/sys/bus/i2c/drivers/mma8452/bind 2>/dev/null
		MAINLINE_PROBES=$((MAINLINE_PROBES + 1))
	done
	[ "$MAINLINE_PROBES" -eq 1 ] || log "mma$_part: mainline's probe succeeded at attempt $MAINLINE_PROBES"
	MAINLINE_DEV=$(iio_dev_by_name "mma$_part")
	if [ "${MAINLINE_RPM:-on}" = on ]; then
		echo on >"/sys/bus/i2c/devices/$MAINLINE_CLIENT/power/control" ||
			{ not_ok "mainline's runtime PM held on" "power/control write failed"; return 1; }
	fi
	return 0
}

# Unbinds first: mainline's trigger holds its own module and its regulators hold the
# model's, so neither module unloads while the driver is bound.
mainline_detach() {
	[ -e "/sys/bus/i2c/drivers/mma8452/$MAINLINE_CLIENT" ] &&
		echo "$MAINLINE_CLIENT" >/sys/bus/i2c/drivers/mma8452/unbind
	modprobe -r mma8452
	sim_unload
}

# Writes an attribute of the mainline device; fails with the kernel's error.
dev_write() { # attr value
	printf '%s\n' "$2" >"$MAINLINE_DEV/$1"
}

dev_read() { # attr
	cat "$MAINLINE_DEV/$1"
}

# Switches mainline's full scale to G by writing the matching in_accel_scale.
mainline_set_range() { # part range_g
	local _s
	_s=$(awk -v c="$(part_counts_per_g "$1" "$2")" 'BEGIN { printf "%.6f\n", 9.80665 / c }')
	# Mainline's table is truncated to the micro unit; pick its entry nearest ours.
	_s=$(tr ' ' '\n' <"$MAINLINE_DEV/in_accel_scale_available" |
		awk -v want="$_s" 'NF { d = $1 - want; if (d < 0) d = -d; if (best == "" || d < bd) { best = $1; bd = d } }
			END { print best }')
	dev_write in_accel_scale "$_s"
}

# wait_samples IDX N: returns once part IDX has converted N more samples. A wait in
# the model's own time: a "nothing happened" check after it has seen N conversions,
# however slowly the loaded host ran the guest; fails after 30 s of wall time, which
# only a part that stopped converting reaches.
wait_samples() {
	_ws_goal=$(($(sim_counter "$1" samples_generated) + $2))
	wait_for 30 samples_reached "$1" "$_ws_goal"
}
samples_reached() { # IDX COUNT
	[ "$(sim_counter "$1" samples_generated)" -ge "$2" ]
}
