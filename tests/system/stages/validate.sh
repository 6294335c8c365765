# The boot after a power cut: the store file is the old or the new calibration, whole.
# The helper's own validation (its checksum and fields) decides, as the restore unit's.
. /bench/tests/system/guest-lib.sh

board_up || exit 1
file=$(store_file)
check "the store file is there after the cut" test -s "$file" || exit 1
check "the helper accepts the store file (show)" "$CAL" -d "$DEV_NAME" show
"$CAL" -d "$DEV_NAME" show 2>&1 | grep -i -e refused -e corrupt | sed 's/^/#   /'
check_restored "the restore unit succeeded"
check_eq "the offset registers are the file's" "$(store_lsb "$file") " "$(off_regs 0)"
check_truth 0 "restored after the cut"
sha=$(sha256sum <"$file" | cut -d' ' -f1)
saves=$(wc -l <"$BENCH_STATE/versions")
if grep -qx "$sha" "$BENCH_STATE/versions"; then
	log "the file is a version the loop logged ($saves logged saves so far)"
else
	log "the file is a save newer than the last one the loop logged ($saves logged)"
fi
temps=0
for f in "$STORE"/.*.json.*; do
	[ -e "$f" ] && temps=$((temps + 1))
done
log "temporary files left by cuts: $temps"
ls -la "$STORE" | sed 's/^/#   /'
