# Every attribute of each part, read and written with good and bad values: good
# values reach their register fields, bad ones fail and change nothing.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 550

# bad NAME VALUE: the write fails and neither the attribute nor any register moves.
bad() {
	_before_attr=$(attr "$1")
	_before_regs=$(cfg_regs)
	check_fail "$P: $1 refuses '$2'" put "$1" "$2"
	check_eq "$P: ... $1 unchanged after '$2'" "$_before_attr" "$(attr "$1")"
	check_eq "$P: ... no register changed after '$2'" "$_before_regs" "$(cfg_regs)"
}

# The part is woken for each register read without a raw read (resume, common.inc):
# most reads here follow a configuration change, after which a raw read waits two
# sample periods.
CFG_WAKE=resume

# field REG SHIFT MASK: a field of a model register, after waking the part.
field() {
	resume
	echo $((($(sim_reg 0 "$1") >> $2) & $3))
}

for P in 8451 8452 8453; do
	drv_up mma$P parts=$P || exit 1
	case $P in 8453) hpf=0 ;; *) hpf=1 ;; esac

	# full scale
	set -- $(attr in_accel_scale_available)
	check_eq "$P: three scales offered" 3 $#
	i=0
	for s in "$@"; do
		check "$P: scale $s accepted" put in_accel_scale "$s"
		check_eq "$P: scale reads back $s" "$s" "$(attr in_accel_scale)"
		check_eq "$P: FS field is $i" $i "$(field 0x0e 0 3)"
		want=$(awk -v c="$(counts_per_g $P $i)" 'BEGIN { printf "%.9f", 9.80665 / c }')
		check_eq "$P: scale $i is 1 g / counts per g" "$want" "$s"
		i=$((i + 1))
	done
	put in_accel_scale "$1"
	bad in_accel_scale 0.5
	bad in_accel_scale abc
	bad in_accel_scale 0.002

	# output data rate
	check_eq "$P: eight rates" "800.000000 400.000000 200.000000 100.000000 50.000000 12.500000 6.250000 1.562500" \
		"$(attr in_accel_sampling_frequency_available)"
	i=0
	for f in $(attr in_accel_sampling_frequency_available); do
		check "$P: rate $f accepted" put in_accel_sampling_frequency "$f"
		check_eq "$P: DR field is $i" $i "$(field 0x2a 3 7)"
		i=$((i + 1))
	done
	put in_accel_sampling_frequency 50
	bad in_accel_sampling_frequency 51
	bad in_accel_sampling_frequency 0
	bad in_accel_sampling_frequency -800
	bad in_accel_sampling_frequency fast

	# oversampling and power mode: CTRL_REG2 MODS, bits 1:0 (not SMODS, 4:3)
	check_eq "$P: ratios at 50 Hz" "4 32 2" "$(attr in_accel_oversampling_ratio_available)"
	check "$P: oversampling 32 accepted" put in_accel_oversampling_ratio 32
	check_eq "$P: 32 at 50 Hz is high resolution, MODS=2" 2 "$(field 0x2b 0 3)"
	check_eq "$P: SMODS untouched" 0 "$(field 0x2b 3 3)"
	check_eq "$P: power_mode follows" high_resolution "$(attr in_accel_power_mode)"
	check "$P: oversampling 2 accepted" put in_accel_oversampling_ratio 2
	check_eq "$P: 2 at 50 Hz is low power, MODS=3" 3 "$(field 0x2b 0 3)"
	bad in_accel_oversampling_ratio 16
	bad in_accel_oversampling_ratio 2.5
	check_eq "$P: four power modes" "normal low_noise_low_power high_resolution low_power" \
		"$(attr in_accel_power_mode_available)"
	# power_mode only names the mode the oversampling ratio selected: one writable
	# control per register field
	check_fail "$P: power_mode is read-only" put in_accel_power_mode normal
	check_eq "$P: ... and still reads low_power" low_power "$(attr in_accel_power_mode)"
	check_eq "$P: ... with MODS still 3" 3 "$(field 0x2b 0 3)"
	# at 1.5625 Hz every mode has a ratio of its own
	put in_accel_sampling_frequency 1.562500
	check_eq "$P: low power at 1.5625 Hz oversamples 16" 16 "$(attr in_accel_oversampling_ratio)"
	check_eq "$P: ratios at 1.5625 Hz" "128 32 1024 16" "$(attr in_accel_oversampling_ratio_available)"
	i=0
	for r in 128 32 1024 16; do
		check "$P: oversampling $r accepted" put in_accel_oversampling_ratio $r
		check_eq "$P: MODS is $i for ratio $r" $i "$(field 0x2b 0 3)"
		i=$((i + 1))
	done
	check_eq "$P: power_mode follows the last ratio" low_power "$(attr in_accel_power_mode)"
	put in_accel_oversampling_ratio 128
	check_eq "$P: normal at 1.5625 Hz oversamples 128" 128 "$(attr in_accel_oversampling_ratio)"
	put in_accel_sampling_frequency 100

	# low noise: refused above 4 g, and 8 g refused while on
	set -- $(attr in_accel_scale_available)
	put in_accel_scale "$3"
	bad in_accel_low_noise_en 1
	put in_accel_scale "$2"
	check "$P: low noise on at 4 g" put in_accel_low_noise_en 1
	check_eq "$P: LNOISE bit set" 1 "$(field 0x2a 2 1)"
	check_eq "$P: low_noise_en reads 1" 1 "$(attr in_accel_low_noise_en)"
	bad in_accel_scale "$3"
	check_eq "$P: 8 g is not offered while low noise is on" "$1 $2" "$(attr in_accel_scale_available)"
	check "$P: 2 g allowed with low noise" put in_accel_scale "$1"
	check "$P: low noise off" put in_accel_low_noise_en 0
	check_eq "$P: LNOISE bit clear" 0 "$(field 0x2a 2 1)"
	check_eq "$P: 8 g offered again" "$1 $2 $3" "$(attr in_accel_scale_available)"
	bad in_accel_low_noise_en maybe

	# high-pass filter on the data path
	if [ $hpf = 1 ]; then
		check_eq "$P: cut-offs at 100 Hz normal" "4.000000 2.000000 1.000000 0.500000" \
			"$(attr in_accel_filter_high_pass_3db_frequency_available)"
		check_eq "$P: filter off by default" 0.000000 "$(attr in_accel_filter_high_pass_3db_frequency)"
		check "$P: cut-off 1 Hz accepted" put in_accel_filter_high_pass_3db_frequency 1
		check_eq "$P: SEL is 2" 2 "$(field 0x0f 0 3)"
		check_eq "$P: HPF_OUT set" 1 "$(field 0x0e 4 1)"
		check_eq "$P: cut-off reads 1 Hz" 1.000000 "$(attr in_accel_filter_high_pass_3db_frequency)"
		check_range "$P: filtered z sits near 0 g" -200 200 "$(sleep 0.5; attr in_accel_z_raw)"
		check "$P: cut-off 0 turns it off" put in_accel_filter_high_pass_3db_frequency 0
		check_eq "$P: HPF_OUT clear" 0 "$(field 0x0e 4 1)"
		bad in_accel_filter_high_pass_3db_frequency 3
		bad in_accel_filter_high_pass_3db_frequency 16
	else
		check_fail "$P: no data high-pass filter" test -e "$DEV/in_accel_filter_high_pass_3db_frequency"
	fi

	# calibbias: OFF_X/Y/Z in their own units
	check_eq "$P: calibbias range" "[-128 1 127]" "$(attr in_accel_calibbias_available)"
	for a in x y z; do
		for v in 127 -128 0 5; do
			check "$P: $a calibbias $v accepted" put in_accel_${a}_calibbias $v
			check_eq "$P: $a calibbias reads $v" $v "$(attr in_accel_${a}_calibbias)"
			resume
			check_eq "$P: OFF_$a holds $v" $v "$(sim_reg_s8 0 "$(off_reg $a)")"
		done
		bad in_accel_${a}_calibbias 128
		bad in_accel_${a}_calibbias -129
		bad in_accel_${a}_calibbias 1.5
		bad in_accel_${a}_calibbias abc
		put in_accel_${a}_calibbias 0
	done

	check_eq "$P: identity mount matrix without the property" "1, 0, 0; 0, 1, 0; 0, 0, 1" \
		"$(attr in_accel_mount_matrix)"
	check_eq "$P: no write while active in all of it" 0 "$(violations)"
	drv_down
done

# firmware properties through the software node
drv_up mma8451 parts=8451 mount_matrix=0,1,0,1,0,0,0,0,-1 label=lid-accel || exit 1
check_eq "mount-matrix reaches in_accel_mount_matrix" "0, 1, 0; 1, 0, 0; 0, 0, -1" "$(attr in_accel_mount_matrix)"
check_eq "label reaches the device" lid-accel "$(attr label)"
drv_down
dmesg_clean "dmesg clean"
bench_end
