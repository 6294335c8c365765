# A kernel upgrade on an installed board: apt installs a second kernel's image and
# headers packages (Debian 12's backports 6.12, scripts/deb-guest.sh), and DKMS builds
# the driver for it with no one asking. The board keeps running the old kernel.
. /bench/tests/system/guest-lib.sh

release=$(cat "$DEBS/kernel/release")
v=$(deb_version "$DEBS/new")
check_fail "the upgrade kernel $release is not installed yet" test -d "/lib/modules/$release/kernel"
apt_local "apt install linux-image-$release and its headers" install "$DEBS"/kernel/*.deb || exit 1
check "the kernel $release is installed" test -s "/boot/vmlinuz-$release"
check_dkms_built "$v" "$release"
echo "# bench-figure kernel_upgrade_dkms_build_seconds=$(dkms_seconds "$v" "$release") kernel_upgrade_apt_seconds=$_apt_s"
check_dkms_built "$v" "$(uname -r)"
