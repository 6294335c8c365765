# After a reboot (the model was loaded afresh: every register at its default, as after
# a power cycle) the restore unit has written the saved calibration back.
. /bench/tests/system/guest-lib.sh

board_up || exit 1
check_restored "the restore unit ran at boot and succeeded"
set -- $(cat "$BENCH_STATE/before.off")
check "the unit's journal says it wrote X $1 Y $2 Z $3" sh -c \
	"journalctl -b -q -o cat -u '$(restore_unit)' | grep -q 'restore: calibbias X $1 Y $2 Z $3 LSB'"
check_eq "the offset registers are those before the reboot" \
	"$(cat "$BENCH_STATE/before.off")" "$(off_regs 0)"
check_eq "the true residual is the one before the reboot" \
	"$(cat "$BENCH_STATE/before.truth")" "$(sim_get 0 truth_offset_ug)"
check_truth 0 "after the restore"
