# System sleep through the PM core's device test mode (pm_test=devices: every
# device is suspended and resumed, without the platform sleeping): the driver's
# suspend cuts the supplies, and resume puts the whole configuration back. The
# line stays enabled through it (it may be shared): the driver only waits for a
# running handler, which kprobes on disable_irq() and synchronize_irq() show.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/driver/common.inc

plan 13

drv_up mma8451 parts=8451 || exit 1
sim_set 0 noise_ug_rthz 0 0
set -- $(attr in_accel_scale_available)
put in_accel_scale "$2"
put in_accel_z_calibbias -40
put in_accel_sampling_frequency 400
configured=$(cfg_regs)
z=$(attr in_accel_z_raw)
check_eq "z is 1 g minus 40/512 g at 4 g" $((2048 - 40 * 2048 / 512)) "$z"
# hold the part awake across the sleep, as a reader would
enable_scan
check "buffer running before sleep" put buffer/enable 1
cycles=$(sim_counter 0 power_cycles)
irq=$(sim_info 0 int1_irq)
T=$EV_TRACE
: >"$T/trace"
kprobe_on mma845x_dis 'disable_irq irq=$arg1:u32'
kprobe_on mma845x_sync 'synchronize_irq irq=$arg1:u32'
check "system sleep ($SLEEP_MODE, device test) returns" sleep_test
kprobe_stop mma845x_dis
kprobe_stop mma845x_sync
check "suspend waited for the handler: synchronize_irq($irq)" \
	grep -q "mma845x_sync:.* irq=$irq\$" "$T/trace"
check_fail "suspend left the line enabled: no disable_irq($irq)" \
	grep -q "mma845x_dis:.* irq=$irq\$" "$T/trace"
kprobe_off mma845x_dis
kprobe_off mma845x_sync
before=$(attr buffer/data_available)
check_range "the supplies were cut during sleep" $((cycles + 1)) 1000 "$(sim_counter 0 power_cycles)"
# Half a second at 400 Hz in the model's time; the buffer may trail the part by a
# FIFO watermark (32) and the read in progress, so half of it is a safe floor.
check "200 conversions after resume" wait_samples 0 200
check_range "the buffer fills again after resume" $((before + 100)) 100000 "$(attr buffer/data_available)"
check "buffer stops" put buffer/enable 0
check_eq "every configuration register restored after system sleep" "$configured" "$(cfg_regs)"
check_eq "z still has its calibbias" "$z" "$(attr in_accel_z_raw)"
check_eq "no write while active" 0 "$(violations)"
drv_down
dmesg_clean "dmesg clean"
bench_end
