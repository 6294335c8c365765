# Faults on the bus once the helper has started writing the offsets: it must put the
# as-found values back and exit non-zero.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

plan 18

# fault_part PART IDX: the fault on one part; the 8451 and the 8453 share one model and
# run side by side, each with its own fault.
fault_part() {
	local part=$1 idx=$2 tag="mma$1 fault" dev pair as_found pid rc
	local out=/tmp/fault.$1.log
	dev=$(iio_dev_by_name "mma$part")
	sim_set "$idx" seed 51
	sim_set "$idx" bias_ug $(seeded_bias 51)
	for pair in x:5 y:-7 z:3; do
		echo "${pair#*:}" >"$dev/in_accel_${pair%%:*}_calibbias"
	done
	as_found=$(off_regs "$idx")
	log "$tag: as-found OFF registers $as_found"
	sim_set "$idx" fail_errno 5
	# The helper's first OFF_X write opens the fault in the model: every transfer of the
	# 3 s after it fails, longer than the helper waits for a sample, then the bus recovers.
	sim_set "$idx" fail_after_write "47 3000"
	# Nothing here depends on how well the offset was measured before the write:
	# --samples 256 instead of the noise-derived count (about 900) leaves the estimate
	# to the stillness windows; the check after the write keeps its own noise-derived
	# length (under 256) either way.
	"$CAL" --store "$STORE" -d "mma$part" --samples 256 flat >"$out" 2>&1 &
	pid=$!
	wait "$pid"
	rc=$?
	log "$tag: OFF_X written $(off_writes "$idx") times, model window: $(sim_get "$idx" fail_after_write)"
	grep -v '^  ' "$out" | tail -n 6 | sed 's/^/#   /'
	check_range "$tag: exits non-zero (device error or aborted procedure)" 3 4 "$rc"
	check "$tag: it says the as-found calibbias was restored" \
		grep -q "restoring the as-found calibbias: done" "$out"
	check_eq "$tag: the as-found registers are back" "$as_found" "$(off_regs "$idx")"
	check_range "$tag: faults were injected" 1 100000000 "$(sim_counter "$idx" faults_injected)"
}

if helper_drv_up 8451,8453; then
	in_pair fault_part "8451 0" "8453 1"
	helper_drv_down
fi

# Random transfer failures all through the run: whatever happens, the board ends either
# calibrated or as found, never in between.
for seed in 52 53 54; do
	tag="random faults seed $seed"
	helper_drv_up 8452 seed=$seed || continue
	sim_set 0 bias_ug $(seeded_bias $seed)
	echo 9 >"$DEV/in_accel_y_calibbias"
	as_found=$(off_regs 0)
	sim_set 0 fail_rate_ppm 3000
	run_cal /tmp/rf.log -d mma8452 --timeout 20 flat
	rc=$?
	sim_set 0 fail_rate_ppm 0
	log "$tag: $(sim_counter 0 faults_injected) faults injected"
	if [ "$rc" -eq 0 ]; then
		check_truth 0 "$tag: passed, so calibrated"
	else
		# as many checks as a pass makes, so the plan holds either way
		check_range "$tag: failed with a device error or an aborted procedure" 3 4 "$rc"
		check "$tag: failed, and says the as-found calibbias was restored" \
			grep -q "restoring the as-found calibbias: done" /tmp/rf.log
		check_eq "$tag: failed (exit $rc), so as found" "$as_found" "$(off_regs 0)"
	fi
	helper_drv_down
done
# Unloading the driver after a bus fault during a buffered capture once leaked the
# trigger consumer's IRQ (a WARN in remove_proc_entry); this keeps that fixed.
dmesg_clean "no kernel warnings after faults during capture and unload"
bench_end
