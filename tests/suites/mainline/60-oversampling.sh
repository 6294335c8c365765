# in_accel_oversampling_ratio: mainline writes the mode into CTRL_REG2 bits [4:3]
# (SMODS, the sleep-mode oversampling) instead of [1:0] (MODS), so the active-mode
# oversampling never changes. This asserts what the part does with that write.
. /bench/tests/lib/bench.sh
. /bench/tests/lib/accel.sh
plan 6

samples=32
part=8451
mainline_attach "$part" || { sim_unload; exit 1; }
sim_set 0 orientation +Z
before=$(sim_reg 0 0x2b)
check_eq "CTRL_REG2 after probe: MODS normal, SMODS normal" 0 $((before & 0x1b))
# At 50 Hz the ratios are 4 (normal, low-noise low-power), 32 (high resolution), 2 (low power).
check "mainline accepts oversampling ratio 32 (high resolution at 50 Hz)" dev_write in_accel_oversampling_ratio 32
after=$(sim_reg 0 0x2b)
log "mainline wrote CTRL_REG2 = $(printf 0x%02x "$after"); mainline now reports in_accel_oversampling_ratio $(dev_read in_accel_oversampling_ratio)"
log "mainline bug: the mode lands in SMODS [4:3]; the part keeps oversampling by 4 while active"
check_eq "the part's MODS [1:0] stays 00 (normal): active oversampling unchanged" 0 $((after & 3))
check_eq "the part's SMODS [4:3] became 10 (high resolution, sleep mode only)" 2 $(((after >> 3) & 3))

# The noise on the output tells which oversampling the part really runs: normal mode
# (OSR 4) has sigma, high resolution (OSR 32) would have sigma x 0.35. The spread of a
# standard deviation of N samples is sigma / sqrt(2 (N - 1)), 13 % here; 0.6..1.4 is a
# 3-sigma band that excludes 0.35.
sigma4=$(sim_sigma_counts 0 "$part" 2 4)
sigma32=$(sim_sigma_counts 0 "$part" 2 32)
read -r _ <"$MAINLINE_DEV/in_accel_x_raw"
stats=$(attr_stats "$MAINLINE_DEV/in_accel_x_raw" "$samples")
sd=${stats#* }
log "X noise: $sd counts rms; model: $sigma4 at OSR 4, $sigma32 at OSR 32"
check_range "X noise matches OSR 4 (normal mode), not 32" \
	"$(calc %.3f 's * 0.6' s="$sigma4")" "$(calc %.3f 's * 1.4' s="$sigma4")" "$sd"
mainline_detach
dmesg_clean "no kernel warnings"
bench_end
