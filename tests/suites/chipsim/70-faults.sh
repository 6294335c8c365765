# Fault injection (fail_nth, fail_rate_ppm, fail_errno, stuck_ms), refused
# debugfs input, and an rmmod in the middle of traffic.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/chipsim/common.inc
plan 36

A=0x1c
c() { sim_counter 0 "$1"; }
xfer_err() { # prints i2ctransfer's complaint for one WHO_AM_I read
	i2ctransfer -y "$BUS" w1@$A 0x0d r1 2>&1 >/dev/null
}

chip_load parts=8451 seed=7 || exit 1
sim_set 0 reset_counters 1
sim_set 0 fail_nth 3
check "transfer 1 of 3 passes" rd $A 0x0d
check "transfer 2 of 3 passes" rd $A 0x0d
check_fail "transfer 3 fails" rd $A 0x0d
check "transfer 4 passes again" rd $A 0x0d
check_eq "faults_injected: 1" 1 "$(c faults_injected)"
check_eq "transfers counts the failed one too" 4 "$(c transfers)"
check_eq "fail_nth is spent" 0 "$(sim_get 0 fail_nth)"

sim_set 0 fail_nth 1
case $(xfer_err) in *"No such device"*) ok "default fail_errno is ENXIO (NAK)" ;;
*) not_ok "default fail_errno is ENXIO (NAK)" "$(xfer_err)" ;; esac
sim_set 0 fail_errno 5
sim_set 0 fail_nth 1
e=$(xfer_err)
case $e in *"Input/output error"*) ok "fail_errno 5 gives EIO" ;;
*) not_ok "fail_errno 5 gives EIO" "$e" ;; esac
check_fail "fail_errno refuses 7" sim_set 0 fail_errno 7
check_eq "and keeps 5" 5 "$(sim_get 0 fail_errno)"
sim_set 0 fail_errno 6

sim_set 0 reset_counters 1
sim_set 0 fail_rate_ppm 1000000
check_fail "rate 100 %: every transfer fails" rd $A 0x0d
check_fail "... every one" rd $A 0x0d
sim_set 0 fail_rate_ppm 250000
fails=0
i=0
while [ $i -lt 80 ]; do
	rd $A 0x0d >/dev/null 2>&1 || fails=$((fails + 1))
	i=$((i + 1))
done
check_range "rate 25 %: $fails of 80 failed" 8 32 "$fails"
check_eq "faults_injected matches" $((fails + 2)) "$(c faults_injected)"
sim_set 0 fail_rate_ppm 0
check_fail "fail_rate_ppm refuses more than 1e6" sim_set 0 fail_rate_ppm 1000001
check_fail "fail_rate_ppm refuses text" sim_set 0 fail_rate_ppm lots
check_eq "and stays 0" 0 "$(sim_get 0 fail_rate_ppm)"

sim_set 0 stuck_ms 400
t0=$(cut -d' ' -f1 /proc/uptime)
e=$(xfer_err)
t1=$(cut -d' ' -f1 /proc/uptime)
case $e in *"timed out"*) ok "a stuck bus fails with ETIMEDOUT" ;;
*) not_ok "a stuck bus fails with ETIMEDOUT" "$e" ;; esac
check "the transfer waited for the bus" awk -v a="$t0" -v b="$t1" 'BEGIN { exit !(b - a >= 0.3) }'
check_eq "after the stuck time the bus works" 26 "$(rd $A 0x0d)"
check_fail "stuck_ms refuses negative" sim_set 0 stuck_ms -5

check_fail "bias_ug refuses four numbers" sim_set 0 bias_ug 1 2 3 4
check_fail "gain_ppm refuses a fraction" sim_set 0 gain_ppm 0 0 0.5
check_fail "cross_ppm refuses five numbers" sim_set 0 cross_ppm 1 2 3 4 5
check_fail "noise_ug_rthz refuses negative" sim_set 0 noise_ug_rthz -1 99
check_fail "vibration refuses a frequency above 400 Hz" sim_set 0 vibration 1000 400001
check_fail "seed refuses text" sim_set 0 seed abc
check_fail "irq_test refuses an unknown trigger" sim_set 0 irq_test sideways
check_eq "refused writes left the defaults" "0 0 0|0 0 0|126 99|0 0|7" \
	"$(sim_get 0 bias_ug)|$(sim_get 0 gain_ppm)|$(sim_get 0 noise_ug_rthz)|$(sim_get 0 vibration)|$(sim_get 0 seed)"
check_fail "a read-only file refuses writes" sim_set 0 counters 1

# vibration moves the data; rmmod while sampling at 800 Hz and being read
sim_set 0 noise_ug_rthz 0 0
sim_set 0 vibration 500000 50000
standby_write $A 0x19
a=$(field 3 $(fresh $A 14))
b=$(field 3 $(fresh $A 14))
d=$(field 3 $(fresh $A 14))
check "vibration makes Z move" test "$a" != "$b" -o "$b" != "$d"
wr $A 0x2a 0x01
# The reader stops at a flag, not by a signal: killing the loop's shell left
# its i2ctransfer child running with /dev/i2c-N open, and that open file holds
# a reference on the model's adapter, so rmmod raced it and got EAGAIN.  An
# rmmod with an i2c-dev file open is refused by design; what this proves is
# that the model unloads cleanly right after traffic, still converting.
# The reader keeps its count of bursts in a file: the wait below is on that count, not
# on a guess of how fast a loaded guest runs, and the model must have counted each
# burst (one I2C_RDWR call) as one transfer.
stop=/tmp/70-faults.stop
bursts=/tmp/70-faults.bursts
rm -f "$stop"
echo 0 >"$bursts"
sim_set 0 reset_counters 1
(
	n=0
	while [ ! -e "$stop" ]; do
		burst $A 0x00 7 >/dev/null 2>&1 || break
		n=$((n + 1))
		echo "$n" >"$bursts"
	done
) &
reader=$!
reader_at() { [ "$(cat "$bursts")" -ge "$1" ]; }
check "the reader made 20 bursts" wait_for 20 reader_at 20
touch "$stop"
wait $reader
rm -f "$stop"
check_eq "the model counted each of the reader's bursts as one transfer" \
	"$(cat "$bursts")" "$(c transfers)"
rm -f "$bursts"
check "rmmod while active at 800 Hz" sim_unload
dmesg_clean "no kernel warnings"
bench_end
