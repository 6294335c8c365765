# After a calibration with the previous version: apt installs this version's packages
# over it. DKMS drops the old driver and builds the new one; the store is left alone.
. /bench/tests/system/guest-lib.sh

old=$(deb_version "$DEBS/previous")
new=$(deb_version "$DEBS/new")
check "the new packages are a newer version ($new over $old)" dpkg --compare-versions "$new" gt "$old"
sha=$(store_sha)
apt_local "apt install the new packages over the old ($old -> $new)" \
	install "$DEBS"/new/mma845x-dkms_*.deb "$DEBS"/new/iio-accel-cal_*.deb || exit 1
check_installed "$DEBS/new"
check_fail "DKMS no longer has mma845x/$old" sh -c "dkms status -m mma845x | grep -qF 'mma845x/$old'"
check_eq "the upgrade left the saved calibration as it was" "$sha" "$(store_sha)"
