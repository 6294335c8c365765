#!/usr/bin/env bash
# Builds (or reuses) the bench's debug kernel, amd64-6.1-debug: Debian's linux-source of
# the 6.1 series the bench boots, tinyconfig with tests/debug-kernel/debug.config merged
# over it (lockdep, KASAN, kmemleak, UBSAN, failslab, and what the bench's guests use).
#
#   scripts/debug-kernel.sh          build unless cached; prints the cache entry
#
# The entry is CACHE/debug-kernel/KEY, KEY a hash of the source package's version, the
# base config's name and the fragment; it holds root/ in the layout of a fetched bench
# kernel (boot/vmlinuz-R, lib/modules/R, usr/src/linux-headers-R for out-of-tree
# modules), and CACHE/kernels/amd64-6.1-debug/root points at it for the harness.
# A failed build leaves no entry: everything happens in KEY.partial, renamed at the end.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cache=${MMA845X_CACHE:-$top/.cache}
. "$top/scripts/kernels.sh"

name=amd64-6.1-debug
src_pkg=linux-source-6.1
src_version=6.1.194-1
# Everything off but what the fragment asks for.
base=tinyconfig
fragment=$top/tests/debug-kernel/debug.config
release=$(kernel_release "$name")
jobs=${DEBUG_KERNEL_JOBS:-2}

die() {
	echo "debug-kernel: $*" >&2
	exit 1
}

# Bump the recipe number when the build steps below change what lands in the entry.
key=$( {
	echo "recipe 2 $src_pkg=$src_version $base $release"
	cat "$fragment"
} | sha256sum | cut -c1-16)
store=$cache/debug-kernel
entry=$store/$key
link=$(kernel_root "$name" "$cache/kernels")

register() {
	mkdir -p "$(dirname "$link")"
	ln -sfn "$entry/root" "$link.tmp"
	mv -T "$link.tmp" "$link"
	echo "$entry"
}

mkdir -p "$store"
exec 7>"$store/.lock"
flock 7
if [ -e "$entry/.complete" ]; then
	register
	exit 0
fi

partial=$entry.partial
rm -rf "$partial"
trap 'rm -rf "$partial"' EXIT
mkdir -p "$partial/debs" "$partial/root"
start=$(date +%s)

(cd "$partial/debs" && apt_private "$cache" bookworm download "$src_pkg=$src_version" >&2) || {
	apt_private_update "$cache" bookworm &&
		(cd "$partial/debs" && apt_private "$cache" bookworm download "$src_pkg=$src_version" >&2)
} || die "cannot download $src_pkg=$src_version"
dpkg -x "$partial"/debs/*.deb "$partial/pkg"
tarball=$(echo "$partial"/pkg/usr/src/linux-source-*.tar.xz)
[ -f "$tarball" ] || die "no source tarball in $src_pkg"
kdir=$partial/root/usr/src/linux-headers-$release
mkdir -p "$kdir"
tar -xJf "$tarball" -C "$kdir" --strip-components=1
rm -rf "$partial/debs" "$partial/pkg"

build() {
	nice -n 19 make -C "$kdir" -j"$jobs" "$@"
}

build -s "$base" >/dev/null
# merge_config only warns about a line it could not keep (an unmet dependency, an
# unknown name): the build stops on any.
(cd "$kdir" && scripts/kconfig/merge_config.sh -m .config "$fragment" >/dev/null)
build -s olddefconfig
missing=$(grep -E '^(CONFIG_[A-Za-z0-9_]+=|# CONFIG_[A-Za-z0-9_]+ is not set)' "$fragment" |
	while IFS= read -r line; do
		if [[ $line == "# "* ]]; then
			sym=${line#"# "}
			sym=${sym%% *}
			! grep -q "^$sym=" "$kdir/.config" || echo "$line (set: $(grep "^$sym=" "$kdir/.config"))"
		else
			grep -qxF "$line" "$kdir/.config" ||
				echo "$line (got: $(grep -E "^(# )?${line%%=*}[= ]" "$kdir/.config" || echo absent))"
		fi
	done)
[ -z "$missing" ] || die "the config lost lines of $fragment:
$missing"

echo "# debug-kernel: building $release ($src_pkg $src_version, $base + debug.config, -j$jobs at nice 19)" >&2
build -s bzImage modules >"$partial/build.log" 2>&1 || {
	tail -n 30 "$partial/build.log" >&2
	die "the kernel build failed"
}
[ "$(cat "$kdir/include/config/kernel.release")" = "$release" ] ||
	die "built $(cat "$kdir/include/config/kernel.release"), scripts/kernels.sh names $release"
mkdir -p "$partial/root/boot"
cp "$kdir/arch/x86/boot/bzImage" "$partial/root/boot/vmlinuz-$release"
cp "$kdir/.config" "$partial/root/boot/config-$release"
build -s INSTALL_MOD_PATH="$partial/root" modules_install
# modules_install links build/ and source/ to the tree's absolute path, which moves.
rm -f "$partial/root/lib/modules/$release"/{build,source}

# The tree stays for out-of-tree modules (Module.symvers, scripts, generated headers);
# objects and images are what an M= build never reads.
find "$kdir" \( -name '*.o' -o -name '*.ko' -o -name '*.a' -o -name '.tmp_*' \) \
	! -path "$kdir/scripts/*" ! -path "$kdir/tools/*" -delete
rm -rf "$kdir/vmlinux" "$kdir/Documentation" "$kdir/arch/x86/boot/compressed/vmlinux"* \
	"$kdir/arch/x86/boot/bzImage" "$kdir/arch/x86/boot/vmlinux.bin"
echo "$(($(date +%s) - start))" >"$partial/build-seconds"
touch "$partial/.complete"
mv -T "$partial" "$entry"
trap - EXIT
echo "# debug-kernel: $release built in $(cat "$entry/build-seconds") s" >&2
register
