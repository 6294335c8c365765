# The packaging root: a Debian root made by debootstrap in which make deb builds and
# lints the packages for a release other than the host's. Separate from the build
# roots of scripts/buildroot.sh (kernels and the helper's own build): this one holds
# debhelper, dh-dkms, lintian and the helper's build dependencies. Sourced after
# scripts/kernels.sh and scripts/buildroot.sh (for debian_mirror, buildroot_unmount).
#
#   debroot_path CACHE DIST          the root's directory (exists once made)
#   debroot_make CACHE DIST          debootstrap it unless the cache has this recipe
#   debroot_run CACHE DIST CMD...    run CMD inside it, in the current directory
#
# A root is cached under CACHE/debroot/DIST-KEY, KEY a hash of its recipe, so a changed
# recipe makes a new root and the old one is removed.

# The project's top, found when the file is sourced (the functions may run elsewhere).
DEBROOT_TOP=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

# On top of minbase: the package build (build-essential, debhelper, dh-dkms),
# lintian, and debian/control's Build-Depends, with Catch2 3 for the unit tests.
declare -A DEBROOT_PACKAGES=(
	[trixie]="build-essential debhelper dh-dkms lintian cmake pkgconf libiio-dev libcli11-dev nlohmann-json3-dev libeigen3-dev libfmt-dev libcatch2-dev"
)

debroot_path() { # cache dist
	local key
	key=$(echo "$2 ${DEBROOT_PACKAGES[$2]:?no packaging-root recipe for $2} minbase+apt $(dpkg --print-architecture)" |
		sha256sum | cut -c1-12)
	echo "$1/debroot/$2-$key"
}

debroot_make() { # cache dist
	local cache=$1 dist=$2 root work packages
	root=$(debroot_path "$cache" "$dist")
	[ -e "$root/.complete" ] && return 0
	command -v debootstrap >/dev/null || {
		echo "debroot: debootstrap is not installed" >&2
		return 1
	}
	mkdir -p "$cache/debroot"
	work=$(mktemp -d "$cache/debroot/.make-$dist.XXXXXX")
	packages=${DEBROOT_PACKAGES[$dist]}
	# debootstrap --include cannot order lintian's perl dependencies: a bare minbase,
	# then apt inside it.
	echo "debroot: debootstrap $dist, then apt-get install ${packages}" >&2
	if ! debootstrap --variant=minbase --arch="$(dpkg --print-architecture)" \
		"$dist" "$work/root" "$(debian_mirror)" >"$work/debootstrap.log" 2>&1 ||
		! cp /etc/resolv.conf "$work/root/etc/resolv.conf" ||
		! unshare --mount --propagation private -- /bin/sh -euc '
			mount -t proc proc "$1/proc"
			mount --bind /dev "$1/dev"
			shift
			exec chroot "$0" /usr/bin/env -i PATH=/usr/bin:/bin:/usr/sbin:/sbin \
				DEBIAN_FRONTEND=noninteractive LANG=C.UTF-8 /bin/sh -euc "
				apt-get update -q
				apt-get install -y -q --no-install-recommends $*
				apt-get clean"' "$work/root" "$work/root" $packages >>"$work/debootstrap.log" 2>&1; then
		tail -n 30 "$work/debootstrap.log" >&2
		buildroot_unmount "$work/root"
		rm -rf "$work"
		echo "debroot: making the $dist packaging root failed" >&2
		return 1
	fi
	buildroot_unmount "$work/root"
	rm -rf "$work/root/var/cache/apt/archives/"*.deb
	touch "$work/root/.complete"
	find "$cache/debroot" -mindepth 1 -maxdepth 1 -name "$dist-*" -exec rm -rf {} +
	mv "$work/root" "$root"
	rm -rf "$work"
}

# As buildroot_run: a private mount namespace with the project tree, the cache and /tmp
# bound at the same paths, so every path means the same on both sides.
debroot_run() { # cache dist cmd...
	local cache=$1 dist=$2 root top
	shift 2
	root=$(debroot_path "$cache" "$dist")
	[ -e "$root/.complete" ] || {
		echo "debroot: no $dist packaging root in $root: run 'make deb' as root" >&2
		return 1
	}
	top=$DEBROOT_TOP
	unshare --mount --propagation private -- /bin/sh -euc '
		root=$1 top=$2 cache=$3 cwd=$4
		shift 4
		for d in "$top" "$cache" /tmp; do
			mkdir -p "$root$d"
			mount --bind "$d" "$root$d"
		done
		mount -t proc proc "$root/proc"
		mount --bind /dev "$root/dev"
		exec chroot "$root" /usr/bin/env -i PATH=/usr/local/bin:/usr/bin:/bin:/usr/sbin:/sbin \
			HOME=/root LANG=C.UTF-8 /bin/sh -c "cd \"\$0\" && exec \"\$@\"" "$cwd" "$@"
	' sh "$root" "$top" "$(cd "$cache" && pwd)" "$PWD" "$@"
}

# deb_build CACHE DIST OUT [ARCH]: builds the packages from an export of the tree in
# OUT/mma845x-VERSION (tracked and new files of the package's directories only: the
# source tree is never written), natively on the host when DIST is the host's release,
# else in DIST's packaging root; with ARCH (another architecture than the host's), the
# helper alone, cross-built on the host. The .deb, .changes and .buildinfo files land in
# OUT, the export is removed afterwards, and lintian must find no error or warning.
# With DEB_NOCHECK set (non-empty), the build leaves the unit tests out
# (DEB_BUILD_OPTIONS=nocheck, inside the packaging root too): for make check-system's
# builds, whose unit tests make check runs.
deb_build() { # cache dist out [arch]
	local cache=$1 dist=$2 out=$3 arch=${4:-} top version src args=(-us -uc) run=() env=()
	top=$DEBROOT_TOP
	version=$(cat "$top/VERSION")
	mkdir -p "$cache" && cache=$(cd "$cache" && pwd)
	case $out in /*) ;; *) out=$top/$out ;; esac
	src=$out/mma845x-$version
	rm -rf "$src"
	mkdir -p "$src"
	(cd "$top" && git ls-files -z --cached --others --exclude-standard -- \
		VERSION debian kernel userspace dist | xargs -0 cp -a --parents -t "$src")
	if [ -n "$arch" ] && [ "$arch" != "$(dpkg --print-architecture)" ]; then
		[ "$dist" = "$(host_dist)" ] || {
			echo "make deb: cross builds (ARCH=$arch) are for the host's release only" >&2
			return 2
		}
		args+=(-B -a "$arch" -Pcross,nocheck)
	else
		args+=(-b)
		[ "$dist" = "$(host_dist)" ] || {
			debroot_make "$cache" "$dist" || return 1
			run=(debroot_run "$cache" "$dist")
		}
	fi
	# The packaging root's commands start from an empty environment: say it on the line.
	[ -z "${DEB_NOCHECK:-}" ] ||
		env=(env "DEB_BUILD_OPTIONS=${DEB_BUILD_OPTIONS:+$DEB_BUILD_OPTIONS }nocheck")
	# A failed build must not leave the last one's packages looking new.
	local built_arch=${arch:-$(dpkg --print-architecture)}
	rm -f "$out"/*_"$version"_"$built_arch".{deb,changes,buildinfo}
	[ -n "$arch" ] || rm -f "$out"/*_"$version"_all.deb
	echo "make deb: ${env[1]:+${env[1]} }dpkg-buildpackage ${args[*]} for $dist in $src (log: $src.log)"
	if ! (cd "$src" && "${run[@]}" "${env[@]}" dpkg-buildpackage "${args[@]}") >"$src.log" 2>&1; then
		tail -n 40 "$src.log" >&2
		echo "make deb: the $dist build failed; the whole log is $src.log" >&2
		return 1
	fi
	rm -rf "$src"
	local changes=$out/mma845x_${version}_${built_arch}.changes
	echo "make deb: lintian $changes"
	(cd "$out" && "${run[@]}" lintian --fail-on error,warning "$changes") || {
		echo "make deb: lintian finds errors or warnings in the $dist packages" >&2
		return 1
	}
	ls "$out"/*_"$version"_*.deb
}
