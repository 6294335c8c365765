#!/usr/bin/env bash
# Installs everything the project needs on Debian 12 (bookworm) or 13 (trixie),
# idempotently. Bench-only kernels are fetched with apt-get download and unpacked
# with dpkg -x into the cache directory, never installed on the host; they come
# through private apt states (scripts/kernels.sh), so the host's own sources and
# upgrades stay as they were. Kernels of the other release are built in a
# debootstrapped root of that release (scripts/buildroot.sh).
set -euo pipefail

top=$(cd "$(dirname "$0")/.." && pwd)
cache=${MMA845X_CACHE:-$top/.cache}
stamp=$cache/deps.stamp
. "$top/scripts/kernels.sh"
. "$top/scripts/buildroot.sh"
. "$top/scripts/deb-guest.sh"

if [ "$(id -u)" -ne 0 ]; then
	echo "make deps: needs root (apt-get install)" >&2
	exit 1
fi
dist=$(host_dist)
case $dist in
bookworm | trixie) ;;
*)
	echo "make deps: this machine runs '$dist'; the project supports Debian 12 (bookworm) and 13 (trixie)" >&2
	exit 1
	;;
esac
mkdir -p "$cache"

# Catch2 3 is in Debian 12's backports, dt-schema in Debian 13's.
declare -A FROM_MAIN=([bookworm]=dt-schema [trixie]=catch2)
declare -A FROM_BACKPORTS=([bookworm]=catch2 [trixie]=dt-schema)
need_update=0
backports=/etc/apt/sources.list.d/$dist-backports.sources
if [ ! -e "$backports" ]; then
	cat >"$backports" <<-SRC
		Types: deb
		URIs: $(debian_mirror)
		Suites: $dist-backports
		Components: main
		Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
	SRC
	need_update=1
fi
# arm64 guests get Debian's arm64 busybox and tools.
if ! dpkg --print-foreign-architectures | grep -qx arm64; then
	dpkg --add-architecture arm64
	need_update=1
fi
if [ "$need_update" = 1 ] || [ ! -e "$stamp" ]; then
	apt-get update -q
fi

host_packages=(
	build-essential bc bison flex kmod cpio gzip xz-utils zstd file pkg-config
	libelf-dev libssl-dev dwarves
	qemu-system-x86 qemu-system-arm busybox-static
	libiio-dev libiio-utils iiod i2c-tools
	libcli11-dev nlohmann-json3-dev libeigen3-dev libfmt-dev
	cmake clang-format sparse python3-ply python3-git
	device-tree-compiler gcc-aarch64-linux-gnu g++-aarch64-linux-gnu
	dkms systemd udev bash-completion debhelper dh-dkms lintian
	debootstrap e2fsprogs qemu-utils util-linux
)
DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
	"${host_packages[@]}" ${FROM_MAIN[$dist]}
DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
	-t "$dist-backports" ${FROM_BACKPORTS[$dist]}

# The private apt states of every release a bench kernel or build root comes from,
# and sid's for its sparse (below).
apt_private_update "$cache" sid
dists=(trixie)
for k in "${BENCH_KERNELS[@]}"; do
	dists+=("$(kernel_dist "$k")")
done
mapfile -t dists < <(printf '%s\n' "${dists[@]}" | sort -u)
for d in "${dists[@]}"; do
	apt_private_update "$cache" "$d"
done

# checkpatch.pl and its data files, from the source package of the oldest and the
# newest bench series: the newer one knows more, the older one is what 6.1-era
# reviewers ran. The newest also gives checker-valid.sh (below).
for src in "bookworm linux-source-6.1" "trixie linux-source-7.3 scripts/checker-valid.sh"; do
	read -r d pkg extra <<<"$src"
	files="scripts/checkpatch.pl scripts/spelling.txt scripts/const_structs.checkpatch $extra"
	checkpatch=$cache/checkpatch-${pkg#linux-source-}
	[ "$(cat "$checkpatch/.complete" 2>/dev/null)" = "$files" ] && continue
	rm -rf "$checkpatch" "$cache/checkpatch-debs"
	mkdir -p "$checkpatch" "$cache/checkpatch-debs"
	(cd "$cache/checkpatch-debs" && apt_private "$cache" "$d" download "$pkg") || {
		echo "make deps: cannot download $pkg for checkpatch" >&2
		exit 1
	}
	read -r -a patterns <<<"$files"
	dpkg-deb --fsys-tarfile "$cache"/checkpatch-debs/*.deb |
		tar -xO --wildcards '*/linux-source-*.tar.xz' |
		tar -xJ -C "$checkpatch" --strip-components=1 --wildcards "${patterns[@]/#/*/}"
	rm -rf "$cache/checkpatch-debs"
	chmod +x "$checkpatch/scripts/checkpatch.pl"
	echo "$files" >"$checkpatch/.complete"
done

# Bench kernels: images, modules and headers, unpacked per kernel.
for k in "${BENCH_KERNELS[@]}"; do
	fetch_kernel "$k" "$cache/kernels" "$cache"
	# Since 6.13 the headers' Makefile runs scripts/checker-valid.sh before sparse, but
	# Debian's headers packages leave that script out, so C=1 would quietly skip
	# sparse; it comes from the newest series' source (it is version-independent).
	common=$(sed -n "s|^include \(.*\)/Makefile$|\1|p" "$(kernel_kdir "$k" "$cache/kernels")/Makefile")
	if grep -qs checker-valid.sh "$common/Makefile" && [ ! -e "$common/scripts/checker-valid.sh" ]; then
		install -m 0755 "$cache/checkpatch-7.3/scripts/checker-valid.sh" "$common/scripts/"
	fi
done

# Debian 13's sparse (0.6.4) cannot parse 7.3's headers (__typeof_unqual__), and
# checker-valid.sh refuses it; sid's 0.6.5~rc1 can, and runs on Debian 13's C library.
# Unpacked into the cache, never installed; scripts/lint.sh uses it for Debian 13's kernels.
sparse_new=$cache/sparse-sid
if [ ! -x "$sparse_new/root/usr/bin/sparse" ]; then
	rm -rf "$sparse_new"
	mkdir -p "$sparse_new/debs"
	(cd "$sparse_new/debs" && apt_private "$cache" sid download sparse) || {
		echo "make deps: cannot download sid's sparse" >&2
		exit 1
	}
	dpkg -x "$sparse_new"/debs/sparse_*.deb "$sparse_new/root"
	rm -rf "$sparse_new/debs"
fi

# The full-system guests' kernel packages (scripts/deb-guest.sh).
guest_fetch "$cache"

# A root per other release: for that release's kernels, and Debian 13's for the
# helper's build and unit tests with Debian 13's toolchain.
for d in "${dists[@]}"; do
	[ "$d" = "$dist" ] || buildroot_make "$cache" "$d"
done

touch "$stamp"
echo "make deps: done"
