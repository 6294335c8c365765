#!/usr/bin/env bash
# Prints the path of a Debian bookworm amd64 root filesystem tarball for the full-system
# bench, building it with debootstrap first unless the cache already has the one this
# recipe (this script and packages.txt) describes.
# Usage: tests/system/rootfs.sh CACHE_DIR
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
cache=${1:?usage: rootfs.sh CACHE_DIR}
suite=bookworm
# The mirror this machine's apt uses, so a CI machine needs nothing else reachable.
mirror=$(sed -n 's/^URIs: *\(http[^ ]*debian\/*\)$/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null |
	head -n 1)
mirror=${mirror:-http://deb.debian.org/debian}

key=$(cat "$here/rootfs.sh" "$here/packages.txt" | sha256sum | cut -c1-16)
tarball=$cache/rootfs-$key.tar
if [ -s "$tarball" ]; then
	echo "$tarball"
	exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
	echo "rootfs.sh: debootstrap needs root" >&2
	exit 1
fi
mkdir -p "$cache"
work=$(mktemp -d "$cache/rootfs-build.XXXXXX")
cleanup() {
	# debootstrap mounts proc and sys in the target while it configures packages.
	for m in "$work/root/proc" "$work/root/sys"; do
		mountpoint -q "$m" && umount -l "$m"
	done
	rm -rf "$work"
}
trap cleanup EXIT

packages=$(grep -v -e '^#' -e '^$' "$here/packages.txt" | paste -sd, -)
echo "rootfs.sh: debootstrap $suite from $mirror with $packages" >&2
debootstrap --variant=minbase --arch=amd64 --include="$packages" \
	"$suite" "$work/root" "$mirror" >"$work/debootstrap.log" 2>&1 || {
	tail -n 30 "$work/debootstrap.log" >&2
	echo "rootfs.sh: debootstrap failed" >&2
	exit 1
}
rm -rf "$work/root/var/cache/apt/archives/"*.deb "$work/root/var/lib/apt/lists/"*_Packages
tar --numeric-owner --xattrs -C "$work/root" -cf "$work/rootfs.tar" .
mv "$work/rootfs.tar" "$tarball"
# Older recipes' tarballs are of no further use.
find "$cache" -maxdepth 1 -name 'rootfs-*.tar' ! -path "$tarball" -delete
echo "$tarball"
