# iiod serves the board on the network: the host's iio-accel-cal calibrates it through
# ip:127.0.0.1:PORT (QEMU forwards the port to iiod's 30431). The same board, from the
# same as-found state and the same noise seed, is calibrated locally first; both true
# residuals must agree within one offset-register step, and both cycle times are kept.
. /bench/tests/system/guest-lib.sh

board_up || exit 1
station=$BENCH_STATE/station-store
rm -rf "$station"
check "iiod is running (Debian's unit)" systemctl is-active -q iiod.service || exit 1

# as_found: the offset registers back to 0 and the noise restarted from the seed.
as_found() {
	"$CAL" -d "$DEV_NAME" --store "$station" reset >/dev/null &&
		sim_set 0 seed "$BOARD_SEED"
}

check "local: back to as found" as_found || exit 1
t0=$(now_s)
"$CAL" -d "$DEV_NAME" --store "$station" --serial local-1 flat >/tmp/local.out 2>&1
rc=$?
local_s=$(calc %.2f 'b - a' a="$t0" b="$(now_s)")
tail -n 6 /tmp/local.out | sed 's/^/#   /'
check_eq "local: flat exits 0" 0 "$rc" || exit 1
local_truth=$(sim_get 0 truth_offset_ug)
local_off=$(off_regs 0)
log "local flat: $local_s s, OFF $local_off| truth $local_truth"

check "network: back to as found" as_found || exit 1
answer=$(host_ask network-flat) || { not_ok "the host answers" "no line from the host"; exit 1; }
log "host: $answer"
net_rc=$(echo "$answer" | sed -n 's/.*rc=\([0-9]*\).*/\1/p')
net_s=$(echo "$answer" | sed -n 's/.*seconds=\([0-9.]*\).*/\1/p')
check_eq "network: the host's flat over iiod exits 0" 0 "$net_rc"
net_truth=$(sim_get 0 truth_offset_ug)
log "network flat: ${net_s:-?} s, OFF $(off_regs 0)| truth $net_truth"
check_truth 0 "after flat over iiod"
# One OFF step is 1e6/512 ug: two roundings to nearest of the same offset can differ
# by at most one step when the measured offset lies near a half step.
set -- $local_truth $net_truth
for axis in x y z; do
	check_range "network vs local: true $axis residuals within one OFF step (1953 ug)" \
		-1954 1954 $(($4 - $1))
	shift
done
echo "# bench-figure local_seconds=$local_s network_seconds=${net_s:-nan} local_truth_ug=$(echo $local_truth | tr ' ' ',') network_truth_ug=$(echo $net_truth | tr ' ' ',')"

# The board goes on with its production calibration.
check "the saved calibration is written back after the station runs" \
	"$CAL" -d "$DEV_NAME" restore
check_eq "the offset registers are the saved ones again" \
	"$(cat "$BENCH_STATE/before.off")" "$(off_regs 0)"
