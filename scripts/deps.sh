#!/usr/bin/env bash
# Installs everything the project needs on Debian 12 (bookworm), idempotently.
# Bench-only kernels are fetched with apt-get download and unpacked with dpkg -x
# into the cache directory, never installed on the host.
set -euo pipefail

top=$(cd "$(dirname "$0")/.." && pwd)
cache=${MMA845X_CACHE:-$top/.cache}
stamp=$cache/deps.stamp
. "$top/scripts/kernels.sh"

if [ "$(id -u)" -ne 0 ]; then
	echo "make deps: needs root (apt-get install)" >&2
	exit 1
fi

backports=/etc/apt/sources.list.d/bookworm-backports.sources
need_update=0
if [ ! -e "$backports" ]; then
	cat >"$backports" <<'SRC'
Types: deb
URIs: http://deb.debian.org/debian
Suites: bookworm-backports
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
	need_update=1
fi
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
	cmake clang-format sparse linux-source-6.1 python3-ply python3-git
	device-tree-compiler dt-schema gcc-aarch64-linux-gnu g++-aarch64-linux-gnu
	dkms systemd udev bash-completion
	debootstrap e2fsprogs qemu-utils
)
DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
	"${host_packages[@]}"
DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
	-t bookworm-backports catch2

# checkpatch.pl and its data files come from Debian's kernel source tarball.
checkpatch=$cache/checkpatch
if [ ! -x "$checkpatch/scripts/checkpatch.pl" ]; then
	mkdir -p "$checkpatch"
	tarball=$(ls /usr/src/linux-source-6.1.tar.* | head -n 1)
	tar -xf "$tarball" -C "$checkpatch" --strip-components=1 \
		--wildcards '*/scripts/checkpatch.pl' '*/scripts/spelling.txt' \
		'*/scripts/const_structs.checkpatch'
fi

# Bench kernels: images, modules and headers, unpacked per kernel.
for k in "${BENCH_KERNELS[@]}"; do
	fetch_kernel "$k" "$cache/kernels"
done

touch "$stamp"
echo "make deps: done"
