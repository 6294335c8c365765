# Six-position fixture mode on typical parts: gain error 1 to 2.6 %, cross-axis coupling
# 0.2 to 1 % and a fixture that holds each face up to 0.5 degrees off vertical. The check
# after the write and `verify` afterwards must not mistake any of these for an offset.
# The 8451 and the 8452 share one model and run side by side.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
. /bench/tests/suites/helper/common.inc

typical_six() { # part idx seed
	local part=$1 idx=$2 seed=$3 tag="mma$1 six typical" bias n_face face
	sim_set "$idx" seed "$seed"
	bias=$(seeded_bias "$seed")
	sim_set "$idx" bias_ug $bias
	typical_board "$idx" "$seed"
	log "$tag: factory bias_ug $bias"
	n_face=$(six_samples "$idx" "$part" 1)
	run_cal /tmp/typ.$part.log -d "mma$part" six --clear
	for face in +Z -Z +X -X +Y -Y; do
		sim_set "$idx" orientation $(tilted_face "$face" "$seed")
		run_cal /tmp/typ.$part.log -d "mma$part" --samples "$n_face" six --face "$face"
		check_eq "$tag: face $face exits 0" 0 $? || return 1
	done
	check_truth "$idx" "$tag"
	# verify on the last face (-Y up), with the sensitivity the store saved: the vertical
	# axis must not show the gain error. The horizontal axes carry the cross-axis coupling
	# and the fixture's tilt, which one pose cannot tell from an offset.
	rm -f /tmp/typ.$part.jsonl
	run_cal /tmp/typ.$part.log -d "mma$part" --samples "$n_face" --log /tmp/typ.$part.jsonl verify
	check "$tag: verify used the saved sensitivity" grep -q "saved sensitivity" /tmp/typ.$part.log
	set -- $(json_array /tmp/typ.$part.jsonl residual_mg)
	log "$tag: verify residual_mg $*"
	check_range "$tag: verify's vertical (Y) residual within 1.5 mg" -1.5 1.5 "${2:-x}"
}

# A big correction on the 10-bit part: its check after the write must see only samples
# converted after the write.
big_flat() { # part idx seed
	local part=$1 idx=$2 seed=$3 tag="mma$1 flat 106 mg"
	sim_set "$idx" seed "$seed"
	sim_set "$idx" orientation +Z
	sim_set "$idx" gain_ppm 0 0 0
	sim_set "$idx" cross_ppm 0 0 0 0 0 0
	sim_set "$idx" bias_ug 106000 -61000 23000
	run_cal /tmp/big.$part.log -d "mma$part" flat
	check_eq "$tag: exits 0" 0 $?
	check_truth "$idx" "$tag"
}

if helper_drv_up 8451,8452; then
	in_pair typical_six "8451 0 41" "8452 1 42"
	helper_drv_down
fi
if helper_drv_up 8453; then
	typical_six 8453 0 43
	big_flat 8453 0 44
	helper_drv_down
fi
dmesg_clean "no kernel warnings"
bench_end
