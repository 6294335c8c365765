#!/usr/bin/env bash
# Runs `udevadm test` for one made-up IIO device against one rules file, inside a private
# mount namespace (run it under `unshare -m --propagation private`): a tmpfs /sys holds
# only that device and its I2C parent, the rule directories hold only the rules file, and
# /run and /dev are tmpfs too, so the host's udev database and /dev are never touched.
#   fake-sysfs-udev.sh RULES-FILE DRIVER KERNEL-NAME ACTION
# Prints udevadm's output (diagnostics, then the device's properties).
set -euo pipefail
rules=$1 driver=$2 kname=$3 action=$4

mount -t tmpfs fake-sysfs /sys
client=/sys/devices/platform/i2c-sim.0/i2c-3/3-001c
dev=$client/$kname
mkdir -p /sys/bus/iio/devices "/sys/bus/i2c/drivers/$driver" "$dev"
ln -s ../../../../../bus/i2c "$client/subsystem"
ln -s "../../../../../bus/i2c/drivers/$driver" "$client/driver"
printf 'DRIVER=%s\nMODALIAS=i2c:mma8451\n' "$driver" >"$client/uevent"
echo mma8451 >"$client/name"
ln -s ../../../../../../bus/iio "$dev/subsystem"
case $kname in
iio:device*)
	printf 'MAJOR=250\nMINOR=0\nDEVNAME=%s\nDEVTYPE=iio_device\n' "$kname" >"$dev/uevent"
	echo 250:0 >"$dev/dev"
	;;
*)
	printf 'DEVTYPE=iio_trigger\n' >"$dev/uevent"
	;;
esac
echo mma8451 >"$dev/name"

for d in /usr/lib/udev/rules.d /usr/local/lib/udev/rules.d /lib/udev/rules.d; do
	if [ -d "$d" ]; then
		mount -t tmpfs empty-rules "$d"
	fi
done
mount -t tmpfs only-these-rules /etc/udev/rules.d
cp "$rules" /etc/udev/rules.d/
mount -t tmpfs fake-run /run
mount -t tmpfs fake-dev /dev

# systemd's own udev tests use a tmpfs /sys the same way; this variable lets sd-device
# accept it.
SYSTEMD_DEVICE_VERIFY_SYSFS=0 udevadm test --action="$action" "$dev" 2>&1
