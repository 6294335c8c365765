# Every boot: the chip model came from modules-load.d, and udev loaded this project's
# driver by the I2C client's modalias; nothing asked for the driver by name.
. /bench/tests/system/guest-lib.sh

board_up || exit 1
alias=$(cat "/sys/bus/i2c/devices/$CLIENT/modalias")
check_eq "the model's client $CLIENT has the modalias i2c:$DEV_NAME" "i2c:$DEV_NAME" "$alias"
check "modprobe resolves $alias to mma845x_i2c" \
	sh -c "modprobe --resolve-alias '$alias' | grep -qx mma845x_i2c"
driver=$(basename "$(readlink "/sys/bus/i2c/devices/$CLIENT/driver")")
check_eq "$CLIENT is bound to this project's driver" mma845x "$driver"
check "mma845x_i2c is loaded" test -d /sys/module/mma845x_i2c
check_fail "Debian's mma8452 is not loaded" test -d /sys/module/mma8452
# Loaded by modalias means: no boot configuration names the driver.
check_fail "no modules-load.d or /etc/modules entry names the driver" \
	grep -rqsw -e mma845x_i2c -e mma845x_core /etc/modules-load.d /usr/lib/modules-load.d \
	/run/modules-load.d /etc/modules
check_eq "the model runs with the board's fixed seed" "$BOARD_SEED" \
	"$(cat /sys/module/mma845x_sim/parameters/seed)"
log "boot $(cat /proc/sys/kernel/random/boot_id): $(uname -r), $(systemctl is-system-running)"
