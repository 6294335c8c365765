# The driver's probe with each of its allocations failed in turn: a bind through sysfs
# with the Nth slab allocation of the binding task failed (/proc/self/fail-nth), for
# N = 1, 2, ... until the bind succeeds. Every failed bind must return an error and
# leave no driver link, IIO device or trigger behind, with no warning in the log; the
# bind that succeeds gives a working device, the modules come out, and kmemleak finds
# nothing the failed binds lost. A failure in debugfs under the probe (best effort by
# the kernel's design) may leave the device bound, and that device must work.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 13

FS=/sys/kernel/debug/failslab
D=/sys/bus/i2c/drivers/mma845x
KML=/sys/kernel/debug/kmemleak
# Far above what a probe allocates: a bind that never succeeds ends the loop here.
MAX_N=3000
# A failure the kernel forces on a __GFP_NOWARN allocation leaves no trace, and its
# caller may fall back and bind anyway: one good bind does not show that N passed the
# last allocation of the bind. RUN_OUT good binds in a row do (each is unbound again).
RUN_OUT=30

check "failslab and kmemleak are in this kernel" test -w "$FS/ignore-gfp-wait" -a -w "$KML" || exit 1
# Objects from the boot and earlier scenarios are not this scenario's to report.
echo clear >"$KML"
drv_up mma8451 parts=8451 || exit 1
sim_set 0 noise_ug_rthz 0 0
client=$(sim_info 0 client)
check "unbind" sh -c "echo $client >$D/unbind"
base_iio=$(ls /sys/bus/iio/devices | wc -l)
check_eq "no IIO device once unbound" 0 "$base_iio"

# fail-nth counts only the sites failslab lets through: sleeping allocations too (the
# default skips them, and a probe makes almost only those). probability 0 keeps every
# other task's allocations whole; times -1 lifts the default limit of one failure per
# boot, which left every N after the first failing nothing. Each forced failure is logged with its stack, which
# shows whether it landed in the driver; the rate limit would drop most of them.
saved=
for f in ignore-gfp-wait probability times verbose verbose_ratelimit_interval_ms; do
	read -r v <"$FS/$f"
	saved="$saved $f=$v"
done
echo N >"$FS/ignore-gfp-wait"
echo 0 >"$FS/probability"
echo -1 >"$FS/times"
echo 2 >"$FS/verbose"
echo 0 >"$FS/verbose_ratelimit_interval_ms"

n=1
bad_rc='' left='' warned='' broken='' in_probe=0 absorbed=0 bound=0 good_in_a_row=0
while [ $n -le $MAX_N ] && [ $good_in_a_row -lt $RUN_OUT ]; do
	mark="mma845x-failslab: N=$n."
	echo "$mark" >/dev/kmsg
	# One process opens the bind file, arms fail-nth, then writes: the allocations
	# counted are those of that one write(2), the bind and the probe it runs.
	sh -c 'exec 3>"$1/bind" && echo "$2" >/proc/self/fail-nth && echo "$3" >&3' \
		failslab "$D" "$n" "$client" 2>/dev/null
	rc=$?
	win=$(dmesg | awk -v m="$mark" 'index($0, m) { keep = 1; next } keep')
	if [ -e "$D/$client" ]; then
		# A bind that succeeded with an allocation of the probe failed would be a probe
		# that ignored the error; a failed write here would be one that did not say so.
		# Past the probe the driver core tolerates some failures (its uevent), which
		# are not this driver's.
		# fail-nth fails one allocation, so the window holds one forced failure's stack.
		# debugfs is best effort by the kernel's rule (its callers must not check it):
		# regmap's register directory failing under the probe leaves a bound device, which
		# must then work like any other.
		[ $rc -eq 0 ] || bad_rc="$bad_rc $n(bound, exit $rc)"
		case $win in *mma845x_core_probe* | *mma845x_i2c_probe*)
			case $win in
			*debugfs_create_*)
				absorbed=$((absorbed + 1))
				z=$(cat "$(iio_dev_by_name mma8451)/in_accel_z_raw" 2>/dev/null)
				[ "$z" = 4096 ] || broken="$broken $n(z '$z')" ;;
			*) bad_rc="$bad_rc $n(bound though an allocation of the probe failed)" ;;
			esac ;;
		esac
		[ $good_in_a_row -eq 0 ] && bound=$n
		good_in_a_row=$((good_in_a_row + 1))
		echo "$client" >"$D/unbind" 2>/dev/null || bad_rc="$bad_rc $n(no unbind)"
		n=$((n + 1))
		continue
	fi
	good_in_a_row=0
	[ $rc -ne 0 ] || bad_rc="$bad_rc $n(exit 0, not bound)"
	[ "$(ls /sys/bus/iio/devices | wc -l)" = "$base_iio" ] || left="$left $n"
	case $win in *mma845x_core_probe* | *mma845x_i2c_probe*) in_probe=$((in_probe + 1)) ;; esac
	printf '%s\n' "$win" | grep -qE 'WARNING|BUG|Oops|general protection|Unable to handle' &&
		warned="$warned $n"
	n=$((n + 1))
done
for kv in $saved; do
	echo "${kv#*=}" >"$FS/${kv%%=*}"
done

log "binds succeeded from N=$bound on ($good_in_a_row in a row by N=$((n - 1))), $in_probe failed binds with the failure inside the driver's probe, $absorbed bound with a debugfs failure under it"
check_eq "$RUN_OUT good binds in a row within $MAX_N allocations" $RUN_OUT "$good_in_a_row"
check "the last good bind stays bound" sh -c "echo $client >$D/bind"
check_eq "every failed bind returned an error, the good one none" "" "$bad_rc"
check_eq "no failed bind left an IIO device or trigger behind" "" "$left"
check_eq "no warning in the log of any failed bind" "" "$warned"
check_eq "every bind with a debugfs failure under its probe works ($absorbed)" "" "$broken"
# The first allocations are the sysfs write's and the driver core's; the count shows
# that the failures reached the driver, and went on through its probe.
check_range "failures landed inside the driver's probe" 1 $MAX_N "$in_probe"
DEV=$(iio_dev_by_name mma8451)
check_eq "the device bound at last works" 4096 "$(attr in_accel_z_raw)"
check "the modules come out" sh -c "modprobe -r $DRV_MODULE && modprobe -r mma845x_core"
sim_unload
# kmemleak reports an object only once it is 5 s old and two scans found no reference
# to it: the kernel's own minimum age, which no handshake can shorten.
echo scan >"$KML"
sleep 6
echo scan >"$KML"
check_eq "kmemleak finds no unreferenced object" "" "$(grep -m 5 'unreferenced object' "$KML")"
bench_end
