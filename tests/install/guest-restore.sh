# The boot unit's command on the bench (tests/install/check runs this scenario): a driver
# probe resets the part, and `restore --if-present` exactly as the unit runs it puts the
# saved registers back. With nothing saved it writes nothing and exits 0; with a damaged
# file it exits 5 and writes nothing. udev and systemd themselves run in tests/system/.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

STORE=/tmp/install-store
# As ExecStart= in dist/systemd/iio-accel-cal-restore@.service.in; check compares the two.
unit_restore() { # store iio-id
	"$CAL" --store "$1" -d "$2" restore --if-present
}
# The model's true 0 g offset (micro-g, with the registers applied), per axis.
truth() {
	sim_get 0 truth_offset_ug
}

helper_drv_up 8451 seed=31 || exit 1
sim_set 0 bias_ug 31000 -22000 45000
run_cal /tmp/flat.log -d mma8451 --serial SN-INSTALL flat
check_eq "flat calibrates the seeded board" 0 $?
left=$(off_regs 0)
truth_calibrated=$(truth)
log "as left: OFF $left, true offset $truth_calibrated ug"

# A probe resets the part, as a boot does.
modprobe -r mma845x_i2c && modprobe mma845x_i2c
check "the driver probes again" wait_for 5 iio_dev_by_name mma8451
DEV=$(iio_dev_by_name mma8451)
id=${DEV##*/}
echo on >"/sys/bus/i2c/devices/$(sim_info 0 client)/power/control"
check_eq "the probe reset the offset registers" "0 0 0 " "$(off_regs 0)"

unit_restore "$STORE" "$id" >/tmp/restore.log 2>&1
check_eq "restore --if-present -d $id exits 0" 0 $?
sed 's/^/#   /' /tmp/restore.log
check_eq "the registers are those flat left" "$left" "$(off_regs 0)"
check_eq "the true offset is what it was after calibration" "$truth_calibrated" "$(truth)"

writes=$(off_writes 0)
unit_restore /tmp/no-store "$id" >/tmp/restore.log 2>&1
check_eq "nothing saved: exit 0" 0 $?
check "nothing saved: it says so" grep -q "no saved calibration.*nothing written" /tmp/restore.log
check_eq "nothing saved: no register written" "$writes" "$(off_writes 0)"
check_fail "nothing saved: no store directory created" test -e /tmp/no-store

saved=
for f in "$STORE"/*.json; do
	case $f in *.six-state.json) ;; *) saved=$f ;; esac
done
check "flat left a saved calibration" test -f "$saved"
mkdir -p /tmp/damaged-store
sed 's/"procedure": "flat"/"procedure": "flut"/' "$saved" >"/tmp/damaged-store/${saved##*/}"
check_fail "the damaged copy differs from the saved file" cmp -s "$saved" "/tmp/damaged-store/${saved##*/}"
unit_restore /tmp/damaged-store "$id" >/tmp/restore.log 2>&1
check_eq "damaged file: exit 5" 5 $?
check "damaged file: the checksum is named" grep -q "checksum mismatch" /tmp/restore.log
check_eq "damaged file: no register written" "$writes" "$(off_writes 0)"

dmesg_clean "no kernel warnings"
helper_drv_down
bench_end
