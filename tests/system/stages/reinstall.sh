# apt remove of the helper, then apt install again: the store stays through the remove,
# and the reinstalled restore unit writes the same calibration back.
. /bench/tests/system/guest-lib.sh

board_up || exit 1
sha=$(store_sha)
check "a saved calibration exists before the remove" test "$sha" != none || exit 1
apt_local "apt remove iio-accel-cal" remove iio-accel-cal || exit 1
# It has no conffiles, so dpkg forgets it altogether.
check_fail "iio-accel-cal is not installed any more" any_installed iio-accel-cal
check_fail "the helper is gone" test -e "$CAL"
check_eq "the saved calibration is kept through the remove" "$sha" "$(store_sha)"
apt_local "apt install ./iio-accel-cal_*.deb again" install "$DEBS"/new/iio-accel-cal_*.deb || exit 1
check_eq "the saved calibration is the same after the reinstall" "$sha" "$(store_sha)"

# Registers to 0 (the helper's reset, with a scratch store so the saved file is not
# touched; writing 0 to in_accel_*_calibbias by hand left them as they were on
# 2026-12-17), then the reinstalled unit brings the calibration back.
"$CAL" -d "$DEV_NAME" --store "$BENCH_STATE/scratch-store" reset >/dev/null 2>&1
check_eq "the offset registers are 0 before the restore" "0 0 0 " "$(off_regs 0)"
systemctl restart "$(restore_unit)"
check_eq "the reinstalled restore unit succeeds" "success 0" \
	"$(systemctl show -P Result "$(restore_unit)") $(systemctl show -P ExecMainStatus "$(restore_unit)")"
check_eq "it wrote the kept calibration back" "$(cat "$BENCH_STATE/before.off")" "$(off_regs 0)"
