#!/usr/bin/env bash
# Lints the driver on every bench kernel: a W=1 build and a sparse (C=1) build
# must print no warning, each with the kernel's own toolchain (scripts/buildroot.sh),
# and the checkpatch --strict of the oldest and the newest bench series must find
# nothing in kernel/; and every commit subject since the rule must follow it
# (scripts/commit-subjects.sh, CONTRIBUTING.md).
# Exits non-zero on any finding. Builds go to build/lint/<kernel>/, apart from
# the bench's own module builds.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cache=${MMA845X_CACHE:-$top/.cache}
. "$top/scripts/kernels.sh"
. "$top/scripts/buildroot.sh"
kernels=("$@")
[ ${#kernels[@]} -gt 0 ] || kernels=("${BENCH_KERNELS[@]}")
failed=0

finding() {
	echo "lint: $*" >&2
	failed=1
}

# build KERNEL LABEL MAKE-ARGS...: a clean build whose output must be empty.
build() {
	local name=$1 label=$2 kdir dst out cross=()
	shift 2
	kdir=$(kernel_kdir "$name" "$cache/kernels")
	if [ ! -d "$kdir" ]; then
		finding "$name: no headers in $kdir (run 'make deps')"
		return
	fi
	[ "$(kernel_arch "$name")" = arm64 ] && cross=(ARCH=arm64 CROSS_COMPILE=aarch64-linux-gnu-)
	dst=$top/build/lint/$name/$label
	rm -rf "$dst"
	mkdir -p "$dst"
	cp -p "$top"/kernel/*.c "$top"/kernel/*.h "$top"/kernel/Kbuild "$dst/"
	local rc=0
	with_kernel_toolchain "$cache" "$name" make -s -C "$kdir" M="$dst" "${cross[@]}" "$@" modules \
		>"$dst.log" 2>&1 || rc=$?
	# Only diagnostics count: kbuild's own notices are not findings.
	out=$(grep -v -e '^Skipping BTF generation' \
		-e '^make\[[0-9]*\]: \(Entering\|Leaving\) directory' "$dst.log")
	if [ "$rc" -ne 0 ] || [ -n "$out" ]; then
		[ -n "$out" ] && printf '%s\n' "$out" >&2
		finding "$name: $label build is not clean (make exit $rc)"
	else
		echo "lint: $name: $label clean"
	fi
}

for k in "${kernels[@]}"; do
	build "$k" W=1 W=1
	# Debian 13's kernels get sid's sparse (make deps unpacks it): its own 0.6.4 cannot
	# parse 7.3's headers, and 7.3's checker-valid.sh would turn C=1 off without a word.
	if [ "$(kernel_dist "$k")" = trixie ]; then
		if [ -x "$cache/sparse-sid/root/usr/bin/sparse" ]; then
			build "$k" sparse C=1 CHECK="$cache/sparse-sid/root/usr/bin/sparse"
		else
			finding "$k: no sparse at $cache/sparse-sid (run 'make deps')"
		fi
	else
		build "$k" sparse C=1
	fi
done

for series in 6.1 7.3; do
	checkpatch=$cache/checkpatch-$series/scripts/checkpatch.pl
	if [ ! -f "$checkpatch" ]; then
		finding "no checkpatch $series at $checkpatch (run 'make deps')"
		continue
	fi
	clean=1
	for f in "$top"/kernel/*.c "$top"/kernel/*.h; do
		if ! out=$(perl "$checkpatch" --strict --no-tree --quiet --show-types -f "$f" 2>&1) ||
			[ -n "$out" ]; then
			printf '%s\n' "$out" >&2
			finding "checkpatch $series: ${f#"$top"/}"
			clean=0
		fi
	done
	[ "$clean" = 1 ] && echo "lint: checkpatch $series --strict clean on kernel/*.c kernel/*.h"
done

"$top/scripts/commit-subjects.sh" || finding "commit subjects (CONTRIBUTING.md)"
exit $failed
