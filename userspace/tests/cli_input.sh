#!/bin/bash
# Bad command lines to iio-accel-cal: each must be refused with its exit status and a
# message that names the mistake, and leave no store or log behind where it must not.
# Runs on any host, as root or not, without an accelerometer:
#  - xml:CONTEXT is libiio's xml backend: one MMA8451Q with accel_x/y/z whose attributes
#    all fail to read, so the device can be found, missed, or opened but not measured;
#  - xml:/nonexistent cannot be opened (exit 3), so an input refused with exit 2 or 5 on it
#    was refused before the device was touched.
# The host's own local: context is not used: whether a host has IIO devices is not ours
# to know, and either answer would pass a check made loose enough for both.
# Usage: cli_input.sh PATH-TO-iio-accel-cal
set -u

cal=$1
plan=55
count=0
failed=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

ok() {
	count=$((count + 1))
	echo "ok $count - $1"
}
not_ok() {
	count=$((count + 1))
	failed=$((failed + 1))
	echo "not ok $count - $1"
	echo "#   $2"
}

# expect NAME STATUS REGEX ARGS...: the run exits STATUS and its stderr matches REGEX
# (an empty REGEX: the status alone).
expect() {
	local name=$1 want=$2 pattern=$3 rc
	shift 3
	"$cal" "$@" >"$work/stdout" 2>"$work/stderr"
	rc=$?
	if [ "$rc" -eq "$want" ] && { [ -z "$pattern" ] || grep -Eq -- "$pattern" "$work/stderr"; }; then
		ok "$name"
	else
		not_ok "$name" "exit $rc (want $want); stderr: $(head -c 400 "$work/stderr" | tr '\n' ' ')"
	fi
}

# absent NAME PATH: nothing was created at PATH.
absent() {
	if [ -e "$2" ]; then
		not_ok "$1" "$2 exists"
	else
		ok "$1"
	fi
}

# logged NAME FILE STRING...: FILE has one line, and it holds every STRING.
logged() {
	local name=$1 file=$2 s
	shift 2
	if [ ! -f "$file" ] || [ "$(wc -l <"$file")" -ne 1 ]; then
		not_ok "$name" "$file: not one line: $(head -c 400 "$file" 2>/dev/null)"
		return
	fi
	for s in "$@"; do
		if ! grep -Fq -- "$s" "$file"; then
			not_ok "$name" "no $s in: $(head -c 600 "$file")"
			return
		fi
	done
	ok "$name"
}

ctx=$work/context.xml
cat >"$ctx" <<'EOF'
<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE context [<!ELEMENT context (device)*><!ELEMENT device (channel)*><!ELEMENT channel (attribute)*><!ELEMENT attribute EMPTY><!ATTLIST context name CDATA #REQUIRED description CDATA #IMPLIED><!ATTLIST device id CDATA #REQUIRED name CDATA #IMPLIED><!ATTLIST channel id CDATA #REQUIRED type (input|output) #REQUIRED name CDATA #IMPLIED><!ATTLIST attribute name CDATA #REQUIRED filename CDATA #IMPLIED>]>
<context name="xml">
<device id="iio:device0" name="mma8451"><channel id="accel_x" type="input"/><channel id="accel_y" type="input"/><channel id="accel_z" type="input"/></device>
</context>
EOF
board=(--uri "xml:$ctx")
nowhere=(--uri xml:/nonexistent)
empty_device='"device":{"bus_address":"","id":"","label":"","name":"","store_key":""}'

# The context itself, so that a failure below is not the fixture's.
expect "the xml context lists its one board" 0 '' "${board[@]}" list
grep -q 'iio:device0.*mma8451' "$work/stdout" && ok "list names iio:device0 mma8451" ||
	not_ok "list names iio:device0 mma8451" "stdout: $(cat "$work/stdout")"

# Unknown device: a usage error naming it; the error record has the one device shape.
expect "unknown device: exit 2, names it" 2 'no IIO device with id, name or label "no-such-board"' \
	"${board[@]}" --store "$work/store" --log "$work/unknown.jsonl" -d no-such-board flat
absent "unknown device: no store directory" "$work/store"
logged "unknown device: the log's error record has schema, command and an empty device" \
	"$work/unknown.jsonl" '"schema_version":2' '"command":"flat --face +Z"' "$empty_device" \
	'"exit_code":2' '"pass":false'

# Bad numbers: refused by the parser before the log is opened or the context touched.
while read -r option value; do
	expect "$option $value: exit 2, names the option and the value" 2 "^$option: .*$value" \
		"${nowhere[@]}" --store "$work/num-store" --log "$work/num.jsonl" "$option" "$value" flat
done <<'EOF'
--timeout inf
--timeout 1e300
--timeout nan
--timeout -nan
--timeout 0
--timeout -1
--timeout 3601
--timeout 10s
--odr 0
--odr -100
--odr nan
--odr inf
--odr 1e9
--odr fast
--samples 0
--samples -3
--samples 1.5
--samples many
EOF
absent "bad numbers: no store directory" "$work/num-store"
absent "bad numbers: no log file" "$work/num.jsonl"
# The largest timeout passes the parser: it is the context that fails.
expect "--timeout 3600 is accepted" 3 'opening IIO context' "${nowhere[@]}" --timeout 3600 flat

# Limits files that cannot be read or do not parse: exit 2 before the context is opened.
printf '{' >"$work/truncated.json"
printf '{"ofset_mg": 1}' >"$work/misspelt.json"
printf '{"noise_mg": -1}' >"$work/negative.json"
printf '[1, 2]' >"$work/array.json"
expect "missing limits file: exit 2" 2 "cannot read limits file $work/nothing.json" \
	"${nowhere[@]}" --limits "$work/nothing.json" flat
expect "limits file that is a directory: exit 2" 2 "cannot read limits file $work: a directory" "${nowhere[@]}" --limits "$work" flat
expect "truncated limits: exit 2, not a JSON object" 2 "truncated.json: .*not a JSON object" \
	"${nowhere[@]}" --limits "$work/truncated.json" flat
expect "misspelt limit: exit 2, names the key" 2 "misspelt.json: .*ofset_mg" \
	"${nowhere[@]}" --limits "$work/misspelt.json" flat
expect "negative limit: exit 2, names the key" 2 "negative.json: .*noise_mg" \
	"${nowhere[@]}" --limits "$work/negative.json" flat
expect "limits that are an array: exit 2" 2 "array.json: " \
	"${nowhere[@]}" --store "$work/lim-store" --log "$work/limits.jsonl" \
	--limits "$work/array.json" flat
absent "bad limits: no store directory" "$work/lim-store"
logged "bad limits: the log holds the error record" "$work/limits.jsonl" '"schema_version":2' \
	'"exit_code":2' "$empty_device" 'array.json: '

# A store that cannot be written: the lock fails before anything is written (exit 5).
: >"$work/plain"
expect "store under a regular file, reset: exit 5, names the lock" 5 \
	"cannot open the lock file $work/plain/store/" "${board[@]}" --store "$work/plain/store" reset
expect "store under a regular file, flat: exit 5" 5 "cannot open the lock file" \
	"${board[@]}" --store "$work/plain/store" flat
expect "store under a regular file, six --face: exit 5" 5 "cannot open the lock file" \
	"${board[@]}" --store "$work/plain/store" six --face +X

# A log that cannot be opened: exit 5, found before the context (which would be exit 3).
expect "log under a regular file: exit 5 before the device" 5 \
	"--log $work/plain/cal.jsonl: cannot open it to append" \
	"${nowhere[@]}" --log "$work/plain/cal.jsonl" flat
expect "log that is a directory: exit 5 before the device" 5 "--log $work: cannot open" \
	"${nowhere[@]}" --log "$work" --store "$work/dir-log-store" flat
absent "unopenable log: no store directory" "$work/dir-log-store"

# A log write that fails fails the run, a pass included (/dev/full takes the open, not the
# write). Beside it the same run with a log that works, so the 5 is the log's.
expect "restore --if-present with a working log: exit 0" 0 '' \
	"${board[@]}" --store "$work/empty-store" --log "$work/restore.jsonl" --serial SN-1 \
	restore --if-present
# An xml: context is not a board elsewhere: its key is the device's own, without the URI
# or the serial that a transport (ip:, usb:, serial:) would add.
remote_key=name-mma8451
logged "restore --if-present: the record has schema, command and the board's device object" \
	"$work/restore.jsonl" '"schema_version":2' '"command":"restore --if-present"' \
	'"device":{"bus_address":"","id":"iio:device0","label":"","name":"mma8451","store_key":"'"$remote_key"'"}' \
	'"serial":"SN-1"' '"written":false'
expect "restore --if-present logging to /dev/full: exit 5" 5 \
	"--log /dev/full: the record could not be written" \
	"${board[@]}" --store "$work/empty-store" --log /dev/full restore --if-present
expect "unknown device logging to /dev/full: exit 5, both messages" 5 \
	"no IIO device with id, name or label" \
	"${board[@]}" --log /dev/full -d no-such-board flat
grep -q -- "--log /dev/full: the record could not be written" "$work/stderr" &&
	ok "unknown device logging to /dev/full: the log failure is named too" ||
	not_ok "unknown device logging to /dev/full: the log failure is named too" \
		"stderr: $(cat "$work/stderr")"

# Unknown subcommands and options, and bad values of subcommand options.
expect "unknown command: exit 2, names it" 2 'unknown command "frob"' "${nowhere[@]}" frob
expect "no command: exit 2" 2 'subcommand is required' "${nowhere[@]}"
expect "unknown global option: exit 2, names it" 2 '--frob' "${nowhere[@]}" --frob flat
expect "unknown flat option: exit 2, names it" 2 '--frob' "${nowhere[@]}" flat --frob
expect "six --method best: exit 2" 2 '--method' "${nowhere[@]}" six --method best
expect "flat --pose without --flip: exit 2" 2 '--pose requires --flip' "${nowhere[@]}" flat --pose 1
expect "flat --flip --pose 3: exit 2" 2 '--pose: 3 not in' "${nowhere[@]}" flat --flip --pose 3
expect "flat --flip --clear --pose 2: exit 2" 2 'excludes' "${nowhere[@]}" flat --flip --clear --pose 2
expect "flat --face +Q: exit 2 before the device" 2 '--face \+Q' "${nowhere[@]}" flat --face +Q
expect "six --face +Q: exit 2 before the device" 2 '--face \+Q' "${nowhere[@]}" six --face +Q

echo "1..$count"
if [ "$count" -ne "$plan" ]; then
	echo "not ok - plan: $plan checks declared, $count ran"
	exit 1
fi
echo "# $((count - failed)) passed, $failed failed"
[ "$failed" -eq 0 ]
