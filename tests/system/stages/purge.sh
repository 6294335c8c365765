# apt purge of both packages: the unit, the udev rule, the modprobe.d file and every
# DKMS-built module are gone; the store and the board's saved calibration stay.
. /bench/tests/system/guest-lib.sh

sha=$(store_sha)
check "a saved calibration exists before the purge" test "$sha" != none || exit 1
apt_local "apt purge iio-accel-cal mma845x-dkms" purge $PKGS || exit 1
for p in $PKGS; do
	check_fail "$p is not installed any more" any_installed "$p"
done
check "the store $STORE is kept" test -d "$STORE"
check_eq "the saved calibration is kept, unchanged" "$sha" "$(store_sha)"
for d in /lib /usr/lib; do
	check_fail "no iio-accel-cal-restore@.service in $d/systemd/system" \
		test -e "$d/systemd/system/iio-accel-cal-restore@.service"
	check_fail "no 70-iio-accel-cal.rules in $d/udev/rules.d" test -e "$d/udev/rules.d/70-iio-accel-cal.rules"
done
check_fail "systemd knows no iio-accel-cal-restore@.service" \
	sh -c "systemctl list-unit-files 'iio-accel-cal-restore@*' | grep -q iio-accel-cal"
check_fail "the modprobe.d blacklist is gone" test -e /etc/modprobe.d/mma845x.conf
left=$(find /lib/modules/ -name 'mma845x_core.ko*' -o -name 'mma845x_i2c.ko*' 2>/dev/null)
check_eq "no mma845x module is left under /lib/modules" "" "$left"
# stdout only: bookworm's dkms 3.0.10 printed "echo: write error: Broken pipe" on stderr here.
check_eq "DKMS has no mma845x" "" "$(dkms status -m mma845x 2>/dev/null)"
check_fail "the driver's source is gone from /usr/src" sh -c "ls -d /usr/src/mma845x-* 2>/dev/null | grep -q ."
