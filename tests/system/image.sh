#!/usr/bin/env bash
# Assembles the full-system bench's boot files in OUT_DIR:
#   disk.img   ext4 root filesystem (raw, persistent across the boots of one run)
#   initrd.gz  busybox early userspace that loads the disk and ext4 modules, then
#              hands over to systemd on the disk
#   vmlinuz    the cached Debian amd64 6.1 kernel
# The root filesystem is the cached debootstrap tarball (rootfs.sh) plus the kernel's
# modules, this project's driver and chip model, `make install` of the helper, udev rule
# and units, and the bench's own guest files (guest/) and scenarios.
# Usage: tests/system/image.sh OUT_DIR
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
cache=${MMA845X_CACHE:-$top/.cache}
out=$(realpath -m "${1:?usage: image.sh OUT_DIR}")
. "$top/scripts/kernels.sh"
kernel=amd64-6.1
release=$(kernel_release "$kernel")
kroot=$(kernel_root "$kernel" "$cache/kernels")
disk_size=${SYSTEM_DISK_SIZE:-2G}

say() { echo "image.sh: $*" >&2; }

[ "$(id -u)" -eq 0 ] || { say "needs root (file ownership in the image, debootstrap)"; exit 1; }
[ -d "$kroot/lib/modules/$release" ] || { say "no $kernel in $kroot: run 'make deps'"; exit 1; }

tarball=$("$here/rootfs.sh" "$cache/system")
"$top/scripts/build-modules.sh" "$kernel"

mkdir -p "$out"
staging=$out/staging
rm -rf "$staging"
mkdir -p "$staging"
tar --numeric-owner --xattrs -C "$staging" -xf "$tarball"

# The kernel's own modules, and the chip model (the board, not part of an install).
mkdir -p "$staging/usr/lib/modules"
cp -a "$kroot/lib/modules/$release" "$staging/usr/lib/modules/"
install -D -m 0644 "$top/build/$kernel/tests/chipsim/mma845x_sim.ko" \
	"$staging/usr/lib/modules/$release/updates/mma845x_sim.ko"

# The driver, helper, udev rule, restore unit and modprobe.d file as a user installs
# them (its depmod sees the chip model too).
say "make install DESTDIR=$staging PREFIX=/usr KDIR=<$kernel headers>"
make -C "$top" -s install DESTDIR="$staging" PREFIX=/usr \
	KDIR="$(kernel_kdir "$kernel" "$cache/kernels")" >&2

cp -a "$here/guest/." "$staging/"
# Root logs in on the console without a password: the guest is a throwaway test board.
sed -i 's/^root:[^:]*:/root::/' "$staging/etc/shadow"
echo mma845x-board >"$staging/etc/hostname"
wants=$staging/etc/systemd/system/multi-user.target.wants
ln -sf /etc/systemd/system/bench-board.service "$wants/bench-board.service"
ln -sf /etc/systemd/system/bench-stage.service "$wants/bench-stage.service"
ln -sf /lib/systemd/system/systemd-networkd.service "$wants/systemd-networkd.service"
# Timers and scrubbers only make a boot slower and its timing noisier.
for unit in apt-daily.timer apt-daily-upgrade.timer e2scrub_all.timer fstrim.timer \
	dpkg-db-backup.timer e2scrub_reap.service getty@tty1.service; do
	ln -sf /dev/null "$staging/etc/systemd/system/$unit"
done

# The repository's tests tree, at the same place as in the busybox bench.
mkdir -p "$staging/bench"
cp -a "$top/tests" "$staging/bench/"

rm -f "$out/disk.img"
mkfs.ext4 -q -F -L mma845x-root -d "$staging" "$out/disk.img" "$disk_size"
cp "$kroot/boot/vmlinuz-$release" "$out/vmlinuz"

# Early userspace: just enough to mount the disk.
initrd=$out/initrd
rm -rf "$initrd"
mkdir -p "$initrd/bin" "$initrd/dev" "$initrd/proc" "$initrd/sys" "$initrd/newroot" \
	"$initrd/modules"
cp /bin/busybox "$initrd/bin/busybox"
for applet in sh mount umount insmod switch_root sleep echo; do
	ln -s busybox "$initrd/bin/$applet"
done
order=()
declare -A seen=()
while read -r verb path _; do
	[ "$verb" = insmod ] || continue
	name=$(basename "$path")
	[ -z "${seen[$name]:-}" ] || continue
	seen[$name]=1
	cp "$path" "$initrd/modules/$name"
	order+=("$name")
done < <(modprobe -a -d "$staging" -S "$release" --show-depends virtio_pci virtio_blk ext4)
{
	echo '#!/bin/sh'
	echo 'mount -t proc proc /proc'
	echo 'mount -t sysfs sysfs /sys'
	echo 'mount -t devtmpfs devtmpfs /dev'
	for name in "${order[@]}"; do
		echo "insmod /modules/$name"
	done
	cat <<'INIT'
# The disk's node appears once virtio has probed it.
n=0
while [ ! -b /dev/vda ] && [ $n -lt 100 ]; do
	sleep 0.1
	n=$((n + 1))
done
if ! mount -t ext4 -o ro /dev/vda /newroot; then
	echo "initrd: cannot mount /dev/vda"
	exec sh
fi
umount /proc /sys
mount --move /dev /newroot/dev
exec switch_root /newroot /sbin/init
INIT
} >"$initrd/init"
chmod +x "$initrd/init"
(cd "$initrd" && find . | cpio -o -H newc --quiet | gzip -1) >"$out/initrd.gz"
say "disk $(du -h --apparent-size "$out/disk.img" | cut -f1) ($(du -sh "$staging" | cut -f1) used), initrd modules: ${order[*]}"
