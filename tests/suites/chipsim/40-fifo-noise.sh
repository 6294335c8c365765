# The 8451's FIFO (fill and circular modes, watermark, overflow, count, the
# burst that drains it), determinism with a fixed seed, and the noise model's
# standard deviation at two ODR/mode settings.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/chipsim/common.inc
plan 40

A=0x1c
fcnt() { echo $(($(rd $A 0x00) & 63)); }
fifo_full() { [ "$(fcnt)" -eq 32 ]; }

# fill_and_stop F_SETUP CTRL1: FIFO cleared, part active until 32 samples, standby.
fill_and_stop() {
	wr $A 0x2a 0 && wr $A 0x09 0 && wr $A 0x09 "$1" && wr $A 0x2a "$2" || return 1
	wait_for 10 fifo_full || return 1
	wr $A 0x2a 0
}

# drain N: N samples in one burst, printed as signed counts.
drain() {
	burst $A 0x01 $((6 * $1)) | awk '{
		for (i = 1; i < NF; i += 2) {
			v = $i * 256 + $(i + 1); if (v >= 32768) v -= 65536
			printf "%s%d", (i > 1 ? " " : ""), v / 4
		}
		print ""
	}'
}

chip_load parts=8451,8452 addrs=0x1c,0x1d || exit 1
sim_set 0 noise_ug_rthz 0 0

check "fill mode stops at 32 samples" fill_and_stop 0x94 0x01
st=$(rd $A 0x00)
check_eq "F_STATUS: overflow, watermark (20), count 32" $((0x80 | 0x40 | 32)) "$st"
check_eq "F_STATUS read cleared F_OVF" $((0x40 | 32)) "$(rd $A 0x00)"
check_eq "fill mode overwrote nothing" 0 "$(sim_counter 0 samples_overwritten)"
d=$(drain 10)
check_eq "a 60-byte burst drains 10 samples of +Z" \
	"$(for i in 1 2 3 4 5 6 7 8 9 10; do printf '0 0 4096 '; done | sed 's/ $//')" "$d"
check_eq "22 samples left, watermark still reached" $((0x40 | 22)) "$(rd $A 0x00)"
drain 3 >/dev/null
check_eq "19 left: below the watermark" 19 "$(rd $A 0x00)"
set -- $(burst $A 0x05 3)
check_eq "F_READ off: after Z_LSB the address wraps to X_MSB" "64 0 0" "$*"
check_eq "that burst popped one sample" 18 "$(fcnt)"
wr $A 0x2a 0x02
set -- $(burst $A 0x01 6)
check_eq "F_READ: 6 bytes are X/Y/Z MSB of two samples" "0 0 64 0 0 64" "$*"
check_eq "... and popped two" 16 "$(fcnt)"
wr $A 0x2a 0
drain 16 >/dev/null
check_eq "drained FIFO counts 0" 0 "$(rd $A 0x00)"
check_eq "an empty FIFO reads zeros" "0 0 0" "$(drain 1)"

wr $A 0x2d 0x40
# From an empty FIFO in standby, every conversion either sits in the FIFO or has
# overwritten one that did: samples_generated must be 32 + samples_overwritten exactly.
sim_set 0 reset_counters 1
check "circular mode fills" fill_and_stop 0x40 0x01
check "circular mode kept overwriting" test "$(sim_counter 0 samples_overwritten)" -gt 0
check_eq "INT_SOURCE shows SRC_FIFO" $((0x40)) "$(rd $A 0x0c)"
check_eq "F_STATUS: overflow, count 32" $((0x80 | 32)) "$(rd $A 0x00)"
check_eq "reading F_STATUS cleared SRC_FIFO" 0 "$(rd $A 0x0c)"
check_eq "samples_generated counts every conversion: the 32 kept and each overwritten" \
	$((32 + $(sim_counter 0 samples_overwritten))) "$(sim_counter 0 samples_generated)"
check_eq "the 8452 has no F_SETUP" 0 "$(wr 0x1d 0x09 0x40 && rd 0x1d 0x09)"
check_eq "the 8452 STATUS stays the data status" 0 "$(rd 0x1d 0x00)"

# the FIFO interrupt also ends when the FIFO drains below the watermark
src_fifo() { [ $(($(rd $A 0x0c) & 0x40)) -ne 0 ]; }
# The stop must come within the 12 conversions (0.96 s) between the watermark and
# full; a starved guest can miss that, and tries again.
watermark_then_stop() {
	for _try in 1 2 3; do
		wr $A 0x2a 0 && wr $A 0x09 0 && wr $A 0x09 0x94 || return 1
		wr $A 0x2a 0x29 || return 1
		wait_for 4 src_fifo || return 1
		wr $A 0x2a 0 || return 1
		n=$(($(sim_reg 0 0x00) & 63))
		[ "$n" -ge 32 ] || return 0
	done
	echo "# every try found the FIFO full before the stop" >&2
	return 1
}
check "at 12.5 Hz the watermark (20) raises SRC_FIFO" watermark_then_stop
check_range "stopped between the watermark and full" 20 31 "$n"
drain $((n - 19)) >/dev/null
check_eq "drained to 19, F_STATUS unread: SRC_FIFO is gone" 0 "$(rd $A 0x0c)"

# high-pass cutoff: after a step each HPF_OUT sample is alpha = ODR / (ODR +
# 2 pi fc) times the one before, fc from the table for MODS, ODR and SEL
hpf_ratio() { # CTRL1 CTRL2 SEL
	for _try in 1 2 3; do
		wr $A 0x2a 0 && sim_set 0 orientation +Z || return 1
		wr $A 0x2b "$2" && wr $A 0x0e 0x10 && wr $A 0x0f "$3" || return 1
		wr $A 0x09 0 && wr $A 0x09 0x80 && wr $A 0x2a "$1" || return 1
		# Two conversions at rest first, so the FIFO holds the step's start. Polled
		# without sleeping (sim_reg is builtins only): at 100 Hz one 0.1 s sleep of
		# wait_for is 10 conversions, and a slow guest's poll is longer.
		_polls=0
		while [ $(($(sim_reg 0 0x00) & 63)) -lt 2 ]; do
			_polls=$((_polls + 1))
			[ "$_polls" -lt 20000 ] || { echo "# hpf: no conversion" >&2; return 1; }
		done
		sim_set 0 orientation 0 0 2000000
		# Fill mode keeps the first 32: the ratio needs 3 of them after the step. A
		# starved guest can let the FIFO fill before the step; then it tries again.
		_held=$(($(sim_reg 0 0x00) & 63))
		[ "$_held" -gt 29 ] || break
		echo "# hpf: try $_try: the FIFO held $_held samples at the step" >&2
	done
	[ "$_held" -le 29 ] || { echo "# hpf: every try stepped too late" >&2; return 1; }
	wait_for 5 fifo_full || { echo "# hpf: the FIFO holds $(fcnt) after 5 s" >&2; return 1; }
	wr $A 0x2a 0
	_z=$(drain 32)
	echo "$_z" | awk '{ for (i = 3; i <= NF; i += 3) if ($i > 0) z[++n] = $i }
		END { if (n < 3) exit 1; printf "%.4f\n", z[2] / z[1] }' ||
		echo "# hpf: fewer than 3 samples after the step: $_z" >&2
}
alpha() { # ODR FC
	awk -v o="$1" -v f="$2" 'BEGIN { printf "%.4f\n", o / (o + 6.2831853 * f) }'
}
r=$(hpf_ratio 0x19 0x00 0)
check_near "normal, 100 Hz, SEL=0 (4 Hz): step ratio $r" "$(alpha 100 4)" "$r" 0.003
r=$(hpf_ratio 0x21 0x00 2)
check_near "normal, 50 Hz, SEL=2 (0.5 Hz): step ratio $r" "$(alpha 50 0.5)" "$r" 0.003
r=$(hpf_ratio 0x21 0x02 0)
check_near "high resolution, 50 Hz, SEL=0 (16 Hz): step ratio $r" "$(alpha 50 16)" "$r" 0.003
wr $A 0x2b 0 && wr $A 0x0e 0 && wr $A 0x0f 0
sim_set 0 orientation +Z

# determinism: the same seed and register writes give the same samples
sim_set 0 noise_ug_rthz 126 99
capture() { # SEED
	sim_set 0 seed "$1" && fill_and_stop 0x80 0x09 && drain 32 | md5sum | cut -d' ' -f1
}
run1=$(capture 42)
run2=$(capture 42)
run3=$(capture 43)
check "a seeded run captured 32 samples" test -n "$run1"
check_eq "seed 42 twice: the same 32 samples" "$run1" "$run2"
check "seed 43 gives other samples" test "$run1" != "$run3"
check_eq "seed reads back" 43 "$(sim_get 0 seed)"

# noise: sample variance of X and Y (the model's noise is independent per axis
# and per conversion, mean 0 at +Z) against (density^2 * 800 / OSR) counts^2 at
# 2 g (4096 counts/g), plus 1/12 for the quantization.  With n values the
# estimate is var * chi2(n - 1) / (n - 1); its bounds come from the
# Wilson-Hilferty form of the chi-square quantile,
#   q(z) = (1 - 2/(9k) + z * sqrt(2/(9k)))^3,  k = n - 1,
# at z = 4.892, i.e. a 5e-7 tail on each side: with a correct model each check
# fails once in a million runs.  The model's deviate (a sum of 12 uniforms) has a
# kurtosis of 2.9, below the Gaussian 3, so its variance estimate spreads
# slightly less and the bounds are conservative.  NOISE_FILLS = 8 gives
# n = 512, bounds 0.72..1.34 times the model: noise off by sqrt(2) (variance
# x2 or x0.5) lands inside them with a probability below 1e-8.
NOISE_FILLS=8
NOISE_Z=4.892
noise_var() { # CTRL1 CTRL2
	wr $A 0x2b "$2"
	i=0
	while [ $i -lt $NOISE_FILLS ]; do
		fill_and_stop 0x80 "$1" || return 1
		drain 32
		i=$((i + 1))
	done | awk '{ for (i = 1; i <= NF; i += 3) { s += $i + $(i + 1); q += $i * $i + $(i + 1) * $(i + 1); n += 2 } }
		END { if (n < 2) exit 1; m = s / n; printf "%d %.4f\n", n, (q - n * m * m) / (n - 1) }'
}
expect_var() { # DENSITY OSR
	calc %.4f 's * s * 800 / o + 1 / 12' s="$(calc %.8f "$1 * 4096 / 1e6")" o="$2"
}
chi2_bound() { # N Z: the ratio estimate / variance below which a fraction tail(Z) falls
	calc %.4f '(1 - a + z * root(a)) * (1 - a + z * root(a)) * (1 - a + z * root(a))' \
		a="$(calc %.10f "2 / (9 * ($1 - 1))")" z="$2"
}
check_noise() { # DESC CTRL1 CTRL2 DENSITY OSR
	set -- "$@" $(noise_var "$2" "$3")
	e=$(expect_var "$4" "$5")
	if [ "$6" != $((64 * NOISE_FILLS)) ]; then
		not_ok "$1" "expected $((64 * NOISE_FILLS)) values, got '$6'"
		return 1
	fi
	lo=$(calc %.4f "e * b" e="$e" b="$(chi2_bound "$6" -$NOISE_Z)")
	hi=$(calc %.4f "e * b" e="$e" b="$(chi2_bound "$6" $NOISE_Z)")
	check_range "$1: variance $7 counts^2 over $6 values (model $e)" "$lo" "$hi" "$7"
}
check_noise "normal mode at 400 Hz" 0x09 0x00 126 4
check_noise "LNOISE, high resolution at 50 Hz" 0x25 0x02 99 32

# samples_unread and samples_unwatched, which the driver suite accounts for a capture
# with. With the data-ready interrupt on, each sample that replaces one whose three
# OUT_x_MSB were not all read is unread: nobody reading, every sample but the first;
# one full read between two samples spares exactly one, wherever it falls, since the
# read comes after the first sample and the run goes on until a sample after it. With
# the interrupt off every sample is unwatched, read or not, and none unread.
B=0x1d
gen_at_least() { [ "$(sim_counter 1 samples_generated)" -ge "$1" ]; }
# unread_run CTRL4 READS: at 800 Hz from no unread sample, with READS (0 or 1) full reads.
unread_run() {
	wr $B 0x2a 0 && wr $B 0x2d "$1" && burst $B 0x01 6 >/dev/null &&
		sim_set 1 reset_counters 1 || return 1
	wr $B 0x2a 0x01 && wait_for 10 gen_at_least 1 || return 1
	if [ "$2" = 1 ]; then
		burst $B 0x01 6 >/dev/null || return 1
	fi
	_after=$(($(sim_counter 1 samples_generated) + 1))
	wait_for 10 gen_at_least $((_after > 20 ? _after : 20)) && wr $B 0x2a 0 && wr $B 0x2d 0
}
unread_unwatched() { echo "$(sim_counter 1 samples_unread) $(sim_counter 1 samples_unwatched)"; }
check "8452, data-ready on, nobody reading: it ran" unread_run 1 0
check_eq "8452, data-ready on, nobody reading: every sample but the first unread, none unwatched" \
	"$(($(sim_counter 1 samples_generated) - 1)) 0" "$(unread_unwatched)"
check "8452, data-ready on, one full read: it ran" unread_run 1 1
check_eq "8452, data-ready on, one full read: one sample fewer unread" \
	"$(($(sim_counter 1 samples_generated) - 2)) 0" "$(unread_unwatched)"
check "8452, data-ready off: it ran" unread_run 0 0
check_eq "8452, data-ready off: every sample unwatched, none unread" \
	"0 $(sim_counter 1 samples_generated)" "$(unread_unwatched)"
sim_unload
dmesg_clean "no kernel warnings"
bench_end
