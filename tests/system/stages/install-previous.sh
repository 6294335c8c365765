# First boot of the Debian 12 guest: the previous version's packages, as a board
# installed from the last release has them. DKMS builds that driver here, in the guest.
. /bench/tests/system/guest-lib.sh

install_fresh "$DEBS/previous"
