# The data path without noise: counts per g for all nine part x range
# combinations, the six faces, OFF registers at 1/512 g, bias, gain,
# cross-axis, saturation, LNOISE's 4 g limit and the high-pass output.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/chipsim/common.inc
plan 39

# range_check IDX ADDR PART BITS: +Z at 2/4/8 g reads counts per g on Z.
range_check() {
	sim_set "$1" noise_ug_rthz 0 0
	for fs in 0 1 2; do
		cpg=$((1 << ($4 - 2 - fs)))
		standby_write "$2" 0x19 0x0e $fs
		check_eq "$3 at $((2 << fs)) g reads $cpg counts at +Z" "0 0 $cpg" "$(fresh "$2" "$4")"
	done
}

chip_load parts=8451,8452 addrs=0x1c,0x1d || exit 1
range_check 0 0x1c 8451 14
range_check 1 0x1d 8452 12

A=0x1c
standby_write $A 0x19 0x0e 0x00
for face in +X:4096,0,0 -X:-4096,0,0 +Y:0,4096,0 -Y:0,-4096,0 +Z:0,0,4096 -Z:0,0,-4096; do
	sim_set 0 orientation "${face%%:*}"
	want=$(echo "${face#*:}" | tr ',' ' ')
	check_eq "8451 face ${face%%:*} reads $want" "$want" "$(fresh $A 14)"
done
sim_set 0 orientation 0 0 1000000
check_eq "orientation reads back in micro-g" "0 0 1000000" "$(sim_get 0 orientation)"
check_fail "an unknown face is refused" sim_set 0 orientation +W
check_fail "two numbers are refused" sim_set 0 orientation 1 2
check_eq "a refused write changed nothing" "0 0 1000000" "$(sim_get 0 orientation)"

standby_write $A 0x19 0x2f 0xf8 0x31 0x08
check_eq "OFF_X=-8, OFF_Z=+8 at 2 g: -64 and +64 counts" "-64 0 4160" "$(fresh $A 14)"
check_eq "truth_offset_ug applies 1/512 g per LSB" "-15625 0 15625" "$(sim_get 0 truth_offset_ug)"
standby_write $A 0x19 0x0e 0x02
check_eq "the same OFF at 8 g: -16 and +16 counts" "-16 0 1040" "$(fresh $A 14)"
standby_write $A 0x19 0x0e 0x00 0x2f 0x00 0x31 0x00

sim_set 0 bias_ug 0 0 10000
check_eq "bias 10 mg on Z adds 41 counts (40.96)" "0 0 4137" "$(fresh $A 14)"
check_eq "truth_offset_ug includes the bias" "0 0 10000" "$(sim_get 0 truth_offset_ug)"
sim_set 0 bias_ug 0 0 0
sim_set 0 gain_ppm 0 0 10000
check_eq "gain +1 % on Z: 4137 counts (4136.96)" "0 0 4137" "$(fresh $A 14)"
sim_set 0 gain_ppm 0 0 0
sim_set 0 cross_ppm 0 0 0 0 20000 0
sim_set 0 orientation +X
check_eq "2 % of X appears on Z: 82 counts (81.92)" "4096 0 82" "$(fresh $A 14)"
sim_set 0 cross_ppm 0 0 0 0 0 0
sim_set 0 orientation 0 0 3000000
check_eq "3 g saturates 2 g range at +8191" "0 0 8191" "$(fresh $A 14)"
sim_set 0 orientation 0 0 -3000000
check_eq "-3 g saturates at -8192" "0 0 -8192" "$(fresh $A 14)"
sim_set 0 orientation 0 0 5000000
standby_write $A 0x19 0x0e 0x02
check_eq "5 g at 8 g range: 5120 counts" "0 0 5120" "$(fresh $A 14)"
standby_write $A 0x1d
check_eq "LNOISE at 8 g saturates at 4 g" "0 0 4095" "$(fresh $A 14)"

# high-pass output: 100 Hz, normal mode, SEL=3 is a 0.5 Hz cutoff
sim_set 0 orientation +Z
standby_write $A 0x19 0x0e 0x10 0x0f 0x03
check_eq "HPF_OUT removes static gravity" "0 0 0" "$(fresh $A 14)"
# Each output after the step is alpha = 100 / (100 + 2 pi 0.5) times the one before.
# How many conversions lie between the step and each read comes from the model's
# counter, read around it (one more for the conversion a read can straddle), so the
# bounds hold however slowly the guest ran; 2 counts allow the model's rounding.
hpf_bound() { # SCALE CONVERSIONS: SCALE * alpha^CONVERSIONS, less 2 counts
	awk -v z="$1" -v n="$2" 'BEGIN { a = 100 / (100 + 3.14159265); for (i = 0; i < n; i++) z *= a
		printf "%d\n", z - 2 }'
}
c0=$(sim_counter 0 samples_generated)
sim_set 0 orientation 0 0 2000000
z1=$(field 3 $(fresh $A 14))
c1=$(sim_counter 0 samples_generated)
check_range "a 1 g step passes the high-pass, decayed by at most the $((c1 - c0 + 1)) conversions since" \
	"$(hpf_bound 4096 $((c1 - c0 + 1)))" 4098 "$z1"
check "50 conversions later" wait_samples 0 50
z2=$(field 3 $(fresh $A 14))
c2=$(sim_counter 0 samples_generated)
check_range "and then decays: at least 49 conversions after the first read, at most $((c2 - c0 + 1)) after the step" \
	"$(hpf_bound 4096 $((c2 - c0 + 1)))" "$(($(hpf_bound "$z1" 49) + 4))" "$z2"
check_eq "8452 keeps HPF_OUT" $((0x10)) "$(wr 0x1d 0x2a 0 && wr 0x1d 0x0e 0x10 && rd 0x1d 0x0e)"
sim_unload

chip_load parts=8453 addrs=0x1c || exit 1
range_check 0 0x1c 8453 10
check_eq "8453 has no HPF_OUT bit" 0 "$(wr 0x1c 0x2a 0 && wr 0x1c 0x0e 0x10 && rd 0x1c 0x0e)"
sim_set 0 bias_ug -19531 0 0
wr 0x1c 0x2a 0x19
check_eq "8453 2 g: -19.531 mg bias reads -5 counts" "-5 0 256" "$(fresh 0x1c 10)"
standby_write 0x1c 0x19 0x2f 0x0a
check_eq "AN4069 example: OFF_X=+10 cancels -5 counts" "0 0 256" "$(fresh 0x1c 10)"
sim_unload
dmesg_clean "no kernel warnings"
bench_end
