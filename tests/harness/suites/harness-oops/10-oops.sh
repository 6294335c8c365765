# Every check passes, then the console shows an oops: 1 passed, 1 failed (kernel-oops).
# Debian's kernels have no LKDTM to cause a real one, so this writes a kernel log line
# at KERN_ALERT in the shape an oops has; the host reads the console, not dmesg.
. /bench/tests/lib/bench.sh
plan 1
ok "the check before the oops"
printf '<1>BUG: kernel NULL pointer dereference, address: 0000000000000000 (bench harness self-test)\n' >/dev/kmsg
sleep 1
bench_end
