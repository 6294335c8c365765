# Debian's own mma8452 driver on a simulated MMA8451Q: what it reads on each of the six
# faces, in counts and in g, next to what the part is told it feels.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh

part=8451
samples=8
mainline_attach "$part" || exit 1
scale=$(dev_read in_accel_scale)
cpg=$(part_counts_per_g "$part" 2)
sigma=$(sim_sigma_counts 0 "$part" 2 4)
tol=$(calc %.1f '5 * s / root(n) + 1' s="$sigma" n="$samples")
log ""
log "Debian's mma8452 ($(uname -r)) on a simulated MMA8451Q, 2 g range, 50 Hz;"
log "in_accel_scale = $scale m/s^2 per count ($cpg counts per g); mean of $samples samples per axis."
log ""
log "  face up |  x raw    y raw    z raw |   x (g)    y (g)    z (g)"
log "  --------+--------------------------+---------------------------"
for face in +X -X +Y -Y +Z -Z; do
	sim_set 0 orientation "$face"
	row=
	for axis in x y z; do
		file=$MAINLINE_DEV/in_accel_${axis}_raw
		read -r _ <"$file"
		mean=$(iio_mean "$file" "$samples") || mean=nan
		row="$row $mean"
		case $face in
		+$(echo $axis | tr xyz XYZ)) want=$cpg ;;
		-$(echo $axis | tr xyz XYZ)) want=-$cpg ;;
		*) want=0 ;;
		esac
		check_near "face $face: $axis reads $want counts (+/-$tol)" "$want" "$mean" "$tol"
	done
	log "$(echo "$row" | awk -v f="$face" -v s="$scale" '{
		printf "  %-7s | %7.1f  %7.1f  %7.1f | %+7.3f  %+7.3f  %+7.3f", f, $1, $2, $3,
			$1 * s / 9.80665, $2 * s / 9.80665, $3 * s / 9.80665 }')"
done
log ""
mainline_detach
bench_end
