#!/usr/bin/env bash
# Builds the previous version's Debian packages for the host's release, for the
# full-system bench's upgrade stage, and prints their directory. "Previous" is the
# commit before the last one that changed VERSION: the tree as it was released at the
# version before this one. The packages are built from a git archive of that commit
# (natively, without the unit tests: that version was tested when it was made) and kept
# under CACHE/system/previous/COMMIT, so each commit is built once.
# Usage: scripts/deb-previous.sh CACHE
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cache=${1:?usage: deb-previous.sh CACHE}

bump=$(git -C "$top" log -n 1 --format=%H -- VERSION)
commit=$(git -C "$top" rev-parse --verify -q "$bump^") || {
	echo "deb-previous: VERSION has no version before the one of $bump" >&2
	exit 1
}
out=$cache/system/previous/$commit
if [ -e "$out/.complete" ]; then
	echo "$out"
	exit 0
fi
version=$(git -C "$top" show "$commit:VERSION")
rm -rf "$out"
mkdir -p "$out"
src=$out/mma845x-$version
mkdir -p "$src"
git -C "$top" archive "$commit" VERSION debian kernel userspace dist | tar -x -C "$src"
echo "deb-previous: dpkg-buildpackage of $version (commit ${commit:0:12}) in $src" >&2
if ! (cd "$src" && DEB_BUILD_OPTIONS=nocheck dpkg-buildpackage -us -uc -b) >"$src.log" 2>&1; then
	tail -n 30 "$src.log" >&2
	echo "deb-previous: the build of $version failed; the whole log is $src.log" >&2
	exit 1
fi
rm -rf "$src"
touch "$out/.complete"
echo "$out"
