// SPDX-License-Identifier: GPL-2.0
/*
 * Register model and signal chain of the simulated MMA845xQ parts.
 * Every rule here is listed with its source in Documentation/chip-model.md.
 */
#include <linux/bits.h>
#include <linux/bug.h>
#include <linux/fixp-arith.h>
#include <linux/irq.h>
#include <linux/kernel.h>
#include <linux/math64.h>
#include <linux/minmax.h>

#include "mma845x_sim.h"
#include "sim_compat.h"

/* Output data rates, CTRL_REG1.DR 0..7, in micro-hertz (exact). */
static const u32 sim_odr_uhz[8] = {
	800000000, 400000000, 200000000, 100000000,
	50000000, 12500000, 6250000, 1562500,
};

/* Oversampling ratio per MODS and DR (facts file table). */
static const u16 sim_osr[4][8] = {
	{ 2, 4, 4, 4, 4, 16, 32, 128 },
	{ 2, 4, 4, 4, 4, 4, 8, 32 },
	{ 2, 4, 8, 16, 32, 128, 256, 1024 },
	{ 2, 2, 2, 2, 2, 2, 4, 16 },
};

/* High-pass cutoff in millihertz per MODS, DR and HP_FILTER_CUTOFF.SEL. */
static const u16 sim_hpf_cutoff_mhz[4][8][4] = {
	{
		{ 16000, 8000, 4000, 2000 }, { 16000, 8000, 4000, 2000 },
		{ 8000, 4000, 2000, 1000 }, { 4000, 2000, 1000, 500 },
		{ 2000, 1000, 500, 250 }, { 2000, 1000, 500, 250 },
		{ 2000, 1000, 500, 250 }, { 2000, 1000, 500, 250 },
	}, {
		{ 16000, 8000, 4000, 2000 }, { 16000, 8000, 4000, 2000 },
		{ 8000, 4000, 2000, 1000 }, { 4000, 2000, 1000, 500 },
		{ 2000, 1000, 500, 250 }, { 500, 250, 125, 63 },
		{ 500, 250, 125, 63 }, { 500, 250, 125, 63 },
	}, {
		{ 16000, 8000, 4000, 2000 }, { 16000, 8000, 4000, 2000 },
		{ 16000, 8000, 4000, 2000 }, { 16000, 8000, 4000, 2000 },
		{ 16000, 8000, 4000, 2000 }, { 16000, 8000, 4000, 2000 },
		{ 16000, 8000, 4000, 2000 }, { 16000, 8000, 4000, 2000 },
	}, {
		{ 16000, 8000, 4000, 2000 }, { 8000, 4000, 2000, 1000 },
		{ 4000, 2000, 1000, 500 }, { 2000, 1000, 500, 250 },
		{ 1000, 500, 250, 125 }, { 250, 125, 63, 31 },
		{ 250, 125, 63, 31 }, { 250, 125, 63, 31 },
	},
};

/*
 * Time step of the FF_MT and transient debounce counters in microseconds per
 * MODS and DR (datasheet table "Relationship with the ODR"): at low rates the
 * counter steps faster than the output data.
 */
static const u32 sim_debounce_step_us[4][8] = {
	{ 1250, 2500, 5000, 10000, 20000, 20000, 20000, 20000 },
	{ 1250, 2500, 5000, 10000, 20000, 80000, 80000, 80000 },
	{ 1250, 2500, 2500, 2500, 2500, 2500, 2500, 2500 },
	{ 1250, 2500, 5000, 10000, 20000, 80000, 160000, 160000 },
};

/*
 * Noise is specified at normal mode, 400 Hz (OSR 4) over a bandwidth of
 * ODR/2 = 200 Hz, so one conversion has sigma = density * sqrt(200 * 4) and
 * an output averaged over OSR conversions has density * sqrt(800 / OSR).
 */
#define SIM_NOISE_REF_BW_X_OSR	800

/* Phase unit of the vibration sinusoid: fixp_sin32_rad() caps it at 2^18. */
#define SIM_VIB_TURN		216000

/*
 * Bits the host may set in each register; 0 = read-only or reserved (writes
 * are acknowledged and dropped). Part-specific bits are masked in
 * sim_write_mask().
 */
static const u8 sim_base_mask[SIM_NUM_REGS] = {
	[SIM_REG_F_SETUP] = 0xff,
	[SIM_REG_TRIG_CFG] = 0x3c,
	[SIM_REG_XYZ_DATA_CFG] = 0x13,
	[SIM_REG_HP_FILTER_CUTOFF] = 0x33,
	[SIM_REG_PL_CFG] = 0xc0,
	[0x12] = 0xff,
	[SIM_REG_PL_BF_ZCOMP] = 0xc7,
	[SIM_REG_P_L_THS] = 0xff,
	[SIM_REG_FF_MT_CFG] = 0xf8,
	[SIM_REG_FF_MT_THS] = 0xff,
	[SIM_REG_FF_MT_COUNT] = 0xff,
	[SIM_REG_TRANSIENT_CFG] = 0x1f,
	[SIM_REG_TRANSIENT_THS] = 0xff,
	[SIM_REG_TRANSIENT_COUNT] = 0xff,
	[0x21] = 0xff,
	[0x23] = 0x7f, [0x24] = 0x7f, [0x25] = 0x7f,
	[0x26] = 0xff, [0x27] = 0xff, [0x28] = 0xff, [0x29] = 0xff,
	[SIM_REG_CTRL1] = 0xff,
	[SIM_REG_CTRL2] = 0xdf,
	[SIM_REG_CTRL3] = 0xfb,
	[SIM_REG_CTRL4] = 0xfd,
	[SIM_REG_CTRL5] = 0xfd,
	[SIM_REG_OFF_X] = 0xff, [0x30] = 0xff, [SIM_REG_OFF_Z] = 0xff,
};

static u8 sim_write_mask(const struct sim_part *part, u8 reg)
{
	u8 mask;

	if (reg >= SIM_NUM_REGS)
		return 0;
	mask = sim_base_mask[reg];
	if (!part->info->has_fifo) {
		switch (reg) {
		case SIM_REG_F_SETUP:
		case SIM_REG_TRIG_CFG:
			return 0;
		case SIM_REG_CTRL3:
			mask &= ~BIT(7);	/* FIFO_GATE */
			break;
		case SIM_REG_CTRL4:
		case SIM_REG_CTRL5:
			mask &= ~SIM_INT_FIFO;
			break;
		}
	}
	if (!part->info->has_hpf_out && reg == SIM_REG_XYZ_DATA_CFG)
		mask &= ~SIM_CFG_HPF_OUT;
	return mask;
}

/* xoshiro256** seeded through splitmix64 */
static u64 sim_splitmix64(u64 *x)
{
	u64 z = (*x += 0x9e3779b97f4a7c15ULL);

	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

static u64 sim_rotl(u64 x, int k)
{
	return (x << k) | (x >> (64 - k));
}

u64 sim_rng_next(struct sim_rng *rng)
{
	u64 *s = rng->s;
	u64 result = sim_rotl(s[1] * 5, 7) * 9;
	u64 t = s[1] << 17;

	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = sim_rotl(s[3], 45);
	return result;
}

void sim_set_seed(struct sim_part *part, u64 seed)
{
	/* Each part gets its own streams so two parts never share noise. */
	u64 x = seed + (u64)part->index * 0xd1b54a32d192ed03ULL;
	int i;

	part->seed = seed;
	for (i = 0; i < 4; i++)
		part->noise_rng.s[i] = sim_splitmix64(&x);
	for (i = 0; i < 4; i++)
		part->fault_rng.s[i] = sim_splitmix64(&x);
}

/*
 * Standard normal deviate scaled by 2^32: the sum of twelve uniform 32-bit
 * values has variance 12 * 2^64 / 12, i.e. a standard deviation of 2^32.
 */
static s64 sim_gauss_q32(struct sim_rng *rng)
{
	u64 sum = 0;
	int i;

	for (i = 0; i < 6; i++) {
		u64 r = sim_rng_next(rng);

		sum += (r >> 32) + (r & 0xffffffffULL);
	}
	return (s64)(sum - (6ULL << 32));
}

bool sim_powered(struct sim_part *part)
{
	return part->supply_on[0] && part->supply_on[1];
}

static void sim_load_defaults(struct sim_part *part)
{
	memset(part->regs, 0, sizeof(part->regs));
	part->regs[SIM_REG_WHO_AM_I] = part->info->who_am_i;
	part->regs[SIM_REG_PL_CFG] = 0x80;
	part->regs[SIM_REG_PL_BF_ZCOMP] = 0x44;
	part->regs[SIM_REG_P_L_THS] = 0x84;
}

static void sim_fifo_clear(struct sim_part *part)
{
	part->fifo_head = 0;
	part->fifo_count = 0;
	part->fifo_ovf = false;
	part->src_fifo = false;
}

/* Called with the lock held: the state a supply cut or RST leaves behind. */
void sim_power_on_reset(struct sim_part *part)
{
	sim_load_defaults(part);
	part->ptr = 0;
	memset(part->out, 0, sizeof(part->out));
	memset(part->latch, 0, sizeof(part->latch));
	part->status = 0;
	sim_fifo_clear(part);
	part->ff_mt_debounce = 0;
	part->trans_debounce = 0;
	part->hpf_primed = false;
	sim_clear_pin_state(part);
}

void sim_part_init_state(struct sim_part *part, u64 seed)
{
	int i;

	raw_spin_lock_init(&part->lock);
	part->grav_ug[2] = 1000000;
	part->noise_ug_rthz[0] = 126;
	part->noise_ug_rthz[1] = 99;
	part->fail_errno = ENXIO;
	part->supply_on[0] = true;
	part->supply_on[1] = true;
	for (i = 0; i < SIM_PINS; i++) {
		part->pins[i].part = part;
		part->pins[i].index = i;
		part->pins[i].wired = part->int_pins & BIT(i);
	}
	sim_set_seed(part, seed);
	sim_power_on_reset(part);
}

static unsigned int sim_dr(const struct sim_part *part)
{
	return (part->regs[SIM_REG_CTRL1] & SIM_CTRL1_DR_MASK) >>
	       SIM_CTRL1_DR_SHIFT;
}

static unsigned int sim_mods(const struct sim_part *part)
{
	return part->regs[SIM_REG_CTRL2] & SIM_CTRL2_MODS_MASK;
}

/* FS = 11 is reserved; the model reads it as 8 g. */
static unsigned int sim_fs(const struct sim_part *part)
{
	return min_t(unsigned int,
		     part->regs[SIM_REG_XYZ_DATA_CFG] & SIM_CFG_FS_MASK, 2);
}

static u64 sim_period_ns(const struct sim_part *part)
{
	return div_u64(1000000000000000ULL, sim_odr_uhz[sim_dr(part)]);
}

s64 sim_truth_offset_ng(struct sim_part *part, unsigned int axis)
{
	s8 off = part->regs[SIM_REG_OFF_X + axis];

	return (s64)part->bias_ug[axis] * 1000 + off * SIM_OFF_LSB_NG;
}

static s64 sim_div_round(s64 x, s32 d)
{
	if (x >= 0)
		return div_s64(x + d / 2, d);
	return -div_s64(-x + d / 2, d);
}

/* ng -> output counts of the current range, rounded and saturated */
static s32 sim_quantize(const struct sim_part *part, s64 ng)
{
	unsigned int bits = part->info->data_bits;
	unsigned int fs = sim_fs(part);
	s64 cpg = 1LL << (bits - 2 - fs);
	s64 counts = sim_div_round(ng * cpg, SIM_NG_PER_G);
	s64 hi = (1LL << (bits - 1)) - 1, lo = -(1LL << (bits - 1));

	/* LNOISE limits the measurable range to 4 g, also when FS says 8 g. */
	if ((part->regs[SIM_REG_CTRL1] & SIM_CTRL1_LNOISE) && fs == 2) {
		hi = 4 * cpg - 1;
		lo = -4 * cpg;
	}
	return clamp(counts, lo, hi);
}

static s16 sim_left_justify(const struct sim_part *part, s32 counts)
{
	return (s16)((u16)counts << (16 - part->info->data_bits));
}

/* Debounce steps per output sample, at least one. */
static unsigned int sim_debounce_steps(const struct sim_part *part)
{
	u64 step_ns = (u64)sim_debounce_step_us[sim_mods(part)][sim_dr(part)] *
		      1000;

	return max_t(u64, div64_u64(sim_period_ns(part), step_ns), 1);
}

static void sim_update_debounce(const struct sim_part *part,
				unsigned int *count, bool cond, bool clear)
{
	unsigned int steps = sim_debounce_steps(part);

	if (cond)
		*count = min(*count + steps, 255U);
	else if (clear)
		*count = 0;
	else
		*count -= min(*count, steps);
}

static void sim_eval_ff_mt(struct sim_part *part, const s64 *ng)
{
	u8 cfg = part->regs[SIM_REG_FF_MT_CFG];
	u8 ths_reg = part->regs[SIM_REG_FF_MT_THS];
	s64 ths_ng = (s64)(ths_reg & SIM_THS_MASK) * SIM_THS_STEP_UG * 1000;
	unsigned int en = (cfg >> SIM_FF_MT_EN_SHIFT) & 7, axis;
	bool motion = cfg & SIM_FF_MT_OAE, cond;
	u8 src = 0;

	if (!en)
		return;
	cond = !motion;
	for (axis = 0; axis < SIM_AXES; axis++) {
		bool above;

		if (!(en & BIT(axis)))
			continue;
		above = abs(ng[axis]) > ths_ng;
		if (motion && above) {
			cond = true;
			src |= BIT(2 * axis + 1);
			if (ng[axis] < 0)
				src |= BIT(2 * axis);
		}
		if (!motion && above)
			cond = false;
	}
	sim_update_debounce(part, &part->ff_mt_debounce, cond,
			    ths_reg & SIM_THS_DBCNTM);
	if (cond && part->ff_mt_debounce >= part->regs[SIM_REG_FF_MT_COUNT])
		part->regs[SIM_REG_FF_MT_SRC] |= SIM_SRC_EA_FF_MT | src;
	else if (!(cfg & SIM_FF_MT_ELE))
		part->regs[SIM_REG_FF_MT_SRC] = 0;
}

static void sim_eval_transient(struct sim_part *part, const s64 *ng)
{
	u8 cfg = part->regs[SIM_REG_TRANSIENT_CFG];
	u8 ths_reg = part->regs[SIM_REG_TRANSIENT_THS];
	s64 ths_ng = (s64)(ths_reg & SIM_THS_MASK) * SIM_THS_STEP_UG * 1000;
	unsigned int en = (cfg >> SIM_TRANS_EN_SHIFT) & 7, axis;
	bool cond = false;
	u8 src = 0;

	if (!en)
		return;
	for (axis = 0; axis < SIM_AXES; axis++) {
		if (!(en & BIT(axis)) || abs(ng[axis]) <= ths_ng)
			continue;
		cond = true;
		src |= BIT(2 * axis + 1);
		if (ng[axis] < 0)
			src |= BIT(2 * axis);
	}
	sim_update_debounce(part, &part->trans_debounce, cond,
			    ths_reg & SIM_THS_DBCNTM);
	if (cond && part->trans_debounce >= part->regs[SIM_REG_TRANSIENT_COUNT])
		part->regs[SIM_REG_TRANSIENT_SRC] |= SIM_SRC_EA_TRANS | src;
	else if (!(cfg & SIM_TRANS_ELE))
		part->regs[SIM_REG_TRANSIENT_SRC] = 0;
}

static void sim_fifo_push(struct sim_part *part)
{
	unsigned int mode = part->regs[SIM_REG_F_SETUP] >> SIM_F_MODE_SHIFT;
	unsigned int wmrk = part->regs[SIM_REG_F_SETUP] & SIM_F_WMRK_MASK;
	unsigned int slot;

	if (part->fifo_count < SIM_FIFO_DEPTH) {
		slot = (part->fifo_head + part->fifo_count) % SIM_FIFO_DEPTH;
		part->fifo_count++;
		memcpy(part->fifo[slot], part->out, sizeof(part->out));
	} else if (mode == SIM_F_MODE_FILL) {
		part->fifo_ovf = true;
	} else {
		/* circular, and trigger mode modelled as circular */
		memcpy(part->fifo[part->fifo_head], part->out, sizeof(part->out));
		part->fifo_head = (part->fifo_head + 1) % SIM_FIFO_DEPTH;
		part->fifo_ovf = true;
		part->counters[SIM_CNT_SAMPLES_OVERWRITTEN]++;
	}
	if (part->fifo_ovf || (wmrk && part->fifo_count >= wmrk))
		part->src_fifo = true;
}

static void sim_vibration(struct sim_part *part, s64 *vib_ng)
{
	u32 odr = sim_odr_uhz[sim_dr(part)];
	u64 f_uhz = (u64)part->vib_freq_mhz * 1000;
	s64 amp = part->vib_amp_ug;
	s64 sine = 0;
	int axis;

	if (f_uhz) {
		u32 phase = div_u64(part->vib_phase_num, odr);

		sine = (amp * fixp_sin32_rad(phase, SIM_VIB_TURN)) >> 31;
		part->vib_phase_num += f_uhz * SIM_VIB_TURN;
		part->vib_phase_num %= (u64)odr * SIM_VIB_TURN;
	}
	for (axis = 0; axis < SIM_AXES; axis++) {
		u64 r = sim_rng_next(&part->noise_rng) >> 32;
		s64 jolt = (s64)((r * (u64)(2 * amp + 1)) >> 32) - amp;

		vib_ng[axis] = (sine + jolt) * 1000;
	}
}

/* One conversion result at the programmed ODR; called with the lock held. */
static void sim_make_sample(struct sim_part *part)
{
	static const u8 cross_idx[SIM_AXES][2] = { {0, 1}, {2, 3}, {4, 5} };
	static const u8 other_axis[SIM_AXES][2] = { {1, 2}, {0, 2}, {0, 1} };
	unsigned int dr = sim_dr(part), mods = sim_mods(part), axis, i;
	bool lnoise = part->regs[SIM_REG_CTRL1] & SIM_CTRL1_LNOISE;
	u8 sel = part->regs[SIM_REG_HP_FILTER_CUTOFF] & SIM_HPF_SEL_MASK;
	bool hpf_out = part->info->has_hpf_out &&
		       (part->regs[SIM_REG_XYZ_DATA_CFG] & SIM_CFG_HPF_OUT);
	u64 sigma_ng = (u64)part->noise_ug_rthz[lnoise] *
		       int_sqrt(SIM_NOISE_REF_BW_X_OSR * 1000000UL /
				sim_osr[mods][dr]);
	u64 odr = sim_odr_uhz[dr];
	u64 twopi_fc = div_u64((u64)sim_hpf_cutoff_mhz[mods][dr][sel] *
			       6283185ULL, 1000);
	s64 alpha_q24 = div64_u64(odr << 24, odr + twopi_fc);
	s64 lp[SIM_AXES], hp[SIM_AXES], vib[SIM_AXES] = { 0 };
	bool vibrating = part->vib_amp_ug != 0;

	for (axis = 0; axis < SIM_AXES; axis++) {
		s64 acc = (s64)part->grav_ug[axis] *
			  (1000000 + part->gain_ppm[axis]);
		s64 noise;

		for (i = 0; i < 2; i++)
			acc += (s64)part->cross_ppm[cross_idx[axis][i]] *
			       part->grav_ug[other_axis[axis][i]];
		noise = (sim_gauss_q32(&part->noise_rng) * (s64)sigma_ng) >> 32;
		lp[axis] = div_s64(acc, 1000) + noise +
			   sim_truth_offset_ng(part, axis);
	}
	if (vibrating) {
		sim_vibration(part, vib);
		for (axis = 0; axis < SIM_AXES; axis++)
			lp[axis] += vib[axis];
	}

	for (axis = 0; axis < SIM_AXES; axis++) {
		if (!part->hpf_primed) {
			part->hpf_prev_in[axis] = lp[axis];
			part->hpf_out[axis] = 0;
		} else {
			s64 d = part->hpf_out[axis] + lp[axis] -
				part->hpf_prev_in[axis];

			part->hpf_out[axis] = (alpha_q24 * d) >> 24;
			part->hpf_prev_in[axis] = lp[axis];
		}
		hp[axis] = part->hpf_out[axis];
	}
	part->hpf_primed = true;

	/*
	 * Without the FIFO the data registers hold one sample. With the
	 * data-ready interrupt on, a host that had not read all three axes of
	 * the last one has lost it; with it off, nobody asked for the sample.
	 */
	if (!sim_fifo_on(part) && !(part->regs[SIM_REG_CTRL4] & SIM_INT_DRDY))
		part->counters[SIM_CNT_SAMPLES_UNWATCHED]++;
	else if (!sim_fifo_on(part) && (part->status & 0x07))
		part->counters[SIM_CNT_SAMPLES_UNREAD]++;
	for (axis = 0; axis < SIM_AXES; axis++) {
		s32 counts = sim_quantize(part, hpf_out ? hp[axis] : lp[axis]);

		part->out[axis] = sim_left_justify(part, counts);
		if (part->status & BIT(axis))
			part->status |= BIT(axis + 4);
		part->status |= BIT(axis);
	}
	if (part->status & 0x70)
		part->status |= SIM_STATUS_ZYXOW;
	part->status |= SIM_STATUS_ZYXDR;

	/* the embedded functions see up to 8 g in any range, 4 g with LNOISE */
	for (axis = 0; axis < SIM_AXES; axis++) {
		s64 lim = (lnoise ? 4 : 8) * SIM_NG_PER_G;

		lp[axis] = clamp(lp[axis], -lim, lim);
		hp[axis] = clamp(hp[axis], -lim, lim);
	}
	sim_eval_ff_mt(part, lp);
	sim_eval_transient(part,
			   part->regs[SIM_REG_TRANSIENT_CFG] & SIM_TRANS_HPF_BYP ?
			   lp : hp);
	if (sim_fifo_on(part))
		sim_fifo_push(part);
	part->sample_index++;
	part->counters[SIM_CNT_SAMPLES_GENERATED]++;
}

/* Draining below the watermark also ends the FIFO interrupt, unless F_OVF. */
static void sim_fifo_pop(struct sim_part *part)
{
	unsigned int wmrk = part->regs[SIM_REG_F_SETUP] & SIM_F_WMRK_MASK;

	part->fifo_head = (part->fifo_head + 1) % SIM_FIFO_DEPTH;
	part->fifo_count--;
	if (!part->fifo_ovf && (!wmrk || part->fifo_count < wmrk))
		part->src_fifo = false;
}

static u8 sim_f_status(const struct sim_part *part)
{
	unsigned int wmrk = part->regs[SIM_REG_F_SETUP] & SIM_F_WMRK_MASK;
	u8 v = part->fifo_count;

	if (part->fifo_ovf)
		v |= SIM_F_STATUS_OVF;
	if (wmrk && part->fifo_count >= wmrk)
		v |= SIM_F_STATUS_WMRK;
	return v;
}

static u8 sim_int_source(const struct sim_part *part)
{
	u8 src = 0;

	if (part->status & SIM_STATUS_ZYXDR)
		src |= SIM_INT_DRDY;
	if (part->src_fifo)
		src |= SIM_INT_FIFO;
	if (part->regs[SIM_REG_FF_MT_SRC] & SIM_SRC_EA_FF_MT)
		src |= SIM_INT_FF_MT;
	if (part->regs[SIM_REG_TRANSIENT_SRC] & SIM_SRC_EA_TRANS)
		src |= SIM_INT_TRANS;
	return src & part->regs[SIM_REG_CTRL4];
}

static s16 sim_data_word(const struct sim_part *part, unsigned int axis)
{
	if (!sim_fifo_on(part))
		return part->out[axis];
	/* An empty FIFO reads as zero. */
	return part->fifo_count ? part->fifo[part->fifo_head][axis] : 0;
}

u8 sim_peek_reg(struct sim_part *part, u8 reg)
{
	unsigned int axis;

	switch (reg) {
	case SIM_REG_STATUS:
		return sim_fifo_on(part) ? sim_f_status(part) : part->status;
	case SIM_REG_OUT_X_MSB ... SIM_REG_OUT_Z_LSB:
		axis = (reg - SIM_REG_OUT_X_MSB) / 2;
		if ((reg - SIM_REG_OUT_X_MSB) & 1)
			return (u16)sim_data_word(part, axis) & 0xff;
		return (u16)sim_data_word(part, axis) >> 8;
	case SIM_REG_SYSMOD:
		return sim_active(part) ? 1 : 0;
	case SIM_REG_INT_SOURCE:
		return sim_int_source(part);
	default:
		return reg < SIM_NUM_REGS ? part->regs[reg] : 0;
	}
}

/* A host read of one register, with the part's read side effects. */
u8 sim_read_reg(struct sim_part *part, u8 reg)
{
	bool fread = part->regs[SIM_REG_CTRL1] & SIM_CTRL1_F_READ;
	unsigned int axis;
	u8 v;

	switch (reg) {
	case SIM_REG_STATUS:
		v = sim_peek_reg(part, reg);
		if (sim_fifo_on(part)) {
			part->fifo_ovf = false;
			part->src_fifo = false;
		}
		return v;
	case SIM_REG_OUT_X_MSB ... SIM_REG_OUT_Z_LSB:
		axis = (reg - SIM_REG_OUT_X_MSB) / 2;
		if (!((reg - SIM_REG_OUT_X_MSB) & 1)) {
			/* MSB read latches the sample for the LSB that follows */
			part->latch[axis] = sim_data_word(part, axis);
			part->status &= ~(BIT(axis) | BIT(axis + 4));
			if (!(part->status & 0x07))
				part->status &= ~SIM_STATUS_ZYXDR;
			if (!(part->status & 0x70))
				part->status &= ~SIM_STATUS_ZYXOW;
			v = (u16)part->latch[axis] >> 8;
		} else {
			v = (u16)part->latch[axis] & 0xff;
		}
		if (sim_fifo_on(part) && part->fifo_count &&
		    (reg == SIM_REG_OUT_Z_LSB ||
		     (reg == SIM_REG_OUT_Z_MSB && fread)))
			sim_fifo_pop(part);
		return v;
	case SIM_REG_FF_MT_SRC:
	case SIM_REG_TRANSIENT_SRC:
		v = part->regs[reg];
		part->regs[reg] = 0;
		return v;
	default:
		return sim_peek_reg(part, reg);
	}
}

/*
 * Auto-increment after a read of @reg: F_READ skips the LSB registers, and
 * the address wraps from the last data register back to STATUS (FIFO off)
 * or to OUT_X_MSB (FIFO on), so a burst drains the FIFO sample by sample.
 */
u8 sim_next_read_addr(struct sim_part *part, u8 reg)
{
	bool fread = part->regs[SIM_REG_CTRL1] & SIM_CTRL1_F_READ;
	u8 wrap = sim_fifo_on(part) ? SIM_REG_OUT_X_MSB : SIM_REG_STATUS;

	switch (reg) {
	case SIM_REG_OUT_X_MSB:
	case SIM_REG_OUT_Y_MSB:
		return fread ? reg + 2 : reg + 1;
	case SIM_REG_OUT_Z_MSB:
		return fread ? wrap : reg + 1;
	case SIM_REG_OUT_Z_LSB:
		return wrap;
	case SIM_REG_OFF_Z:
		return SIM_REG_WHO_AM_I;
	default:
		return reg + 1;
	}
}

static void sim_activate(struct sim_part *part)
{
	part->sample_index = 0;
	part->vib_phase_num = 0;
	part->hpf_primed = false;
	part->ff_mt_debounce = 0;
	part->trans_debounce = 0;
	hrtimer_start(&part->timer, ns_to_ktime(sim_period_ns(part)),
		      HRTIMER_MODE_REL);
}

static void sim_open_write_window(struct sim_write_window *w, unsigned int reg)
{
	if (w->armed && reg == w->reg) {
		w->armed = false;
		w->until = ktime_add_ms(ktime_get(), w->ms);
	}
}

static void sim_software_reset(struct sim_part *part)
{
	sim_power_on_reset(part);
	/* writable at run time, so bounded here as well as at load */
	part->deaf_until = ktime_add_us(ktime_get(),
					min_t(u32, READ_ONCE(sim_reset_busy_us),
					      10 * USEC_PER_SEC));
	part->counters[SIM_CNT_RESETS]++;
}

/*
 * A host write of one register. Returns -ENXIO when the write started a
 * software reset: the part does not acknowledge that byte.
 */
int sim_write_reg(struct sim_part *part, u8 reg, u8 val)
{
	u8 mask = sim_write_mask(part, reg);
	bool active = sim_active(part);
	u8 old, old_mode, new_mode;

	if (reg < SIM_NUM_REGS)
		part->reg_writes[reg]++;
	sim_open_write_window(&part->fail_window, reg);
	sim_open_write_window(&part->stall_window, reg);
	if (!mask)
		return 0;
	old = part->regs[reg];

	switch (reg) {
	case SIM_REG_CTRL1:
		/*
		 * Only the ACTIVE bit may change outside standby. A write that
		 * clears ACTIVE is the standby transition itself and is taken
		 * whole, so the common "write 0 to stop" idiom stays legal.
		 */
		if (active && (val & SIM_CTRL1_ACTIVE)) {
			if ((val ^ old) & ~SIM_CTRL1_ACTIVE)
				part->counters[SIM_CNT_ACTIVE_WRITE_VIOLATIONS]++;
			val = old;
		}
		part->regs[reg] = val;
		if (!active && (val & SIM_CTRL1_ACTIVE))
			sim_activate(part);
		return 0;
	case SIM_REG_CTRL2:
		if (val & SIM_CTRL2_RST) {
			sim_software_reset(part);
			return -ENXIO;
		}
		break;
	case SIM_REG_F_SETUP:
		old_mode = old >> SIM_F_MODE_SHIFT;
		new_mode = val >> SIM_F_MODE_SHIFT;
		/* the FIFO may be switched on or off while active */
		if (active && old_mode && new_mode) {
			part->counters[SIM_CNT_ACTIVE_WRITE_VIOLATIONS]++;
			return 0;
		}
		if (old_mode != new_mode)
			sim_fifo_clear(part);
		part->regs[reg] = val;
		return 0;
	}
	if (active) {
		part->counters[SIM_CNT_ACTIVE_WRITE_VIOLATIONS]++;
		return 0;
	}
	part->regs[reg] = val & mask;
	return 0;
}

static enum hrtimer_restart sim_timer_fn(struct hrtimer *timer)
{
	struct sim_part *part = container_of(timer, struct sim_part, timer);
	enum hrtimer_restart ret = HRTIMER_RESTART;
	unsigned long flags;
	u64 n;

	raw_spin_lock_irqsave(&part->lock, flags);
	if (hrtimer_is_queued(timer)) {
		/* re-armed by a standby/active cycle while we waited */
		ret = HRTIMER_NORESTART;
	} else if (part->dying || !sim_active(part) || !sim_powered(part)) {
		ret = HRTIMER_NORESTART;
	} else {
		n = hrtimer_forward_now(timer, ns_to_ktime(sim_period_ns(part)));
		/*
		 * A guest stalled for long loses samples, as a timebase slip.
		 * They are counted, so a test can tell a slow host from a
		 * wrong data rate.
		 */
		if (n > 2 * SIM_FIFO_DEPTH) {
			part->counters[SIM_CNT_SAMPLES_SLIPPED] +=
				n - 2 * SIM_FIFO_DEPTH;
			n = 2 * SIM_FIFO_DEPTH;
		}
		while (n--)
			sim_make_sample(part);
		sim_update_lines(part);
	}
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return ret;
}

void sim_timer_init(struct sim_part *part)
{
	hrtimer_setup(&part->timer, sim_timer_fn, CLOCK_MONOTONIC, HRTIMER_MODE_REL);
}

void sim_timer_stop_sync(struct sim_part *part)
{
	unsigned long flags;

	raw_spin_lock_irqsave(&part->lock, flags);
	part->dying = true;
	raw_spin_unlock_irqrestore(&part->lock, flags);
	hrtimer_cancel(&part->timer);
}
