# First boot of a guest that starts from this version: apt installs both packages
# from the image's files, with no network; DKMS builds the driver here, in the guest.
. /bench/tests/system/guest-lib.sh

install_fresh "$DEBS/new"
