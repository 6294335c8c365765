# A triggered buffer driven by mainline's own data-ready trigger delivers samples at the
# ODR, each with the part's values; the model's INT1 line carries the interrupts.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
plan 37

samples=50
hz=100
for part in 8451 8452 8453; do
	mainline_attach "$part" || { sim_unload; continue; }
	dev=$MAINLINE_DEV
	num=${dev##*iio:device}
	trig="mma$part-dev$num"
	tag="mma$part buffer"
	sim_set 0 orientation -Y
	dev_write in_accel_sampling_frequency "$hz"
	check "$tag: select trigger $trig" dev_write trigger/current_trigger "$trig"
	for el in in_accel_x_en in_accel_y_en in_accel_z_en in_timestamp_en; do
		dev_write "scan_elements/$el" 1
	done
	dev_write buffer/length 256
	# Mainline's scan layout: three be16 words, left-justified, then the s64 timestamp
	# at the next 8-byte boundary.
	case $part in 8451) bits=14 ;; 8452) bits=12 ;; 8453) bits=10 ;; esac
	check_eq "$tag: in_accel_x_type" "be:s$bits/16>>$((16 - bits))" "$(dev_read scan_elements/in_accel_x_type)"
	sim_set 0 reset_counters 1
	if ! check "$tag: enable the buffer" dev_write buffer/enable 1; then
		mainline_detach
		continue
	fi
	check_eq "$tag: the trigger enabled the part's DRDY interrupt (CTRL_REG4 bit 0)" 1 $(($(sim_reg 0 0x2d) & 1))
	record=16
	timeout 20 head -c $((record * samples)) "/dev/iio:device$num" >/tmp/buffer.bin
	dev_write buffer/enable 0
	conversions=$(($(sim_counter 0 samples_generated) + $(sim_counter 0 samples_slipped)))
	got=$(($(wc -c </tmp/buffer.bin) / record))
	check_eq "$tag: $samples records read from /dev/iio:device$num" "$samples" "$got"
	check_range "$tag: one INT1 interrupt per sample at least" "$samples" 100000 "$(sim_counter 0 irqs_int1)"
	check_eq "$tag: disabling the buffer clears the DRDY interrupt enable" 0 $(($(sim_reg 0 0x2d) & 1))

	# Per record: x y z (sign-extended counts) and the timestamp in ns.
	od -An -v -tu1 /tmp/buffer.bin | awk -v rec=$record -v div=$((1 << (16 - bits))) '
		{ for (i = 1; i <= NF; i++) b[n++] = $i }
		function word(o,   v, q, f) {
			v = b[o] * 256 + b[o + 1]
			if (v >= 32768) v -= 65536
			# An arithmetic shift right: floor, not truncation toward zero.
			q = v / div
			f = int(q)
			return f > q ? f - 1 : f
		}
		END {
			for (r = 0; r + rec <= n; r += rec) {
				ts = 0
				for (k = 7; k >= 0; k--) ts = ts * 256 + b[r + 8 + k]
				printf "%d %d %d %.0f\n", word(r), word(r + 2), word(r + 4), ts
			}
		}' >/tmp/buffer.txt
	cpg=$(part_counts_per_g "$part" 2)
	sigma=$(sim_sigma_counts 0 "$part" 2 4)
	tol=$(calc %.2f '5 * s / root(n) + 1' s="$sigma" n="$samples")
	col=1
	for want in 0 "-$cpg" 0; do
		axis=$(echo xyz | cut -c$col)
		mean=$(awk -v c=$col '{ s += $c } END { if (NR) printf "%.3f", s / NR }' /tmp/buffer.txt)
		check_near "$tag: mean $axis over the records (face -Y, +/-$tol)" "$want" "$mean" "$tol"
		col=$((col + 1))
	done
	# For a failed mean: which records are off the face by more than 6 sigma, and when.
	awk -v c="$cpg" -v t="$(calc %.1f '6 * s + 1' s="$sigma")" '
		function off(v, w) { return (v - w > t || w - v > t) }
		off($1, 0) || off($2, -c) || off($3, 0) {
			if (++n <= 5) printf "# %s: record %d of %d is off the face: %d %d %d at %s ns\n", tag, NR, total, $1, $2, $3, $4
		}' tag="$tag" total="$got" /tmp/buffer.txt
	check_eq "$tag: timestamps strictly increase" 0 \
		"$(awk 'NR > 1 && $4 <= prev { bad++ } { prev = $4 } END { print bad + 0 }' /tmp/buffer.txt)"
	# A stalled guest makes the model convert the overdue samples in one burst (or skip
	# them: samples_slipped), and mainline reads one record per interrupt: records then
	# miss conversions and the timestamps' step grows. So the span of the timestamps is
	# bounded by the model's clock: at least one period per record (10 % for timer
	# slack), at most the conversions made from enable to disable (which also cover the
	# time before the first record and after the last) plus 10 %.
	span=$(awk 'NR == 1 { first = $4 } { last = $4 } END { if (NR > 1) printf "%.6f", (last - first) / 1e9 }' /tmp/buffer.txt)
	check_range "$tag: timestamps span $((samples - 1)) to $conversions periods of 1/$hz s (+/-10 %)" \
		"$(calc %.6f '(n - 1) / h * 0.9' n="$samples" h="$hz")" \
		"$(calc %.6f 'c / h * 1.1' c="$conversions" h="$hz")" "$span"
	# current_trigger stays set: mainline's remove unregisters its trigger through
	# indio_dev->trig, so after `echo "" > current_trigger` the trigger outlives the
	# driver and industrialio, and poweroff oopses in device_shutdown on it.
	mainline_detach
done
dmesg_clean "no kernel warnings"
bench_end
