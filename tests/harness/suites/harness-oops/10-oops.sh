# Every check passes, then the console shows an oops and the kernel log a lockdep
# report: 1 passed, 2 failed (kernel-oops, debug-findings). Debian's kernels have no
# LKDTM to cause a real one, so this writes kernel log lines in their shape: the oops
# at KERN_ALERT, which the host reads on the console, the lockdep line at KERN_WARNING,
# which it reads in the dmesg dump.
. /bench/tests/lib/bench.sh
plan 1
ok "the check before the oops"
printf '<1>BUG: kernel NULL pointer dereference, address: 0000000000000000 (bench harness self-test)\n' >/dev/kmsg
printf '<4>WARNING: possible circular locking dependency detected (bench harness self-test)\n' >/dev/kmsg
sleep 1
bench_end
