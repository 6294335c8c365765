# The boot after a power cut between the helper's register write and its save (writecut):
# the model came up with every register at its default, the restore unit wrote the old
# calibration back, and the next calibration runs to the end.
. /bench/tests/system/guest-lib.sh

board_up || exit 1
file=$(store_file) || { not_ok "the store file is there after the cut" "none"; exit 1; }
check_restored "the restore unit succeeded"
check_eq "the store file is the calibration saved before the cut" \
	"$(cat "$BENCH_STATE/writecut.sha")" "$(sha256sum <"$file" | cut -d' ' -f1)"
check_eq "the offset registers are the saved ones, not the lost write" \
	"$(cat "$BENCH_STATE/writecut.saved") " "$(off_regs 0)"
# The board's offset is the factory one again (bench-board.service), the one the saved
# calibration was made for.
check_truth 0 "restored after the cut"
# The cut run had made its unfinished-run journal durable (written, fsynced, renamed)
# before it touched the part; the restore unit at boot finds it and reports the run.
check "the restore unit found the cut run's unfinished-run journal" sh -c \
	"journalctl -b -q -o cat -u '$(restore_unit)' | grep -q 'flat run started .* did not finish'"
"$CAL" -d "$DEV_NAME" --serial bench-board-1 flat >/tmp/unsaved.out 2>&1
rc=$?
sed 's/^/#   /' /tmp/unsaved.out | tail -n 8
check_eq "the next flat exits 0" 0 "$rc"
check_truth 0 "after the next flat"
check_fail "the next run leaves no unfinished-run journal" \
	sh -c "ls '$STORE'/*.unfinished-run.json"
check_eq "the store holds the registers the next run wrote" "$(off_regs 0)" \
	"$(store_lsb "$(store_file)") "
# Its registers are the old ones again (the board is back at its factory offset), but the
# file must be a new save: its time and run differ.
check_fail "the next run saved a new file" \
	test "$(cat "$BENCH_STATE/writecut.sha")" = "$(sha256sum <"$(store_file)" | cut -d' ' -f1)"
