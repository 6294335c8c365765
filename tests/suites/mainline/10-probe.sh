# Debian's mma8452 binds to each simulated part and reports the part's identity and scale.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
plan 41

modprobe i2c-dev
for part in 8451 8452 8453; do
	log "MMA${part}Q"
	mainline_attach "$part" || { sim_unload; continue; }
	dev=$MAINLINE_DEV
	check_eq "mma$part: IIO name" "mma$part" "$(dev_read name)"
	who=$(i2cget -f -y "$(sim_info 0 bus)" 0x1c 0x0d)
	case $part in 8451) id=0x1a ;; 8452) id=0x2a ;; 8453) id=0x3a ;; esac
	check_eq "mma$part: WHO_AM_I through i2c-dev" "$id" "$who"
	# Mainline truncates 9.80665 / counts-per-g to the micro unit: allow that one unit.
	# The available scales in ascending order are the 2, 4 and 8 g ones.
	n=0
	for g in 2 4 8; do
		n=$((n + 1))
		want=$(awk -v c="$(part_counts_per_g "$part" "$g")" 'BEGIN { printf "%.7f", 9.80665 / c }')
		got=$(tr ' ' '\n' <"$dev/in_accel_scale_available" | grep . | sort -n | sed -n "${n}p")
		check_near "mma$part: ${g} g entry of in_accel_scale_available" "$want" "$got" 0.000001
	done
	want=$(awk -v c="$(part_counts_per_g "$part" 2)" 'BEGIN { printf "%.7f", 9.80665 / c }')
	check_near "mma$part: in_accel_scale after probe is the 2 g scale" "$want" "$(dev_read in_accel_scale)" 0.000001
	# The part's side of what probe configured, read without touching the bus.
	check_eq "mma$part: probe leaves XYZ_DATA_CFG at 2 g" 0 $(($(sim_reg 0 0x0e) & 3))
	ctrl1=$(sim_reg 0 0x2a)
	check_eq "mma$part: probe sets the part active" 1 $((ctrl1 & 1))
	check_eq "mma$part: probe sets DR to 50 Hz (DR=100)" 4 $(((ctrl1 >> 3) & 7))
	check_eq "mma$part: in_accel_sampling_frequency after probe" 50.000000 "$(dev_read in_accel_sampling_frequency)"
	check_range "mma$part: the model saw the probe's software reset" 1 100 "$(sim_counter 0 resets)"
	# With a wired interrupt mainline registers its data-ready trigger "<name>-dev<id>".
	id_n=${dev##*iio:device}
	check "mma$part: data-ready trigger mma$part-dev$id_n exists" \
		grep -qx "mma$part-dev$id_n" /sys/bus/iio/devices/trigger*/name
	mainline_detach
	check "mma$part: driver and model unload" test ! -e "$dev"
done
# The same probe on an adapter that reports a NAK as -ENXIO (the model's default, and
# what the I2C fault-code convention asks for): mainline retries its CTRL_REG2 poll only
# on -EIO, so it fails whenever the 100-200 us sleep after RST ends before the part's
# boot (1 ms in the model, an unverified figure). Five binds; the count is information.
sim_load parts=8451 addrs=0x1c nak_errno=6
client=$(sim_info 0 client)
modprobe mma8452
bound=0
for attempt in 1 2 3 4 5; do
	if [ -e "/sys/bus/i2c/drivers/mma8452/$client" ]; then
		bound=$((bound + 1))
		echo "$client" >/sys/bus/i2c/drivers/mma8452/unbind
	fi
	echo "$client" >/sys/bus/i2c/drivers/mma8452/bind 2>/dev/null
done
[ -e "/sys/bus/i2c/drivers/mma8452/$client" ] && bound=$((bound + 1))
log "with -ENXIO NAKs mainline bound $bound of 6 probes; the others gave up during the part's reset"
check_eq "every probe reset the part once (6 probes)" 6 "$(sim_counter 0 resets)"
MAINLINE_CLIENT=$client
mainline_detach

dmesg_clean "no kernel warnings while binding the three parts"
bench_end
