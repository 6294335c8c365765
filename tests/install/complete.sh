#!/usr/bin/env bash
# Asks the helper's bash completion what it offers for a command line, as bash would
# after TAB: complete.sh COMPLETION-FILE WORD... (the last word is the one being typed).
# Prints the candidates sorted, on one line. With FAKE_IIO_LABEL set it first mounts a
# tmpfs /sys holding one accelerometer (iio:device0, mma8451, that label): run it under
# `unshare -m --propagation private` then.
set -uo pipefail
if [ -n "${FAKE_IIO_LABEL:-}" ]; then
	mount -t tmpfs fake-sysfs /sys || exit 1
	dev=/sys/bus/iio/devices/iio:device0
	mkdir -p "$dev" /sys/bus/iio/devices/trigger0
	echo 0 >"$dev/in_accel_x_raw"
	echo mma8451 >"$dev/name"
	echo "$FAKE_IIO_LABEL" >"$dev/label"
	echo mma8451-dev0 >/sys/bus/iio/devices/trigger0/name
fi
. /usr/share/bash-completion/bash_completion
. "$1"
shift
COMP_WORDS=("$@")
COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
COMP_LINE="${COMP_WORDS[*]}"
COMP_POINT=${#COMP_LINE}
_iio_accel_cal iio-accel-cal "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' ' | sed 's/ $//'
echo
