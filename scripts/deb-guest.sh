# The Debian guests of the full-system bench (tests/system/), one per release: the
# bench kernel each boots, installed in its image from Debian's own packages (the
# headers package's dependencies need the image package), and the second kernel the
# Debian 12 guest's kernel-upgrade stage installs. Every .deb comes through a private
# apt state (scripts/kernels.sh), fetched by make deps into CACHE/system/debs/.
# Sourced after scripts/kernels.sh.
#
#   guest_kernel DIST                  the bench kernel DIST's guest boots
#   guest_debs_dir CACHE NAME          where the packages of NAME (a kernel) are kept
#   guest_fetch CACHE                  downloads what every guest needs, unless cached

declare -A GUEST_KERNEL=([bookworm]=amd64-6.1 [trixie]=amd64-6.12)
# The kernel upgrade: a newer amd64 kernel than 6.1 that Debian 12's archive really
# carries is the 6.12 series of bookworm-backports. Pinned here, in one place:
# name -> "dist release packages..."
declare -A GUEST_UPGRADE_KERNEL=(
	[bookworm]="bookworm-backports 6.12.95+deb12-amd64 linux-image-6.12.95+deb12-amd64 linux-headers-6.12.95+deb12-amd64 linux-headers-6.12.95+deb12-common linux-kbuild-6.12.95+deb12"
)
# Backports alone: everything else the kernel needs comes from the guest's release.
DIST_SUITES[bookworm-backports]=bookworm-backports

guest_kernel() { echo "${GUEST_KERNEL[$1]:?no full-system guest for Debian release $1}"; }
guest_debs_dir() { echo "$1/system/debs/$2"; }

# guest_download CACHE NAME DIST PACKAGES...: the .deb files of PACKAGES into NAME's
# directory; a marker holds the list it was made from, so a changed pin fetches again.
guest_download() {
	local cache=$1 name=$2 dist=$3 dir
	shift 3
	dir=$(guest_debs_dir "$cache" "$name")
	[ "$(cat "$dir/.complete" 2>/dev/null)" = "$dist $*" ] && return 0
	rm -rf "$dir"
	mkdir -p "$dir"
	(cd "$dir" && apt_private "$cache" "$dist" download "$@" >/dev/null) || {
		echo "make deps: cannot download $* for the full-system guest" >&2
		return 1
	}
	echo "$dist $*" >"$dir/.complete"
}

guest_fetch() { # cache
	local cache=$1 dist name spec
	for dist in "${!GUEST_KERNEL[@]}"; do
		name=$(guest_kernel "$dist")
		read -r -a spec <<<"${BENCH_KERNEL_SPEC[$name]}"
		guest_download "$cache" "$name" "${spec[2]}" "${spec[@]:3}" || return 1
	done
	for dist in "${!GUEST_UPGRADE_KERNEL[@]}"; do
		read -r -a spec <<<"${GUEST_UPGRADE_KERNEL[$dist]}"
		apt_private_update "$cache" "${spec[0]}" || return 1
		guest_download "$cache" "upgrade-$dist" "${spec[0]}" "${spec[@]:2}" || return 1
	done
}
