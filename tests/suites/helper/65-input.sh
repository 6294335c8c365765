# Input hygiene and records a line can act on: bad numbers and an ambiguous -d are refused
# before anything is written, --help states the real defaults, libiio's high-speed warning
# reaches the operator once a run, a --log that cannot be written is found before the
# device is touched, and every JSON record has the schema version, command and device.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

refused() { # description expected-message args...
	local _d=$1 _m=$2 _w
	shift 2
	_w=$(off_writes 0)
	run_cal /tmp/in.log "$@"
	check_eq "$_d: exits 2" 2 $?
	check "$_d: says why" grep -q -- "$_m" /tmp/in.log
	check_eq "$_d: no register written" "$_w" "$(off_writes 0)"
}

# Two boards with one label: -d by that label is ambiguous.
if helper_drv_up 8451,8452 label=board; then
	sim_set 0 orientation +Z
	sim_set 0 bias_ug 20000 -10000 5000
	refused "--timeout inf" "must be above 0" -d mma8451 --timeout inf flat
	refused "--timeout 1e300" "must be above 0" -d mma8451 --timeout 1e300 flat
	refused "--odr 0" "must be above 0" -d mma8451 --odr 0 flat
	refused "--odr -5" "must be above 0" -d mma8451 --odr -5 flat
	refused "-d matching two devices" "matches 2 devices" -d board flat
	refused "--log in a missing directory" "cannot be opened for appending" \
		-d mma8451 --log /nonexistent/dir/cal.jsonl flat
	check "--help states the ODR default" sh -c "$CAL --help | grep -q 'the fastest it offers'"
	rm -f /tmp/in.jsonl
	run_cal /tmp/in.log -d mma8451 --log /tmp/in.jsonl flat
	check_eq "flat with a good --log exits 0" 0 $?
	check_range "libiio's high-speed warning at most once a run" 0 1 \
		"$(grep -c 'High-speed mode not enabled' /tmp/in.log)"
	run_cal /tmp/in.log -d mma8451 --log /tmp/in.jsonl reset
	run_cal /tmp/in.log -d nosuch --log /tmp/in.jsonl flat
	check_eq "three records logged" 3 "$(wc -l </tmp/in.jsonl)"
	check_eq "every record has schema_version 2" 3 "$(grep -c '"schema_version":2' /tmp/in.jsonl)"
	check_eq "every record names its command" 3 "$(grep -c '"command":"' /tmp/in.jsonl)"
	check_eq "every record has the device object" 3 "$(grep -c '"device":{"bus_address"' /tmp/in.jsonl)"
	helper_drv_down
fi
dmesg_clean "no kernel warnings"
bench_end
