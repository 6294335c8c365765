# The kernels the bench boots: one entry each, sourced by deps.sh and the VM harness.
# name -> "arch release dist image-packages... -- header-packages..."
# Kernel ABI names are pinned here, in one place, so every run boots the same kernel.
# dist is the Debian release whose archive carries the kernel; its packages come
# through a private apt state (apt_private below), never through the host's sources.
declare -A BENCH_KERNEL_SPEC=(
	[amd64-6.1]="amd64 6.1.0-58-amd64 bookworm linux-image-6.1.0-58-amd64 linux-headers-6.1.0-58-amd64 linux-headers-6.1.0-58-common linux-kbuild-6.1"
	[amd64-6.12]="amd64 6.12.117+deb13-amd64 trixie linux-image-6.12.117+deb13-amd64 linux-headers-6.12.117+deb13-amd64 linux-headers-6.12.117+deb13-common linux-kbuild-6.12.117+deb13"
	[amd64-7.3]="amd64 7.3.4+deb13-amd64 trixie linux-binary-7.3.4+deb13-amd64 linux-modules-7.3.4+deb13-amd64 linux-base-7.3.4+deb13-amd64 linux-headers-7.3.4+deb13-amd64 linux-headers-7.3.4+deb13-common linux-kbuild-7.3.4+deb13"
	[arm64-6.1]="arm64 6.1.0-58-arm64 bookworm linux-image-6.1.0-58-arm64:arm64 linux-headers-6.1.0-58-arm64:arm64 linux-headers-6.1.0-58-common linux-kbuild-6.1"
	[arm64-6.12]="arm64 6.12.117+deb13-arm64 trixie linux-image-6.12.117+deb13-arm64:arm64 linux-headers-6.12.117+deb13-arm64:arm64 linux-headers-6.12.117+deb13-common linux-kbuild-6.12.117+deb13"
)
# The debug kernel is built from source by scripts/debug-kernel.sh (make check-debug),
# not fetched: it has no packages and is not in BENCH_KERNELS, so make deps and make
# check leave it alone.
BENCH_KERNEL_SPEC[amd64-6.1-debug]="amd64 6.1.194-mma845x-debug bookworm"
BENCH_KERNELS=(amd64-6.1 amd64-6.12 amd64-7.3 arm64-6.1 arm64-6.12)

# The suites of each Debian release the bench takes packages from.
declare -A DIST_SUITES=(
	[bookworm]="bookworm bookworm-updates bookworm-security"
	[trixie]="trixie trixie-updates trixie-security trixie-backports"
	[sid]="sid"
)

kernel_field() { # name index
	local spec
	read -r -a spec <<<"${BENCH_KERNEL_SPEC[$1]:?unknown kernel $1 (known: ${BENCH_KERNELS[*]})}"
	echo "${spec[$2]}"
}
kernel_arch() { kernel_field "$1" 0; }
kernel_release() { kernel_field "$1" 1; }
kernel_dist() { kernel_field "$1" 2; }
kernel_root() { echo "$2/$1/root"; } # name cache-dir
kernel_kdir() { echo "$(kernel_root "$1" "$2")/usr/src/linux-headers-$(kernel_release "$1")"; }

# The Debian release this machine runs (bookworm, trixie), from os-release.
host_dist() {
	local codename
	codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
	echo "${codename:-unknown}"
}

# The mirror this machine's apt uses, so a CI machine needs nothing else reachable.
debian_mirror() {
	local m
	m=$(sed -n 's/^URIs: *\(http[^ ]*debian\/*\)$/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null |
		head -n 1)
	[ -n "$m" ] || m=$(sed -n 's/^deb \(\[[^]]*\] \)\{0,1\}\(http[^ ]*debian\/*\) .*/\2/p' \
		/etc/apt/sources.list 2>/dev/null | head -n 1)
	echo "${m:-http://deb.debian.org/debian}"
}

# apt-get with a private configuration for DIST under CACHE/apt/DIST: its own sources
# list, package lists, archive cache and an empty dpkg status, amd64 and arm64. The
# host's apt never sees these sources, so nothing the host installs or upgrades changes.
apt_private() { # cache dist apt-get-args...
	local cache=$1 dist=$2 dir mirror s
	shift 2
	# apt reads relative Dir:: paths against its own directories: make it absolute.
	mkdir -p "$cache"
	dir=$(cd "$cache" && pwd)/apt/$dist
	if [ ! -e "$dir/sources.list" ]; then
		mirror=$(debian_mirror)
		mkdir -p "$dir/lists/partial" "$dir/archives/partial"
		: >"$dir/status"
		for s in ${DIST_SUITES[$dist]:?unknown Debian release $dist}; do
			case $s in
			*-security) echo "deb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] ${mirror%/debian*}/debian-security $s main" ;;
			*) echo "deb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $mirror $s main" ;;
			esac
		done >"$dir/sources.list.tmp"
		mv "$dir/sources.list.tmp" "$dir/sources.list"
	fi
	apt-get -q -o Dir::Etc::sourcelist="$dir/sources.list" -o Dir::Etc::sourceparts=/dev/null \
		-o Dir::State::Lists="$dir/lists" -o Dir::State::status="$dir/status" \
		-o Dir::Cache="$dir" -o Dir::Cache::archives="$dir/archives" \
		-o APT::Architectures::=amd64 -o APT::Architectures::=arm64 \
		-o APT::Sandbox::User=root "$@"
}

# Package lists of a private apt state, fetched once per make deps run.
apt_private_update() { # cache dist
	apt_private "$1" "$2" update >/dev/null || {
		echo "make deps: apt-get update of the private $2 sources failed" >&2
		return 1
	}
}

# Downloads a kernel's packages and unpacks them under <cache>/<name>/root, with one
# layout whatever the release: boot/vmlinuz-<release> and lib/modules/<release>/.
# The host-arch kbuild package goes into every root: its tools run on the build host.
fetch_kernel() { # name cache-dir apt-cache
	local name=$1 cache=$2 aptcache=$3 spec root debs pkg release
	read -r -a spec <<<"${BENCH_KERNEL_SPEC[$name]}"
	release=${spec[1]}
	root=$(kernel_root "$name" "$cache")
	# The marker holds the spec it was made from: a changed pin fetches again.
	[ "$(cat "$root/.complete" 2>/dev/null)" = "${spec[*]}" ] && return 0
	debs=$cache/$name/debs
	rm -rf "$root" "$debs"
	mkdir -p "$root" "$debs"
	(cd "$debs" && apt_private "$aptcache" "${spec[2]}" download "${spec[@]:3}") || {
		echo "make deps: cannot download the packages of bench kernel $name (${spec[*]:3})" >&2
		return 1
	}
	for deb in "$debs"/*.deb; do
		dpkg -x "$deb" "$root"
	done
	# Newer kernels ship merged-/usr (usr/lib/modules/<release>/vmlinuz).
	if [ ! -e "$root/lib/modules/$release" ] && [ -d "$root/usr/lib/modules/$release" ]; then
		mkdir -p "$root/lib/modules"
		ln -s "../../usr/lib/modules/$release" "$root/lib/modules/$release"
	fi
	if [ ! -e "$root/boot/vmlinuz-$release" ] && [ -e "$root/usr/lib/modules/$release/vmlinuz" ]; then
		mkdir -p "$root/boot"
		ln -s "../usr/lib/modules/$release/vmlinuz" "$root/boot/vmlinuz-$release"
	fi
	[ -e "$root/boot/vmlinuz-$release" ] || {
		echo "make deps: bench kernel $name has no vmlinuz-$release in its packages" >&2
		return 1
	}
	# Debian's arch headers name the common ones (and, since 6.13, their own output
	# directory) by absolute path; point them into the root.
	sed -i -e "s|^include /usr/src/|include $root/usr/src/|" \
		-e "s|^KBUILD_OUTPUT=/usr/src/|KBUILD_OUTPUT=$root/usr/src/|" "$root"/usr/src/linux-headers-*/Makefile
	# Newer kernels ship compressed modules; busybox insmod wants them plain.
	find -H "$root/lib/modules/$release" -name '*.ko.xz' -exec xz -d -f {} +
	rm -rf "$debs"
	echo "${spec[*]}" >"$root/.complete"
}
