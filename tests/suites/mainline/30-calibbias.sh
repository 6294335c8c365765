# in_accel_{x,y,z}_calibbias lands in OFF_X/Y/Z, and one OFF LSB (1/512 g) moves the
# output by counts_per_g / 512 counts on every part and range: AN4069's nine factors
# (8451: 8, 4, 2; 8452: 2, 1, 1/2; 8453: 1/2, 1/4, 1/8 counts per LSB at 2/4/8 g).
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
plan 88

samples=24
step=100 # the shift is measured between OFF_X = +step and -step

twos() { # value -> the register's 8-bit two's complement, decimal
	echo $((($1 + 256) % 256))
}

for part in 8451 8452 8453; do
	mainline_attach "$part" || { sim_unload; continue; }
	sim_set 0 orientation +Z
	fs=0
	for g in 2 4 8; do
		tag="mma$part ${g} g"
		mainline_set_range "$part" "$g" ||
			{ not_ok "$tag: select the range through in_accel_scale" "write failed"; fs=$((fs + 1)); continue; }
		check_eq "$tag: XYZ_DATA_CFG FS follows in_accel_scale" "$fs" $(($(sim_reg 0 0x0e) & 3))
		fs=$((fs + 1))

		# Each axis lands in its own register, negative values as two's complement.
		for pair in x:0x2f:37 y:0x30:-41 z:0x31:-128; do
			axis=${pair%%:*}
			rest=${pair#*:}
			reg=${rest%%:*}
			val=${rest#*:}
			if dev_write "in_accel_${axis}_calibbias" "$val"; then
				check_eq "$tag: calibbias $val lands in OFF_$(echo $axis | tr xyz XYZ)" "$(twos "$val")" "$(sim_reg 0 "$reg")"
				check_eq "$tag: in_accel_${axis}_calibbias reads back" "$val" "$(dev_read "in_accel_${axis}_calibbias")"
			else
				not_ok "$tag: write in_accel_${axis}_calibbias $val" "write failed"
			fi
		done
		dev_write in_accel_y_calibbias 0
		dev_write in_accel_z_calibbias 0

		factor=$(part_counts_per_off_lsb "$part" "$g")
		sigma=$(sim_sigma_counts 0 "$part" "$g" 4)
		# Difference of two means of N: sqrt(2) x sigma / sqrt(N), taken at 5 sigma,
		# plus one count of quantization at each end; divided by the 2 x step LSB.
		tol=$(calc %.4f '(5 * root(2) * s / root(n) + 2) / (2 * st)' s="$sigma" n="$samples" st="$step")
		file=$MAINLINE_DEV/in_accel_x_raw
		dev_write in_accel_x_calibbias "$step"
		read -r _ <"$file"
		hi=$(attr_stats "$file" "$samples")
		dev_write in_accel_x_calibbias "-$step"
		read -r _ <"$file"
		lo=$(attr_stats "$file" "$samples")
		per_lsb=$(awk -v a="${hi%% *}" -v b="${lo%% *}" -v st="$step" 'BEGIN { printf "%.4f", (a - b) / (2 * st) }')
		log "$tag: X mean $(echo "$hi" | cut -d' ' -f1) at OFF_X=+$step, $(echo "$lo" | cut -d' ' -f1) at -$step"
		check_near "$tag: one OFF LSB moves X by $factor counts (+/-$tol)" "$factor" "$per_lsb" "$tol"
		dev_write in_accel_x_calibbias 0
	done

	# Out-of-range and malformed values are refused and leave the register alone.
	dev_write in_accel_x_calibbias 5
	check_fail "mma$part: calibbias 128 is refused" dev_write in_accel_x_calibbias 128
	check_fail "mma$part: calibbias -129 is refused" dev_write in_accel_x_calibbias -129
	check_fail "mma$part: calibbias 'ten' is refused" dev_write in_accel_x_calibbias ten
	check_eq "mma$part: OFF_X still holds 5 after the refused writes" 5 "$(sim_reg 0 0x2f)"
	check_eq "mma$part: no configuration register was written while active" 0 \
		"$(sim_counter 0 active_write_violations)"
	mainline_detach
done
dmesg_clean "no kernel warnings"
bench_end
