# in_accel_sampling_frequency sets CTRL_REG1 DR and the part then produces samples at
# that rate, measured from the model's conversion counters over the guest's clock.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
plan 37

window=2
# The guest's uptime, then samples_generated + samples_slipped, read back to back.
clock_and_conversions() {
	cat /proc/uptime "$(sim_path 0 counters)" | awk '
		NR == 1 { t = $1 }
		$1 == "samples_generated" || $1 == "samples_slipped" { n += $2 }
		END { printf "%s %d\n", t, n }'
}
for part in 8451 8452 8453; do
	mainline_attach "$part" || { sim_unload; continue; }
	check_eq "mma$part: sampling_frequency_available lists the 8 ODRs" \
		"1.56 6.25 12.5 50 100 200 400 800" \
		"$(tr ' ' '\n' <"$MAINLINE_DEV/sampling_frequency_available" | grep . | sort -n | awk '{ printf "%s%g", (NR > 1 ? " " : ""), $1 }')"
	for pair in 800:0 100:3 12.5:5; do
		hz=${pair%:*}
		dr=${pair#*:}
		if ! dev_write in_accel_sampling_frequency "$hz"; then
			not_ok "mma$part: write in_accel_sampling_frequency $hz" "write failed"
			continue
		fi
		check_eq "mma$part $hz Hz: CTRL_REG1 DR" "$dr" $((($(sim_reg 0 0x2a) >> 3) & 7))
		check_near "mma$part $hz Hz: the attribute reads back" "$hz" "$(dev_read in_accel_sampling_frequency)" 0.000001
		# The model's clock: conversions made plus those a stalled guest made it skip
		# (samples_slipped) are ODR x active time, however loaded the host is. Each end
		# of the window reads the guest's clock and the counters in one process, so the
		# time a loaded guest takes to start a command falls outside the window.
		set -- $(clock_and_conversions)
		sleep "$window"
		set -- "$@" $(clock_and_conversions)
		n=$(($4 - $2))
		rate=$(awk -v n="$n" -v a="$1" -v b="$3" 'BEGIN { printf "%.2f", n / (b - a) }')
		# 5 % for timer slack under emulation, plus one sample at either end of the window.
		tol=$(awk -v hz="$hz" -v w="$window" 'BEGIN { printf "%.2f", hz * 0.05 + 2 / w }')
		check_near "mma$part $hz Hz: the model's sample rate ($n conversions)" "$hz" "$rate" "$tol"
	done
	before=$(sim_reg 0 0x2a)
	check_fail "mma$part: sampling frequency 123 is refused" dev_write in_accel_sampling_frequency 123
	check_eq "mma$part: CTRL_REG1 unchanged by the refused write" "$before" "$(sim_reg 0 0x2a)"
	mainline_detach
done
dmesg_clean "no kernel warnings"
bench_end
