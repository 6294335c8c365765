# First boot: the board as found, then `iio-accel-cal flat` calibrates it and saves the
# calibration in the installed store; what the model shows is kept for the next boot.
. /bench/tests/system/guest-lib.sh

board_up || exit 1
check_restored "a board never calibrated: the restore unit passes"
check "the restore unit logged that nothing was saved" \
	sh -c "journalctl -b -q -o cat -u '$(restore_unit)' | grep -q 'no saved calibration'"
check_fail "no calibration is saved before the first one" store_file
check_eq "as found: the offset registers are 0" "0 0 0 " "$(off_regs 0)"
. /etc/default/mma845x-sim-board
check_eq "as found: the true offset is the factory bias" "$BOARD_BIAS_UG" \
	"$(sim_get 0 truth_offset_ug)"

t0=$(now_s)
"$CAL" -d "$DEV_NAME" --serial bench-board-1 flat >/tmp/flat.out 2>&1
rc=$?
log "iio-accel-cal flat: exit $rc after $(calc %.1f 'b - a' a="$t0" b="$(now_s)") s"
sed 's/^/#   /' /tmp/flat.out | tail -n 12
check_eq "flat exits 0" 0 "$rc" || exit 1
check_truth 0 "after flat"
file=$(store_file)
check "flat saved the calibration in $STORE" test -s "$file" || exit 1
check "the helper accepts the saved file (show)" "$CAL" -d "$DEV_NAME" show
check_eq "the file holds the registers written" "$(off_regs 0)" "$(store_lsb "$file") "

off_regs 0 >"$BENCH_STATE/before.off"
sim_get 0 truth_offset_ug >"$BENCH_STATE/before.truth"
sha256sum <"$file" | cut -d' ' -f1 >"$BENCH_STATE/versions"
sync
log "before the reboot: OFF $(cat "$BENCH_STATE/before.off")| truth $(cat "$BENCH_STATE/before.truth")"
