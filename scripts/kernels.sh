# The kernels the bench boots: one entry each, sourced by deps.sh and the VM harness.
# name -> "arch release image-package header-packages..."
# Kernel ABI names are pinned here, in one place, so every run boots the same kernel.
declare -A BENCH_KERNEL_SPEC=(
	[amd64-6.1]="amd64 6.1.0-58-amd64 linux-image-6.1.0-58-amd64 linux-headers-6.1.0-58-amd64 linux-headers-6.1.0-58-common linux-kbuild-6.1"
	[amd64-6.12]="amd64 6.12.95+deb12-amd64 linux-image-6.12.95+deb12-amd64 linux-headers-6.12.95+deb12-amd64 linux-headers-6.12.95+deb12-common linux-kbuild-6.12.95+deb12"
	[arm64-6.1]="arm64 6.1.0-58-arm64 linux-image-6.1.0-58-arm64:arm64 linux-headers-6.1.0-58-arm64:arm64 linux-headers-6.1.0-58-common linux-kbuild-6.1"
)
BENCH_KERNELS=(amd64-6.1 amd64-6.12 arm64-6.1)

kernel_field() { # name index
	local spec
	read -r -a spec <<<"${BENCH_KERNEL_SPEC[$1]:?unknown kernel $1 (known: ${BENCH_KERNELS[*]})}"
	echo "${spec[$2]}"
}
kernel_arch() { kernel_field "$1" 0; }
kernel_release() { kernel_field "$1" 1; }
kernel_root() { echo "$2/$1/root"; } # name cache-dir
kernel_kdir() { echo "$(kernel_root "$1" "$2")/usr/src/linux-headers-$(kernel_release "$1")"; }

# Downloads a kernel's packages and unpacks them under <cache>/<name>/root.
# The host-arch kbuild package goes into every root: its tools run on the host.
fetch_kernel() { # name cache-dir
	local name=$1 cache=$2 spec root debs pkg
	read -r -a spec <<<"${BENCH_KERNEL_SPEC[$name]}"
	root=$(kernel_root "$name" "$cache")
	[ -e "$root/.complete" ] && return 0
	debs=$cache/$name/debs
	rm -rf "$root" "$debs"
	mkdir -p "$root" "$debs"
	for pkg in "${spec[@]:2}"; do
		(cd "$debs" && apt-get download -q "$pkg") || {
			echo "make deps: cannot download $pkg for bench kernel $name" >&2
			return 1
		}
	done
	for deb in "$debs"/*.deb; do
		dpkg -x "$deb" "$root"
	done
	# Debian's arch headers include the common ones by absolute path; point it into the root.
	sed -i "s|^include /usr/src/|include $root/usr/src/|" "$root"/usr/src/linux-headers-*/Makefile
	# 6.12 ships compressed modules; busybox insmod wants them plain.
	find "$root/lib/modules" -name '*.ko.xz' -exec xz -d -f {} +
	rm -rf "$debs"
	touch "$root/.complete"
}
