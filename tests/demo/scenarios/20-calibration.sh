# The main job on the simulated board, through this project's driver: a board with a
# factory bias is calibrated on six faces by iio-accel-cal in operator mode, the
# calibration is saved, a reboot wipes the part's offset registers, and `restore`
# brings the calibration back.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

part=8451
dev=mma$part
seed=31
samples=32
# The tool's own default store, as on a production board.
STORE=/var/lib/iio-accel-cal
six_out=/tmp/demo-six.out
six_err=/tmp/demo-six.err

# board_row LABEL: one line of the register/truth table for the board as it is now.
board_row() {
	# shellcheck disable=SC2046 # the two helpers print three numbers each
	set -- "$1" $(off_regs 0) $(sim_get 0 truth_offset_ug)
	printf '  %-22s | %6s %5s %5s | %8s %8s %8s\n' "$@"
}

table_head() {
	log "  board                  |  OFF_X OFF_Y OFF_Z | true 0 g offset (ug)"
	log "                         |  (LSB = 1/512 g)   |        x        y        z"
	log "  -----------------------+--------------------+---------------------------"
}

log ""
log "=== 1. The board as found ==="
log "A simulated MMA8451Q with this project's driver (mma845x_core + mma845x_i2c) on"
log "$(uname -r). The model is given a factory 0 g offset, as a real part has"
log "(typically +/-17 mg, here a seeded one of a few tens of mg)."
helper_drv_up "$part" seed=$seed || exit 1
bias=$(seeded_bias $seed)
sim_set 0 bias_ug $bias
osr=$(cat "$DEV/in_accel_oversampling_ratio")
cpg=$(part_counts_per_g "$part" 2)
sigma=$(sim_sigma_counts 0 "$part" 2 "$osr")
tol=$(calc %.1f '5 * s / root(n) + 1' s="$sigma" n="$samples")
log ""
log "  factory bias set in the model (bias_ug):   $bias"
log "  driver's in_accel_{x,y,z}_calibbias:       $(cat "$DEV/in_accel_x_calibbias") $(cat "$DEV/in_accel_y_calibbias") $(cat "$DEV/in_accel_z_calibbias")"
log ""
log "What the driver reads lying flat, +Z up (mean of $samples raw samples per axis, $cpg counts per g):"
log "  axis | raw counts | expected | offset (mg)"
log "  -----+------------+----------+------------"
set -- $bias
for axis in x y z; do
	bias_axis=$1
	shift
	gravity=0
	[ $axis = z ] && gravity=$cpg
	mean=$(iio_mean "$DEV/in_accel_${axis}_raw" "$samples") || mean=nan
	log "$(awk -v a=$axis -v m="$mean" -v g=$gravity -v c="$cpg" 'BEGIN {
		printf "  %-4s | %10.1f | %8d | %+10.2f", a, m, g, (m - g) * 1000 / c }')"
	want=$(calc %.1f 'g + b * c / 1e6' g=$gravity b="$bias_axis" c="$cpg")
	check_near "as found: the driver's $axis reads the factory bias ($want counts +/-$tol)" \
		"$want" "$mean" "$tol"
done
log ""
found_row=$(board_row "as found")
table_head
log "$found_row"
log ""

log "=== 2. Six-position calibration, operator mode ==="
log "iio-accel-cal -d $dev six: the tool asks for the faces still to do, recognises"
log "the face from the gravity vector, waits until the board is still and averages."
log "The demo plays the operator: it turns the simulated board to each face, tilting"
log "it in between, and finally lays it down for the tool to verify its result."
rm -f "$STORE"/*.json
sim_set 0 orientation 577350 577350 577350
t0=$(now_s)
"$CAL" -d "$dev" --timeout 60 six >"$six_out" 2>"$six_err" &
pid=$!
for face in +Z -X +Y -Z +X -Y; do
	sim_set 0 orientation "$face"
	wait_for 40 grep -q "averaging face $face: " "$six_err" ||
		not_ok "six: the tool measured face $face" "no progress line for $face"
	sim_set 0 orientation 577350 -577350 577350
	sleep 0.3
done
wait_for 20 grep -q "lay the board still on any face to verify" "$six_err" ||
	not_ok "six: the tool asks for a face to verify on" "no prompt"
sim_set 0 orientation +Z
wait "$pid"
rc=$?
log ""
log "What the operator saw (prompts and measurements; the waiting lines left out):"
grep -e '^>>> ' -e '^averaging ' -e 'verify' "$six_err" | sed 's/^/#   /'
log ""
log "The tool's table of results ($(awk -v a="$t0" -v b="$(now_s)" 'BEGIN { printf "%.1f", b - a }') s, exit $rc):"
sed 's/^/#   /' "$six_out"
check_eq "six: exits 0 (pass)" 0 "$rc"
check "six: the table ends with result: PASS" grep -q "result: PASS" "$six_out"
left=$(off_regs 0)
truth_left=$(sim_get 0 truth_offset_ug)
set -- $truth_left
for axis in x y z; do
	check_range "six: true $axis offset within +/-$RESIDUAL_MAX_UG ug" \
		-$RESIDUAL_MAX_UG $RESIDUAL_MAX_UG "$1"
	shift
done
log ""
calibrated_row=$(board_row "calibrated")
table_head
log "$found_row"
log "$calibrated_row"
log ""

log "=== 3. The saved calibration ==="
log "The offset registers are volatile, so the tool saves what it wrote in its store,"
log "one file per device, written atomically and checksummed:"
saved=
for f in "$STORE"/*.json; do
	case $f in *.six-state.json) continue ;; esac
	[ -f "$f" ] && saved=$f
done
if [ -n "$saved" ]; then
	log "  \$ cat $saved"
	sed 's/^/#   /' "$saved"
	file_lsb=$(tr -d ' \n' <"$saved" | sed -n 's/.*"calibbias_lsb":\[\([^]]*\)\].*/\1/p' | tr ',' ' ')
	check_eq "saved file holds the registers written" "$left" "$file_lsb "
else
	not_ok "the calibration is saved in $STORE" "no file there"
fi
log ""

log "=== 4. A reboot ==="
log "The supply is cut (the model's power_loss: every register back to its default)"
log "and the driver is loaded afresh, as at boot; its probe resets the part as well."
modprobe -r mma845x_i2c
modprobe -r mma845x_core
sim_set 0 power_loss 1
if modprobe mma845x_i2c && wait_for 5 iio_dev_by_name "$dev"; then
	DEV=$(iio_dev_by_name "$dev")
	echo on >"/sys/bus/i2c/devices/$(sim_info 0 client)/power/control"
else
	not_ok "the driver comes back after the reboot" "no IIO device $dev"
	exit 1
fi
log ""
reboot_row=$(board_row "after the reboot")
table_head
log "$calibrated_row"
log "$reboot_row"
check_eq "reboot: the offset registers are back to 0" "0 0 0 " "$(off_regs 0)"
check_eq "reboot: the factory bias is back in full" "$bias" "$(sim_get 0 truth_offset_ug)"
log ""

log "=== 5. iio-accel-cal restore ==="
log "Run at boot: writes the saved calibration back into the registers."
log "  \$ iio-accel-cal -d $dev restore"
"$CAL" -d "$dev" restore >/tmp/demo-restore.out 2>&1
rc=$?
sed 's/^/#   /' /tmp/demo-restore.out
check_eq "restore: exits 0" 0 "$rc"
log ""
table_head
log "$reboot_row"
log "$(board_row "after restore")"
check_eq "restore: the registers hold the calibration again" "$left" "$(off_regs 0)"
check_eq "restore: the true offset is the calibrated one again" "$truth_left" "$(sim_get 0 truth_offset_ug)"
set -- $(sim_get 0 truth_offset_ug)
for axis in x y z; do
	check_range "restore: true $axis offset within +/-$RESIDUAL_MAX_UG ug" \
		-$RESIDUAL_MAX_UG $RESIDUAL_MAX_UG "$1"
	shift
done
log ""
helper_drv_down
dmesg_clean "no kernel warnings during the demo"
bench_end
