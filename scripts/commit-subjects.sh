#!/usr/bin/env bash
# Checks the subject of every commit after RULE_BASE, the last commit made before
# CONTRIBUTING.md set the rule: at most 75 characters, and the prefix of the part it
# touches. Git's own merge subjects ("Merge branch ...") are left to git. History that
# has landed before RULE_BASE is never rewritten, so it is not checked.
#   scripts/commit-subjects.sh [REVISION]    (default HEAD)
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
RULE_BASE=b88bf53c7e7c404fab7f52a2dea8e15f24fdede6
rev=${1:-HEAD}
prefixes=("iio: accel: mma845x: " "iio-accel-cal: " "bench: " "packaging: " "docs: ")

if ! git -C "$top" cat-file -e "$RULE_BASE^{commit}" 2>/dev/null; then
	echo "commit-subjects: $RULE_BASE is not in this clone's history (shallow clone?)" >&2
	exit 1
fi
if ! git -C "$top" merge-base --is-ancestor "$RULE_BASE" "$rev"; then
	echo "commit-subjects: $rev does not descend from $RULE_BASE" >&2
	exit 1
fi
bad=0
count=0
while IFS= read -r line; do
	hash=${line%% *}
	subject=${line#* }
	count=$((count + 1))
	case $subject in "Merge branch "* | "Merge remote-tracking branch "*) continue ;; esac
	why=
	[ ${#subject} -le 75 ] || why="${#subject} characters, more than 75"
	ok_prefix=0
	for p in "${prefixes[@]}"; do
		case $subject in "$p"?*) ok_prefix=1 ;; esac
	done
	[ $ok_prefix = 1 ] || why="${why:+$why; }no prefix of a part (see CONTRIBUTING.md)"
	if [ -n "$why" ]; then
		echo "commit-subjects: ${hash:0:12} \"$subject\": $why" >&2
		bad=1
	fi
done < <(git -C "$top" log --format='%H %s' "$RULE_BASE..$rev")
[ $bad = 0 ] && echo "commit-subjects: $count commits after ${RULE_BASE:0:12} follow the rule"
exit $bad
