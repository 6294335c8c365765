# The boot after the upgrade: the driver bound is the one DKMS built for the new version.
. /bench/tests/system/guest-lib.sh

new=$(deb_version "$DEBS/new")
check_eq "the loaded mma845x_i2c is version $new" "$new" "$(cat /sys/module/mma845x_i2c/version 2>&1)"
check_eq "the loaded mma845x_core is version $new" "$new" "$(cat /sys/module/mma845x_core/version 2>&1)"
