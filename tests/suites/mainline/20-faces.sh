# On each of the six faces, Debian's mma8452 reads +1 g on the axis pointing up and
# 0 g on the other two, in the part's own counts.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
plan 55

samples=16
for part in 8451 8452 8453; do
	mainline_attach "$part" || { sim_unload; continue; }
	cpg=$(part_counts_per_g "$part" 2)
	# Probe leaves 2 g, 50 Hz, normal mode: OSR 4 (facts table). The mean of N samples
	# is within 5 sigma / sqrt(N) of the truth, plus one count of quantization.
	sigma=$(sim_sigma_counts 0 "$part" 2 4)
	tol=$(calc %.2f '5 * s / root(n) + 1' s="$sigma" n="$samples")
	log "mma$part: $cpg counts/g, model noise $sigma counts rms per sample, tolerance +/-$tol counts on a mean of $samples"
	for face in +X -X +Y -Y +Z -Z; do
		sim_set 0 orientation "$face" || { not_ok "mma$part $face: set the orientation" "write failed"; continue; }
		for axis in x y z; do
			file=$MAINLINE_DEV/in_accel_${axis}_raw
			# One read lets a sample from before the turn go by.
			read -r _ <"$file"
			case $face in
			+$(echo $axis | tr xyz XYZ)) want=$cpg ;;
			-$(echo $axis | tr xyz XYZ)) want=-$cpg ;;
			*) want=0 ;;
			esac
			stats=$(attr_stats "$file" "$samples") || stats="unreadable"
			check_near "mma$part $face: in_accel_${axis}_raw mean" "$want" "${stats%% *}" "$tol"
		done
	done
	mainline_detach
done
dmesg_clean "no kernel warnings"
bench_end
