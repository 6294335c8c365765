# The store is rewritten in a loop (complete flat calibrations, each saved) until the
# host cuts the power (kill -9 of QEMU). Whenever the helper's temporary file shows,
# the stage says so: the host can cut right inside a save.
. /bench/tests/system/guest-lib.sh

board_up || exit 1
file=$(store_file) || { not_ok "a saved calibration exists before the cut" "none"; exit 1; }
(
	while :; do
		if "$CAL" -d "$DEV_NAME" flat >/dev/null 2>&1; then
			sha256sum <"$file" | cut -d' ' -f1 >>"$BENCH_STATE/versions"
		fi
	done
) &
echo "# bench-cut-ready"
# Polls for the temporary file mkstemp() makes beside the store file (not the one of the
# unfinished-run journal each run writes first: the cut is meant for the save).
while :; do
	for f in "$STORE/.${file##*/}".*; do
		if [ -e "$f" ]; then
			echo "# bench-store-writing $f"
			break
		fi
	done
done
