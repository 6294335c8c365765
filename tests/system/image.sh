#!/usr/bin/env bash
# Assembles the full-system bench's boot files in OUT_DIR for a Debian DIST guest
# (bookworm, trixie):
#   disk.img   ext4 root filesystem (raw, persistent across the boots of one run)
#   initrd.gz  busybox early userspace that loads the disk and ext4 modules, then
#              hands over to systemd on the disk
#   vmlinuz    the guest's kernel (scripts/deb-guest.sh), from its image package
# The root filesystem is the cached tarball (rootfs.sh: debootstrap, the toolchain and
# the kernel's image and headers packages), the chip model (the simulated board, not
# part of an install), the bench's guest files (guest/) and scenarios, and the .deb
# files the stages install under /bench/debs: new/ (DEB_DIR, what make deb built),
# previous/ (PREV_DIR, the previous version's, optional) and kernel/ (the upgrade kernel
# of deb-guest.sh, when DIST has one). Nothing of the project is installed here: the
# guest installs the packages itself, and DKMS builds the driver there.
# Usage: tests/system/image.sh OUT_DIR DIST DEB_DIR [PREV_DIR]
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
cache=${MMA845X_CACHE:-$top/.cache}
usage="usage: image.sh OUT_DIR DIST DEB_DIR [PREV_DIR]"
out=$(realpath -m "${1:?$usage}")
dist=${2:?$usage}
deb_dir=${3:?$usage}
prev_dir=${4:-}
. "$top/scripts/kernels.sh"
. "$top/scripts/deb-guest.sh"
kernel=$(guest_kernel "$dist")
release=$(kernel_release "$kernel")
disk_size=${SYSTEM_DISK_SIZE:-4G}
version=$(cat "$top/VERSION")

say() { echo "image.sh: $*" >&2; }

[ "$(id -u)" -eq 0 ] || { say "needs root (file ownership in the image, debootstrap)"; exit 1; }
for f in "$deb_dir/mma845x-dkms_${version}_all.deb" "$deb_dir/iio-accel-cal_${version}_amd64.deb"; do
	[ -s "$f" ] || { say "no $f: run 'make deb'"; exit 1; }
done

tarball=$("$here/rootfs.sh" "$cache" "$dist")
"$top/scripts/build-modules.sh" "$kernel"

mkdir -p "$out"
staging=$out/staging
rm -rf "$staging"
mkdir -p "$staging"
tar --numeric-owner --xattrs -C "$staging" -xf "$tarball"
modules=$staging/usr/lib/modules/$release
[ -d "$modules" ] || { say "the rootfs has no $modules: its kernel package is missing"; exit 1; }

# The chip model: the board, not part of an install.
install -D -m 0644 "$top/build/$kernel/tests/chipsim/mma845x_sim.ko" "$modules/updates/mma845x_sim.ko"
depmod -b "$staging" "$release"

# What the stages install with apt, as a fleet gets it.
mkdir -p "$staging/bench/debs/new"
cp "$deb_dir/mma845x-dkms_${version}_all.deb" "$deb_dir/iio-accel-cal_${version}_amd64.deb" \
	"$staging/bench/debs/new/"
if [ -n "$prev_dir" ]; then
	mkdir -p "$staging/bench/debs/previous"
	cp "$prev_dir"/mma845x-dkms_*_all.deb "$prev_dir"/iio-accel-cal_*_amd64.deb "$staging/bench/debs/previous/"
fi
if [ -n "${GUEST_UPGRADE_KERNEL[$dist]:-}" ]; then
	upgrade=$(guest_debs_dir "$cache" "upgrade-$dist")
	[ -e "$upgrade/.complete" ] || { say "no upgrade kernel packages in $upgrade: run 'make deps'"; exit 1; }
	mkdir -p "$staging/bench/debs/kernel"
	cp "$upgrade"/*.deb "$staging/bench/debs/kernel/"
	read -r -a spec <<<"${GUEST_UPGRADE_KERNEL[$dist]}"
	echo "${spec[1]}" >"$staging/bench/debs/kernel/release"
fi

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
cp "$staging/boot/vmlinuz-$release" "$out/vmlinuz"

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
	# busybox insmod wants them plain; Debian 13's kernel ships them xz-compressed.
	case $name in
	*.xz) name=${name%.xz}; xz -dc "$path" >"$initrd/modules/$name" ;;
	*) cp "$path" "$initrd/modules/$name" ;;
	esac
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
