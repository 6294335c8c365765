# Bus faults at 1% and at 20% during mixed use: the errors reach the caller, the
# kernel stays clean, and once the faults stop every attribute and register agrees
# again and capture works.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 31

# nth N WORDS...: the Nth word, with builtins only.
nth() {
	_k=$1
	shift
	shift $((_k - 1))
	echo "$1"
}

# mixed_use ROUNDS: raw reads, configuration writes and short captures; prints how
# many operations failed.
mixed_use() {
	_fails=0
	_i=0
	while [ $_i -lt "$1" ]; do
		for _a in x y z; do
			attr in_accel_${_a}_raw >/dev/null 2>&1 || _fails=$((_fails + 1))
		done
		put in_accel_x_calibbias $((_i % 50)) 2>/dev/null || _fails=$((_fails + 1))
		put in_accel_scale "$(nth $((_i % 3 + 1)) $SCALES)" 2>/dev/null || _fails=$((_fails + 1))
		put in_accel_sampling_frequency "$(nth $((_i % 3 + 1)) 400 200 800)" 2>/dev/null ||
			_fails=$((_fails + 1))
		if [ $((_i % 10)) -eq 0 ]; then
			echo 1 >"$DEV/buffer/enable" 2>/dev/null || _fails=$((_fails + 1))
			sleep 0.2
			echo 0 >"$DEV/buffer/enable" 2>/dev/null || _fails=$((_fails + 1))
		fi
		_i=$((_i + 1))
	done
	echo $_fails
}

# past_hundredths T: the uptime clock, in hundredths of a second, has passed T.
past_hundredths() {
	read -r _up _ </proc/uptime
	[ "${_up%.*}${_up#*.}" -gt "$1" ]
}

# consistent: the attributes match the part's registers.
consistent() {
	wake || return 1
	_fs=$(($(sim_reg 0 0x0e) & 3))
	_dr=$((($(sim_reg 0 0x2a) >> 3) & 7))
	[ "$(attr in_accel_scale)" = "$(nth $((_fs + 1)) $SCALES)" ] || return 1
	[ "$(attr in_accel_sampling_frequency)" = "$(nth $((_dr + 1)) $RATES)" ] || return 1
	for _a in x y z; do
		[ "$(attr in_accel_${_a}_calibbias)" = "$(sim_reg_s8 0 "$(off_reg $_a)")" ] || return 1
	done
	[ $(($(sim_reg 0 0x2a) & 1)) = 1 ] || return 1
}

drv_up mma8451 parts=8451 || exit 1
sim_set 0 noise_ug_rthz 0 0
enable_scan
SCALES=$(attr in_accel_scale_available)
RATES=$(attr in_accel_sampling_frequency_available)

for ppm in 10000 200000; do
	pct=$((ppm / 10000))%
	f0=$(sim_counter 0 faults_injected)
	sim_set 0 fail_rate_ppm $ppm
	fails=$(mixed_use 30)
	sim_set 0 fail_rate_ppm 0
	injected=$(($(sim_counter 0 faults_injected) - f0))
	log "$pct: $injected faults injected, $fails operations failed"
	check_range "$pct: faults were injected" 1 100000 "$injected"
	if [ $ppm -ge 200000 ]; then
		check_range "$pct: the errors reached the caller" 1 100000 "$fails"
	fi
	check "$pct: a raw read works once the faults stop" attr in_accel_z_raw
	check "$pct: calibbias write works" put in_accel_x_calibbias 17
	check "$pct: scale write works" put in_accel_scale "$(echo $SCALES | cut -d' ' -f2)"
	check "$pct: rate write works" put in_accel_sampling_frequency 100
	check "$pct: attributes and registers agree" consistent
	check_eq "$pct: z reads 1 g at 4 g" 2048 "$(attr in_accel_z_raw)"
	check "$pct: capture works" capture 1 /tmp/f.bin
	set -- $(scan_stats /tmp/f.bin 2)
	# at most what the model made: a loaded host stretches the nominal second
	check_rate "$pct: the part converted" 100 1
	check_range "$pct: about 100 samples in 1 s" 80 "$CAP_GENERATED" "$1"
	check_eq "$pct: captured z is 1 g" "2048 2048" "$6 $7"
	check_eq "$pct: no write while active" 0 "$(violations)"
done

# a stuck bus: the read fails within bounded time and the next one works
wake
read -r up _ </proc/uptime
# the stuck time ends 500 ms after this write (plus a tick of the uptime clock)
stuck_end=$((${up%.*}${up#*.} + 51))
sim_set 0 stuck_ms 500
t0=$(date +%s)
check_fail "stuck bus: the read fails" attr in_accel_z_raw
check_range "stuck bus: it fails within 3 s" 0 3 $(($(date +%s) - t0))
check "stuck bus: the stuck time ends" wait_for 2 past_hundredths "$stuck_end"
check_eq "stuck bus: then reads work again" 2048 "$(attr in_accel_z_raw)"
check "stuck bus: attributes and registers agree" consistent
drv_down
dmesg_clean "dmesg clean"
bench_end
