# The power fails after the helper has written the offset registers and before it has
# saved them: flat on a board whose offset has moved is held by the model in a stall
# after its OFF_Z write (the check after the write and the save are still to come), and
# the host cuts the power there. What is saved and what the registers hold are kept for
# the next boot, which must restore the old calibration and calibrate again.
. /bench/tests/system/guest-lib.sh

OFF_Z=49

board_up || exit 1
file=$(store_file) || { not_ok "a saved calibration exists before the cut" "none"; exit 1; }
sha256sum <"$file" | cut -d' ' -f1 >"$BENCH_STATE/writecut.sha"
store_lsb "$file" >"$BENCH_STATE/writecut.saved"
# The board's offset moves by 30 mg on every axis: the run must write registers other
# than the saved ones, or the cut could not tell a lost write from a kept one, and all
# three, or the driver's register cache would skip an unchanged OFF_Z and no stall would
# open.
. /etc/default/mma845x-sim-board
set -- $BOARD_BIAS_UG
sim_set 0 bias_ug "$(($1 + 30000)) $(($2 - 30000)) $(($3 + 30000))"
sync
sim_set 0 stall_after_write "$OFF_Z 60000"
"$CAL" -d "$DEV_NAME" --serial bench-board-1 flat >/tmp/writecut.out 2>&1 &
if ! wait_for 60 stalling 0; then
	not_ok "flat reached its OFF_Z write" "no stall within 60 s"
	sed 's/^/#   /' /tmp/writecut.out | tail -n 6
	exit 1
fi
# 30 mg is 15.4 LSB of 1.953 mg: each register moved by 14 to 17 LSB against the shift.
moved() {
	set -- $(cat "$BENCH_STATE/writecut.saved") $(off_regs 0)
	[ $# -eq 6 ] || return 1
	[ $(($4 - $1)) -le -14 ] && [ $(($4 - $1)) -ge -17 ] &&
		[ $(($5 - $2)) -ge 14 ] && [ $(($5 - $2)) -le 17 ] &&
		[ $(($6 - $3)) -le -14 ] && [ $(($6 - $3)) -ge -17 ]
}
check "flat wrote registers 14 to 17 LSB from the saved ones, against the 30 mg shift" moved
check_eq "the store file is not rewritten yet" "$(cat "$BENCH_STATE/writecut.sha")" \
	"$(sha256sum <"$file" | cut -d' ' -f1)"
log "cut with OFF $(off_regs 0)written, $(cat "$BENCH_STATE/writecut.saved") saved"
# Nothing is synced here: what reaches the disk is what the helper itself made durable.
echo "# bench-cut-now"
# The host cuts the power on that line: a guest still here did not lose it.
sleep 600
not_ok "the host cut the power" "still running 600 s after asking"
exit 1
