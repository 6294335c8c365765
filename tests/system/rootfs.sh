#!/usr/bin/env bash
# Prints the path of a Debian amd64 root filesystem tarball of release DIST (bookworm,
# trixie) for the full-system bench, building it first unless the cache already has the
# one this recipe describes: debootstrap minbase with packages.txt, then the guest
# kernel's own image and headers packages (make deps fetched them: debootstrap reads one
# suite, and they live in the security suite) installed with dpkg, so that dpkg knows
# the headers DKMS builds against. The key hashes this script, packages.txt and the
# names of those packages.
# Usage: tests/system/rootfs.sh CACHE_DIR DIST
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
cache=${1:?usage: rootfs.sh CACHE_DIR DIST}
suite=${2:?usage: rootfs.sh CACHE_DIR DIST}
. "$top/scripts/kernels.sh"
. "$top/scripts/deb-guest.sh"
mirror=$(debian_mirror)
debs=$(guest_debs_dir "$cache" "$(guest_kernel "$suite")")
[ -e "$debs/.complete" ] || {
	echo "rootfs.sh: no kernel packages in $debs: run 'make deps'" >&2
	exit 1
}

key=$( (cat "$here/rootfs.sh" "$here/packages.txt" && cd "$debs" && ls ./*.deb) | sha256sum | cut -c1-16)
tarball=$cache/system/rootfs/$suite-$key.tar
if [ -s "$tarball" ]; then
	echo "$tarball"
	exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
	echo "rootfs.sh: debootstrap needs root" >&2
	exit 1
fi
mkdir -p "$cache/system/rootfs"
work=$(mktemp -d "$cache/system/rootfs/.build.XXXXXX")
cleanup() {
	# debootstrap mounts proc and sys in the target while it configures packages.
	for m in "$work/root/proc" "$work/root/sys"; do
		mountpoint -q "$m" && umount -l "$m"
	done
	rm -rf "$work"
}
trap cleanup EXIT

packages=$(sed -n -e "s/^$suite: *//p" -e '/^[a-z0-9][a-z0-9.+-]*$/p' "$here/packages.txt" | paste -sd, -)
echo "rootfs.sh: debootstrap $suite from $mirror with $packages" >&2
debootstrap --variant=minbase --arch=amd64 --include="$packages" \
	"$suite" "$work/root" "$mirror" >"$work/debootstrap.log" 2>&1 || {
	tail -n 30 "$work/debootstrap.log" >&2
	echo "rootfs.sh: debootstrap failed" >&2
	exit 1
}

# The bench boots its own busybox initrd, never one built in the guest: this stands in
# for initramfs-tools, which the kernel image packages depend on, so installing a
# kernel does not spend a minute of emulated CPU on an initramfs nobody boots.
noinitrd=$work/bench-no-initramfs
mkdir -p "$noinitrd/DEBIAN"
cat >"$noinitrd/DEBIAN/control" <<CONTROL
Package: bench-no-initramfs
Version: 1
Architecture: all
Maintainer: mma845x full-system bench <bench@invalid>
Provides: linux-initramfs-tool
Description: the full-system bench boots a busybox initrd of its own
 Satisfies the kernel image packages' dependency on an initramfs tool.
CONTROL
dpkg-deb -b --root-owner-group "$noinitrd" "$work/root/tmp/bench-no-initramfs.deb" >/dev/null
mkdir -p "$work/root/tmp/kernel-debs"
cp "$debs"/*.deb "$work/root/tmp/kernel-debs/"
echo "rootfs.sh: dpkg -i $(cd "$debs" && echo *.deb)" >&2
unshare --mount --propagation private -- /bin/sh -euc '
	mount -t proc proc "$1/proc"
	mount --bind /dev "$1/dev"
	exec chroot "$1" /usr/bin/env -i PATH=/usr/bin:/bin:/usr/sbin:/sbin \
		DEBIAN_FRONTEND=noninteractive LANG=C.UTF-8 \
		sh -c "dpkg -i /tmp/bench-no-initramfs.deb /tmp/kernel-debs/*.deb"
' sh "$work/root" >>"$work/debootstrap.log" 2>&1 || {
	tail -n 30 "$work/debootstrap.log" >&2
	echo "rootfs.sh: installing the kernel packages failed" >&2
	exit 1
}
rm -rf "$work/root/tmp/"* "$work/root/var/cache/apt/archives/"*.deb "$work/root/var/lib/apt/lists/"*_Packages
tar --numeric-owner --xattrs -C "$work/root" -cf "$work/rootfs.tar" .
mv "$work/rootfs.tar" "$tarball"
# Older recipes' tarballs of this release are of no further use.
find "$cache/system/rootfs" -maxdepth 1 -name "$suite-*.tar" ! -path "$tarball" -delete
echo "$tarball"
