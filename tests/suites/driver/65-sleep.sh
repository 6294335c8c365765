# System sleep through the PM core's device test mode (pm_test=devices: every
# device is suspended and resumed, without the platform sleeping): the driver's
# suspend cuts the supplies, and resume puts the whole configuration back.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/driver/common.inc

plan 11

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
check "system sleep ($SLEEP_MODE, device test) returns" sleep_test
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
