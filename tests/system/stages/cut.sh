# The store is rewritten in a loop (complete flat calibrations, each saved) until the
# host cuts the power (kill -9 of QEMU). Whenever the helper's temporary file shows,
# the stage says so: the host can cut right inside a save.
. /bench/tests/system/guest-lib.sh

board_up || exit 1
file=$(store_file) || { not_ok "a saved calibration exists before the cut" "none"; exit 1; }
# The temporary file mkstemp() makes beside the store file (not the one of the
# unfinished-run journal each run writes first: the cut is meant for the save) shows as
# an inotify event, waited on rather than polled: a polling loop takes the one CPU from
# the helper it watches.
inotifywait -m -e create --format %f "$STORE" 2>/tmp/watch.err | while read -r f; do
	case $f in
	".${file##*/}".*) echo "# bench-store-writing $f" ;;
	esac
done &
# Armed before the first save: one it missed would not be cut.
if ! wait_for 30 grep -q "Watches established" /tmp/watch.err; then
	not_ok "inotifywait watches $STORE" "$(tr '\n' ' ' </tmp/watch.err)"
	exit 1
fi
(
	while :; do
		if "$CAL" -d "$DEV_NAME" flat >/dev/null 2>&1; then
			sha256sum <"$file" | cut -d' ' -f1 >>"$BENCH_STATE/versions"
		fi
	done
) &
echo "# bench-cut-ready"
wait
