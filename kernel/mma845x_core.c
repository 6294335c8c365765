// SPDX-License-Identifier: GPL-2.0
/*
 * NXP MMA8451Q/MMA8452Q/MMA8453Q 3-axis accelerometer: bus-independent core.
 *
 * The part accepts configuration only in standby, loses every register on a
 * power cut, and has no way to report that it did. The driver therefore keeps
 * the whole configuration in the regmap cache, changes it only through one
 * standby/write/restore helper, and replays the cache after every power-up or
 * bus fault.
 */

#include <linux/bitfield.h>
#include <linux/bits.h>
#include <linux/delay.h>
#include <linux/device.h>
#include <linux/interrupt.h>
#include <linux/irq.h>
#include <linux/kernel.h>
#include <linux/module.h>
#include <linux/mutex.h>
#include <linux/pm.h>
#include <linux/pm_runtime.h>
#include <linux/property.h>
#include <linux/regmap.h>
#include <linux/regulator/consumer.h>
#include <linux/string.h>
#include <linux/units.h>
#include <linux/workqueue.h>

#include <linux/iio/buffer.h>
#include <linux/iio/events.h>
#include <linux/iio/iio.h>
#include <linux/iio/sysfs.h>
#include <linux/iio/trigger.h>
#include <linux/iio/trigger_consumer.h>
#include <linux/iio/triggered_buffer.h>

#include "mma845x.h"
#include "mma845x_compat.h"

#define MMA845X_STATUS			0x00
#define MMA845X_STATUS_ZYXOW		BIT(7)
#define MMA845X_STATUS_ZYXDR		BIT(3)
#define MMA845X_F_STATUS_OVF		BIT(7)
#define MMA845X_F_STATUS_CNT		GENMASK(5, 0)
#define MMA845X_OUT_X_MSB		0x01
#define MMA845X_OUT_Z_LSB		0x06
#define MMA845X_F_SETUP			0x09
#define MMA845X_F_SETUP_MODE		GENMASK(7, 6)
#define MMA845X_F_SETUP_MODE_CIRCULAR	1
#define MMA845X_F_SETUP_WMRK		GENMASK(5, 0)
#define MMA845X_TRIG_CFG		0x0a
#define MMA845X_SYSMOD			0x0b
#define MMA845X_SYSMOD_MODE		GENMASK(1, 0)
#define MMA845X_SYSMOD_STANDBY		0
#define MMA845X_INT_SOURCE		0x0c
#define MMA845X_WHO_AM_I		0x0d
#define MMA845X_XYZ_DATA_CFG		0x0e
#define MMA845X_XYZ_DATA_CFG_HPF_OUT	BIT(4)
#define MMA845X_XYZ_DATA_CFG_FS		GENMASK(1, 0)
#define MMA845X_HP_FILTER_CUTOFF	0x0f
#define MMA845X_HP_FILTER_SEL		GENMASK(1, 0)
#define MMA845X_PL_STATUS		0x10
#define MMA845X_PL_CFG			0x11
#define MMA845X_P_L_THS_REG		0x14
#define MMA845X_FF_MT_CFG		0x15
#define MMA845X_FF_MT_CFG_ELE		BIT(7)
#define MMA845X_FF_MT_CFG_OAE		BIT(6)
#define MMA845X_FF_MT_CFG_AXES		GENMASK(5, 3)
#define MMA845X_FF_MT_SRC		0x16
#define MMA845X_FF_MT_SRC_EA		BIT(7)
#define MMA845X_FF_MT_THS		0x17
#define MMA845X_FF_MT_COUNT		0x18
#define MMA845X_TRANSIENT_CFG		0x1d
#define MMA845X_TRANSIENT_CFG_ELE	BIT(4)
#define MMA845X_TRANSIENT_CFG_AXES	GENMASK(3, 1)
#define MMA845X_TRANSIENT_CFG_HPF_BYP	BIT(0)
#define MMA845X_TRANSIENT_SRC		0x1e
#define MMA845X_TRANSIENT_SRC_EA	BIT(6)
#define MMA845X_TRANSIENT_THS		0x1f
#define MMA845X_TRANSIENT_COUNT		0x20
#define MMA845X_PULSE_CFG		0x21
#define MMA845X_PULSE_SRC		0x22
#define MMA845X_PULSE_THSX		0x23
#define MMA845X_ASLP_COUNT		0x29
#define MMA845X_CTRL_REG1		0x2a
#define MMA845X_CTRL_REG1_DR		GENMASK(5, 3)
#define MMA845X_CTRL_REG1_LNOISE	BIT(2)
#define MMA845X_CTRL_REG1_ACTIVE	BIT(0)
#define MMA845X_CTRL_REG2		0x2b
#define MMA845X_CTRL_REG2_RST		BIT(6)
#define MMA845X_CTRL_REG2_MODS		GENMASK(1, 0)
#define MMA845X_CTRL_REG3		0x2c
#define MMA845X_CTRL_REG3_IPOL		BIT(1)
#define MMA845X_CTRL_REG3_PP_OD		BIT(0)
#define MMA845X_CTRL_REG4		0x2d
#define MMA845X_CTRL_REG5		0x2e
#define MMA845X_OFF_X			0x2f
#define MMA845X_OFF_Z			0x31
#define MMA845X_MAX_REG			MMA845X_OFF_Z

/* Interrupt source bits, shared by INT_SOURCE, CTRL_REG4 and CTRL_REG5. */
#define MMA845X_INT_FIFO		BIT(6)
#define MMA845X_INT_TRANS		BIT(5)
#define MMA845X_INT_FF_MT		BIT(2)
#define MMA845X_INT_DRDY		BIT(0)
/* Every source CTRL_REG5 routes: bit 1 is reserved, and FIFO only on the 8451Q. */
#define MMA845X_INT_ROUTES		(GENMASK(7, 2) | MMA845X_INT_DRDY)

#define MMA845X_FS_8G			2
#define MMA845X_FIFO_DEPTH		32
#define MMA845X_SAMPLE_BYTES		6
#define MMA845X_THS_MAX			0x7f
#define MMA845X_COUNT_MAX		0xff
#define MMA845X_DEFAULT_DR		3	/* 100 Hz */
#define MMA845X_AUTOSUSPEND_MS		2000
#define MMA845X_RESET_POLLS		20
#define MMA845X_BOOT_US			1000
/*
 * A running capture whose interrupts stay away for this many of their
 * intervals (plus the slack, for a busy host) gets its part checked.
 */
#define MMA845X_STALL_INTERVALS		4
#define MMA845X_STALL_SLACK_MS		250
/* After a supply fault, how often and how long to try to reach the part. */
#define MMA845X_SUPPLY_RETRY_MS		100
#define MMA845X_SUPPLY_RETRIES		20
/* Rounds of an edge interrupt's handler before it leaves a source to the next edge. */
#define MMA845X_EDGE_ROUNDS		8

enum mma845x_mods {
	MMA845X_MODS_NORMAL,
	MMA845X_MODS_LOW_NOISE_LOW_POWER,
	MMA845X_MODS_HIGH_RESOLUTION,
	MMA845X_MODS_LOW_POWER,
};

/* Bits of mma845x_data.events_on. */
enum mma845x_event {
	MMA845X_EV_TRANSIENT_X,
	MMA845X_EV_TRANSIENT_Y,
	MMA845X_EV_TRANSIENT_Z,
	MMA845X_EV_MOTION_X,
	MMA845X_EV_MOTION_Y,
	MMA845X_EV_MOTION_Z,
	MMA845X_EV_FREEFALL,
};

#define MMA845X_EV_TRANSIENT_ALL	GENMASK(MMA845X_EV_TRANSIENT_Z, MMA845X_EV_TRANSIENT_X)
#define MMA845X_EV_MOTION_ALL		GENMASK(MMA845X_EV_MOTION_Z, MMA845X_EV_MOTION_X)

/* Output data rates, indexed by CTRL_REG1 DR, as integer Hz + micro Hz. */
static const int mma845x_odr[8][2] = {
	{ 800, 0 }, { 400, 0 }, { 200, 0 }, { 100, 0 },
	{ 50, 0 }, { 12, 500000 }, { 6, 250000 }, { 1, 562500 },
};

static const unsigned int mma845x_odr_period_us[8] = {
	1250, 2500, 5000, 10000, 20000, 80000, 160000, 640000,
};

/* Oversampling ratio by MODS and DR (datasheet, active-mode oversampling table). */
static const unsigned int mma845x_os_ratio[4][8] = {
	[MMA845X_MODS_NORMAL] = { 2, 4, 4, 4, 4, 16, 32, 128 },
	[MMA845X_MODS_LOW_NOISE_LOW_POWER] = { 2, 4, 4, 4, 4, 4, 8, 32 },
	[MMA845X_MODS_HIGH_RESOLUTION] = { 2, 4, 8, 16, 32, 128, 256, 1024 },
	[MMA845X_MODS_LOW_POWER] = { 2, 2, 2, 2, 2, 2, 4, 16 },
};

/* High-pass cut-off in micro Hz by MODS, DR and HP_FILTER_CUTOFF SEL. */
static const unsigned int mma845x_hpf_uhz[4][8][4] = {
	[MMA845X_MODS_NORMAL] = {
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 8000000, 4000000, 2000000, 1000000 },
		{ 4000000, 2000000, 1000000, 500000 },
		{ 2000000, 1000000, 500000, 250000 },
		{ 2000000, 1000000, 500000, 250000 },
		{ 2000000, 1000000, 500000, 250000 },
		{ 2000000, 1000000, 500000, 250000 },
	},
	[MMA845X_MODS_LOW_NOISE_LOW_POWER] = {
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 8000000, 4000000, 2000000, 1000000 },
		{ 4000000, 2000000, 1000000, 500000 },
		{ 2000000, 1000000, 500000, 250000 },
		{ 500000, 250000, 125000, 63000 },
		{ 500000, 250000, 125000, 63000 },
		{ 500000, 250000, 125000, 63000 },
	},
	[MMA845X_MODS_HIGH_RESOLUTION] = {
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 16000000, 8000000, 4000000, 2000000 },
	},
	[MMA845X_MODS_LOW_POWER] = {
		{ 16000000, 8000000, 4000000, 2000000 },
		{ 8000000, 4000000, 2000000, 1000000 },
		{ 4000000, 2000000, 1000000, 500000 },
		{ 2000000, 1000000, 500000, 250000 },
		{ 1000000, 500000, 250000, 125000 },
		{ 250000, 125000, 63000, 31000 },
		{ 250000, 125000, 63000, 31000 },
		{ 250000, 125000, 63000, 31000 },
	},
};

/* Debounce counter step of the transient and freefall/motion blocks, by MODS and DR. */
static const unsigned int mma845x_debounce_step_us[4][8] = {
	[MMA845X_MODS_NORMAL] = { 1250, 2500, 5000, 10000, 20000, 20000, 20000, 20000 },
	[MMA845X_MODS_LOW_NOISE_LOW_POWER] = {
		1250, 2500, 5000, 10000, 20000, 80000, 80000, 80000
	},
	[MMA845X_MODS_HIGH_RESOLUTION] = { 1250, 2500, 2500, 2500, 2500, 2500, 2500, 2500 },
	[MMA845X_MODS_LOW_POWER] = { 1250, 2500, 5000, 10000, 20000, 80000, 160000, 640000 },
};

/*
 * Scale in m/s^2 per count (integer + nano) for full scale 2, 4 and 8 g: a count is
 * 1 g / (counts per g), and counts per g halve with each step of the range.
 */
static const int mma8451_scales[3][2] = { { 0, 2394202 }, { 0, 4788403 }, { 0, 9576807 } };
static const int mma8452_scales[3][2] = { { 0, 9576807 }, { 0, 19153613 }, { 0, 38307227 } };
static const int mma8453_scales[3][2] = { { 0, 38307227 }, { 0, 76614453 }, { 0, 153228906 } };

static const int mma845x_calibbias_range[3] = { S8_MIN, 1, S8_MAX };

static const char * const mma845x_supply_names[] = { "vdd", "vddio" };

struct mma845x_data {
	struct device *dev;
	struct regmap *regmap;
	const struct mma845x_chip_info *chip;
	const int (*scales)[2];
	struct regulator_bulk_data supplies[ARRAY_SIZE(mma845x_supply_names)];
	struct iio_mount_matrix orientation;
	struct iio_trigger *drdy_trig;
	int irq;
	/* The line is shared (open drain, wired-OR): every interrupt reads INT_SOURCE. */
	bool irq_shared;
	/* Edge triggered: a source still asserted after handling makes no new edge. */
	bool irq_edge;
	/* System sleep with the events armed as a wake-up source. */
	bool wake_armed;
	/* The compatible's part has a FIFO, and so does the one that answered. */
	bool has_fifo;
	/* CTRL_REG4's data sources, masked while the system sleeps on a wake-up. */
	unsigned int sleep_int_data;
	/*
	 * Serialises every configuration change with its standby/active cycle,
	 * runtime power transitions, raw reads and FIFO drains, so that no
	 * register is written while the part measures.
	 */
	struct mutex lock;
	/* The part may differ from the cache (a bus error hit a write): replay it. */
	bool resync_needed;
	/* Supplies on and the part measuring (runtime active). */
	bool powered;
	bool drdy_on;
	bool fifo_on;
	/*
	 * A part that lost power raises no interrupt and keeps no setting. A
	 * running capture notices the silence: stall_check runs once its
	 * interrupts have stayed away for stall_timeout. A supply that reports
	 * a fault queues supply_check. Nothing polls otherwise.
	 */
	struct delayed_work stall_check;
	unsigned long stall_timeout;
	struct delayed_work supply_check;
	unsigned int supply_tries;
	struct mma845x_supply_nb {
		struct notifier_block nb;
		struct mma845x_data *data;
	} supply_nb[ARRAY_SIZE(mma845x_supply_names)];
	unsigned int watermark;
	/*
	 * Debounce periods of the transient and the freefall/motion detectors
	 * in microseconds, as last written: the counts follow a rate or mode
	 * change so that the periods stay the same in seconds.
	 */
	unsigned int period_us[2];
	/* Times the part reported samples overwritten before they were read. */
	unsigned int overruns;
	unsigned long events_on;
	s64 irq_ts;
	s64 fifo_last_ts;
	/* When a raw read last found a new sample. */
	u64 last_sample_ns;
	/*
	 * What the *_available attributes show, for every rate (and mode), built
	 * at probe and never written again: read_avail hands out pointers into
	 * them that the IIO core reads after the driver returned.
	 */
	int os_avail[ARRAY_SIZE(mma845x_odr)][ARRAY_SIZE(mma845x_os_ratio)];
	int os_avail_len[ARRAY_SIZE(mma845x_odr)];
	int hpf_avail[ARRAY_SIZE(mma845x_os_ratio)][ARRAY_SIZE(mma845x_odr)][8];
	struct {
		__be16 axes[3];
		aligned_s64 ts;
	} scan;
	u8 fifo_buf[MMA845X_FIFO_DEPTH * MMA845X_SAMPLE_BYTES] __aligned(IIO_DMA_MINALIGN);
};

struct mma845x_reg_update {
	unsigned int reg;
	unsigned int mask;
	unsigned int val;
};

static bool mma845x_volatile_reg(struct device *dev, unsigned int reg)
{
	switch (reg) {
	case MMA845X_STATUS ... MMA845X_OUT_Z_LSB:
	case MMA845X_SYSMOD:
	case MMA845X_INT_SOURCE:
	case MMA845X_WHO_AM_I:
	case MMA845X_PL_STATUS:
	case MMA845X_FF_MT_SRC:
	case MMA845X_TRANSIENT_SRC:
	case MMA845X_PULSE_SRC:
		return true;
	default:
		return false;
	}
}

/* Reads that pop the FIFO or clear a latched event: never read them speculatively. */
static bool mma845x_precious_reg(struct device *dev, unsigned int reg)
{
	switch (reg) {
	case MMA845X_OUT_X_MSB ... MMA845X_OUT_Z_LSB:
	case MMA845X_SYSMOD:
	case MMA845X_PL_STATUS:
	case MMA845X_FF_MT_SRC:
	case MMA845X_TRANSIENT_SRC:
	case MMA845X_PULSE_SRC:
		return true;
	default:
		return false;
	}
}

static bool mma845x_readable_reg(struct device *dev, unsigned int reg)
{
	switch (reg) {
	case MMA845X_STATUS ... MMA845X_OUT_Z_LSB:
	case MMA845X_F_SETUP ... MMA845X_FF_MT_COUNT:
	case MMA845X_TRANSIENT_CFG ... MMA845X_MAX_REG:
		return true;
	default:
		return false;
	}
}

static bool mma845x_writeable_reg(struct device *dev, unsigned int reg)
{
	switch (reg) {
	case MMA845X_F_SETUP:
	case MMA845X_TRIG_CFG:
	case MMA845X_XYZ_DATA_CFG:
	case MMA845X_HP_FILTER_CUTOFF:
	case MMA845X_PL_CFG ... MMA845X_FF_MT_CFG:
	case MMA845X_FF_MT_THS:
	case MMA845X_FF_MT_COUNT:
	case MMA845X_TRANSIENT_CFG:
	case MMA845X_TRANSIENT_THS ... MMA845X_PULSE_CFG:
	case MMA845X_PULSE_THSX ... MMA845X_MAX_REG:
		return true;
	default:
		return false;
	}
}

/* The 8452Q and 8453Q have no FIFO: F_SETUP and TRIG_CFG are reserved there. */
static bool mma845x_nofifo_writeable_reg(struct device *dev, unsigned int reg)
{
	if (reg == MMA845X_F_SETUP || reg == MMA845X_TRIG_CFG)
		return false;
	return mma845x_writeable_reg(dev, reg);
}

static bool mma845x_nofifo_readable_reg(struct device *dev, unsigned int reg)
{
	if (reg == MMA845X_F_SETUP || reg == MMA845X_TRIG_CFG)
		return false;
	return mma845x_readable_reg(dev, reg);
}

/* Burst reads at OUT_X_MSB wrap over the six output bytes and, in FIFO mode, pop it. */
static bool mma845x_readable_noinc_reg(struct device *dev, unsigned int reg)
{
	return reg == MMA845X_OUT_X_MSB;
}

/* Power-on values of the registers the driver configures: a sync after reset skips them. */
static const struct reg_default mma845x_reg_defaults[] = {
	{ MMA845X_F_SETUP, 0x00 },
	{ MMA845X_TRIG_CFG, 0x00 },
	{ MMA845X_XYZ_DATA_CFG, 0x00 },
	{ MMA845X_HP_FILTER_CUTOFF, 0x00 },
	{ MMA845X_FF_MT_CFG, 0x00 },
	{ MMA845X_FF_MT_THS, 0x00 },
	{ MMA845X_FF_MT_COUNT, 0x00 },
	{ MMA845X_TRANSIENT_CFG, 0x00 },
	{ MMA845X_TRANSIENT_THS, 0x00 },
	{ MMA845X_TRANSIENT_COUNT, 0x00 },
	{ MMA845X_CTRL_REG1, 0x00 },
	{ MMA845X_CTRL_REG2, 0x00 },
	{ MMA845X_CTRL_REG3, 0x00 },
	{ MMA845X_CTRL_REG4, 0x00 },
	{ MMA845X_CTRL_REG5, 0x00 },
	{ MMA845X_OFF_X, 0x00 },
	{ MMA845X_OFF_X + 1, 0x00 },
	{ MMA845X_OFF_Z, 0x00 },
};

static const struct regmap_config mma845x_regmap_config = {
	.reg_bits = 8,
	.val_bits = 8,
	.max_register = MMA845X_MAX_REG,
	.volatile_reg = mma845x_volatile_reg,
	.precious_reg = mma845x_precious_reg,
	.readable_reg = mma845x_readable_reg,
	.writeable_reg = mma845x_writeable_reg,
	.readable_noinc_reg = mma845x_readable_noinc_reg,
	.reg_defaults = mma845x_reg_defaults,
	.num_reg_defaults = ARRAY_SIZE(mma845x_reg_defaults),
	.cache_type = MMA845X_REGCACHE,
};

/* Skips the first two defaults: F_SETUP and TRIG_CFG. */
static const struct regmap_config mma845x_nofifo_regmap_config = {
	.reg_bits = 8,
	.val_bits = 8,
	.max_register = MMA845X_MAX_REG,
	.volatile_reg = mma845x_volatile_reg,
	.precious_reg = mma845x_precious_reg,
	.readable_reg = mma845x_nofifo_readable_reg,
	.writeable_reg = mma845x_nofifo_writeable_reg,
	.readable_noinc_reg = mma845x_readable_noinc_reg,
	.reg_defaults = &mma845x_reg_defaults[2],
	.num_reg_defaults = ARRAY_SIZE(mma845x_reg_defaults) - 2,
	.cache_type = MMA845X_REGCACHE,
};

static int mma845x_field(struct mma845x_data *data, unsigned int reg, unsigned int mask,
			 unsigned int *val)
{
	unsigned int regval;
	int ret;

	ret = regmap_read(data->regmap, reg, &regval);
	if (ret)
		return ret;
	*val = (regval & mask) >> __ffs(mask);
	return 0;
}

static int mma845x_rate_mode(struct mma845x_data *data, unsigned int *dr, unsigned int *mods)
{
	int ret;

	ret = mma845x_field(data, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_DR, dr);
	if (ret)
		return ret;
	return mma845x_field(data, MMA845X_CTRL_REG2, MMA845X_CTRL_REG2_MODS, mods);
}

/*
 * Writes a register in the cache only, as the part's state after a failed
 * write is unknown anyway and resync_needed replays the whole cache.
 */
static void mma845x_cache_write(struct mma845x_data *data, unsigned int reg, unsigned int val)
{
	/* Unpowered, the map is cache-only already and must stay so. */
	if (!data->powered) {
		regmap_write(data->regmap, reg, val);
		return;
	}
	regcache_cache_only(data->regmap, true);
	regmap_write(data->regmap, reg, val);
	regcache_cache_only(data->regmap, false);
}

/*
 * The part resets before it acknowledges the RST write, and answers nothing
 * for a moment afterwards, so the write's own result is meaningless: poll.
 */
static int mma845x_soft_reset(struct mma845x_data *data)
{
	unsigned int ctrl2 = 0;
	int ret = 0, poll;

	regcache_cache_bypass(data->regmap, true);
	regmap_write(data->regmap, MMA845X_CTRL_REG2, MMA845X_CTRL_REG2_RST);
	for (poll = 0; poll < MMA845X_RESET_POLLS; poll++) {
		usleep_range(1000, 1500);
		ret = regmap_read(data->regmap, MMA845X_CTRL_REG2, &ctrl2);
		if (!ret && !(ctrl2 & MMA845X_CTRL_REG2_RST))
			break;
	}
	regcache_cache_bypass(data->regmap, false);
	if (poll == MMA845X_RESET_POLLS) {
		dev_err(data->dev, "no answer after software reset (%d)\n", ret);
		return ret ?: -ETIMEDOUT;
	}
	return 0;
}

/*
 * Replays every cached register into the part: after a failed write nothing
 * but the cache is known, so even registers at their default are rewritten.
 * Caller holds data->lock.
 */
static int mma845x_resync(struct mma845x_data *data)
{
	unsigned int ctrl1;
	int ret;

	ret = regmap_read(data->regmap, MMA845X_CTRL_REG1, &ctrl1);
	if (ret)
		goto out;
	ctrl1 &= ~MMA845X_CTRL_REG1_ACTIVE;
	/* A cache-only write marks the cache dirty without claiming a reset happened. */
	mma845x_cache_write(data, MMA845X_CTRL_REG1, ctrl1);
	ret = regmap_write(data->regmap, MMA845X_CTRL_REG1, ctrl1);
	if (ret)
		goto out;
	ret = regcache_sync(data->regmap);
	if (ret)
		goto out;
	if (data->powered)
		ret = regmap_set_bits(data->regmap, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_ACTIVE);
out:
	data->resync_needed = ret != 0;
	return ret;
}

/* Caller holds data->lock. */
static int mma845x_recover(struct mma845x_data *data)
{
	if (!data->resync_needed || !data->powered)
		return 0;
	return mma845x_resync(data);
}

/*
 * A part that lost power comes back in standby with every register at its
 * default, and says nothing about it: SYSMOD reading standby while the cache
 * holds the part active is the sign, and costs one transfer. Replays the cache
 * then. Returns 1 when it did, 0 when the part kept its configuration. Caller
 * holds data->lock.
 */
static int mma845x_replay_if_lost(struct mma845x_data *data)
{
	unsigned int sysmod, ctrl1;
	int ret;

	if (!data->powered)
		return 0;
	ret = regmap_read(data->regmap, MMA845X_CTRL_REG1, &ctrl1);
	if (ret)
		return ret;
	if (!(ctrl1 & MMA845X_CTRL_REG1_ACTIVE))
		return 0;
	ret = regmap_read(data->regmap, MMA845X_SYSMOD, &sysmod);
	if (ret)
		return ret;
	if (FIELD_GET(MMA845X_SYSMOD_MODE, sysmod) != MMA845X_SYSMOD_STANDBY)
		return 0;

	dev_warn(data->dev, "part lost its configuration (found in standby), restoring\n");
	/* The FIFO starts again empty: its first batch says nothing about the clock. */
	data->fifo_last_ts = 0;
	ret = mma845x_resync(data);
	return ret ?: 1;
}

/*
 * Applies register updates with the part in standby and restores the mode it
 * was in. Caller holds data->lock. On a bus error the cache gets the old
 * values back, and the next operation replays it into the part.
 */
static int mma845x_update_config(struct mma845x_data *data,
				 const struct mma845x_reg_update *updates, unsigned int count)
{
	unsigned int ctrl1, old[8], new, i, done = 0;
	u8 stale[MMA845X_SAMPLE_BYTES];
	bool changed = false, active;
	int ret;

	if (WARN_ON_ONCE(count > ARRAY_SIZE(old)))
		return -EINVAL;
	lockdep_assert_held(&data->lock);

	ret = mma845x_recover(data);
	if (ret)
		return ret;

	for (i = 0; i < count; i++) {
		ret = regmap_read(data->regmap, updates[i].reg, &old[i]);
		if (ret)
			return ret;
		new = (old[i] & ~updates[i].mask) | (updates[i].val & updates[i].mask);
		changed |= new != old[i];
	}
	if (!changed)
		return 0;

	/* Writes into a part that lost the rest of its configuration would hide that. */
	ret = mma845x_replay_if_lost(data);
	if (ret < 0)
		return ret;

	ret = regmap_read(data->regmap, MMA845X_CTRL_REG1, &ctrl1);
	if (ret)
		return ret;
	active = ctrl1 & MMA845X_CTRL_REG1_ACTIVE;
	if (active) {
		ret = regmap_write(data->regmap, MMA845X_CTRL_REG1,
				   ctrl1 & ~MMA845X_CTRL_REG1_ACTIVE);
		if (ret)
			goto revert;
	}

	for (done = 0; done < count; done++) {
		unsigned int reg = updates[done].reg;

		new = (old[done] & ~updates[done].mask) | (updates[done].val & updates[done].mask);
		/* CTRL_REG1 goes active again only after the last write. */
		if (reg == MMA845X_CTRL_REG1)
			new &= ~MMA845X_CTRL_REG1_ACTIVE;
		ret = regmap_update_bits(data->regmap, reg, 0xff, new);
		if (ret)
			goto revert;
	}

	if (active) {
		/*
		 * Drop the sample taken with the old settings, so that the next
		 * raw read waits for one taken with the new. A running buffer
		 * keeps its samples: they were real.
		 */
		if (!data->fifo_on && !data->drdy_on)
			regmap_bulk_read(data->regmap, MMA845X_OUT_X_MSB, stale, sizeof(stale));
		ret = regmap_set_bits(data->regmap, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_ACTIVE);
		if (ret)
			goto revert;
	}
	return 0;

revert:
	/*
	 * The caller is told nothing changed, so the cache must say so too,
	 * even for the writes that reached the part before the one that
	 * failed: the resync then puts the old configuration back. (regmap
	 * updates its cache before the bus write, so the failed one needs it
	 * as well.)
	 */
	for (i = 0; i <= done && i < count; i++)
		mma845x_cache_write(data, updates[i].reg, old[i]);
	mma845x_cache_write(data, MMA845X_CTRL_REG1,
			    (ctrl1 & ~MMA845X_CTRL_REG1_ACTIVE) |
			    (data->powered ? MMA845X_CTRL_REG1_ACTIVE : 0));
	data->resync_needed = true;
	return ret;
}

static int mma845x_update_one(struct mma845x_data *data, unsigned int reg,
			      unsigned int mask, unsigned int val)
{
	const struct mma845x_reg_update update = { reg, mask, val };

	return mma845x_update_config(data, &update, 1);
}

/*
 * For the paths that stop something (trigger, FIFO): the IIO core cannot undo
 * its side when they fail, so the new state goes into the cache whatever the
 * bus says, and the next access replays it into the part.
 */
static void mma845x_force_config(struct mma845x_data *data,
				 const struct mma845x_reg_update *updates, unsigned int count)
{
	unsigned int i, val;
	int ret;

	ret = mma845x_update_config(data, updates, count);
	if (!ret)
		return;
	dev_warn_ratelimited(data->dev, "stop failed (%d): replaying it on the next access\n", ret);
	for (i = 0; i < count; i++) {
		if (regmap_read(data->regmap, updates[i].reg, &val))
			continue;
		val = (val & ~updates[i].mask) | (updates[i].val & updates[i].mask);
		mma845x_cache_write(data, updates[i].reg, val);
	}
	data->resync_needed = true;
}

/*
 * One burst from STATUS through OUT_Z_LSB per attempt: in the common case a
 * raw read is a single bus transfer. Caller holds data->lock.
 */
static int mma845x_read_sample(struct mma845x_data *data, __be16 axes[3])
{
	unsigned int dr, period_us, waited_us = 0, timeout_us, sleep_us;
	u8 buf[1 + MMA845X_SAMPLE_BYTES];
	u64 since_us;
	int ret;

	ret = mma845x_field(data, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_DR, &dr);
	if (ret)
		return ret;
	period_us = mma845x_odr_period_us[dr];
	/* The first sample after standby takes two periods plus the turn-on time. */
	timeout_us = 3 * period_us + 20000;

	/*
	 * A read right after the previous one would find that sample already
	 * taken: sleep until the next is due instead of polling towards it.
	 */
	since_us = div_u64(ktime_get_ns() - data->last_sample_ns, NSEC_PER_USEC);
	if (since_us < period_us) {
		sleep_us = period_us - since_us + period_us / 8;
		usleep_range(sleep_us, sleep_us + 100);
	}

	for (;;) {
		ret = regmap_bulk_read(data->regmap, MMA845X_STATUS, buf, sizeof(buf));
		if (ret)
			return ret;
		if (buf[0] & MMA845X_STATUS_ZYXDR)
			break;
		if (waited_us >= timeout_us)
			return -ENODATA;
		sleep_us = period_us / 4;
		usleep_range(sleep_us, sleep_us + 100);
		waited_us += sleep_us;
	}
	data->last_sample_ns = ktime_get_ns();
	memcpy(axes, &buf[1], MMA845X_SAMPLE_BYTES);
	return 0;
}

/* A pending replay first, then the check for a lost part. Caller holds data->lock. */
static int mma845x_check_part(struct mma845x_data *data)
{
	int ret;

	ret = mma845x_recover(data);
	return ret ?: mma845x_replay_if_lost(data);
}

/* Caller holds data->lock. */
static void mma845x_stall_arm(struct mma845x_data *data)
{
	unsigned int dr, interval_us;

	if (!data->fifo_on && !data->drdy_on) {
		cancel_delayed_work(&data->stall_check);
		return;
	}
	if (mma845x_field(data, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_DR, &dr))
		dr = ARRAY_SIZE(mma845x_odr_period_us) - 1;
	interval_us = mma845x_odr_period_us[dr] * (data->fifo_on ? data->watermark : 1);
	WRITE_ONCE(data->stall_timeout,
		   msecs_to_jiffies(MMA845X_STALL_INTERVALS * interval_us / USEC_PER_MSEC +
				    MMA845X_STALL_SLACK_MS));
	mod_delayed_work(system_wq, &data->stall_check, data->stall_timeout);
}

static void mma845x_stall_work(struct work_struct *work)
{
	struct mma845x_data *data = container_of(to_delayed_work(work), struct mma845x_data,
						 stall_check);
	int ret;

	mutex_lock(&data->lock);
	if (data->powered && !data->wake_armed && (data->fifo_on || data->drdy_on)) {
		ret = mma845x_check_part(data);
		if (ret < 0)
			dev_dbg(data->dev, "stalled capture: check failed: %d\n", ret);
		mma845x_stall_arm(data);
	}
	mutex_unlock(&data->lock);
}

static void mma845x_supply_work(struct work_struct *work)
{
	struct mma845x_data *data = container_of(to_delayed_work(work), struct mma845x_data,
						 supply_check);
	int ret = 0;

	mutex_lock(&data->lock);
	/* During a wake-up sleep the resume checks the part instead. */
	if (data->powered && !data->wake_armed)
		ret = mma845x_check_part(data);
	if (ret < 0 && ++data->supply_tries < MMA845X_SUPPLY_RETRIES) {
		queue_delayed_work(system_wq, &data->supply_check,
				   msecs_to_jiffies(MMA845X_SUPPLY_RETRY_MS));
	} else {
		if (ret < 0) {
			/* Still unreachable: the next access replays everything. */
			dev_warn(data->dev, "part unreachable after a supply fault (%d)\n", ret);
			data->resync_needed = true;
		}
		data->supply_tries = 0;
	}
	mutex_unlock(&data->lock);
}

/* Events after which the part may have reset while the driver held it powered. */
#define MMA845X_SUPPLY_FAULTS	(REGULATOR_EVENT_UNDER_VOLTAGE | REGULATOR_EVENT_REGULATION_OUT | \
				 REGULATOR_EVENT_FAIL | REGULATOR_EVENT_FORCE_DISABLE)

/* Called from the regulator core, which may hold the rail's lock: defer the bus. */
static int mma845x_supply_event(struct notifier_block *nb, unsigned long event, void *unused)
{
	struct mma845x_supply_nb *snb = container_of(nb, struct mma845x_supply_nb, nb);
	struct mma845x_data *data = snb->data;

	if (!(event & MMA845X_SUPPLY_FAULTS))
		return NOTIFY_DONE;
	mod_delayed_work(system_wq, &data->supply_check, 0);
	return NOTIFY_OK;
}

static int mma845x_read_axis(struct mma845x_data *data, const struct iio_chan_spec *chan,
			     int *val)
{
	__be16 axes[3];
	int ret;

	ret = pm_runtime_resume_and_get(data->dev);
	if (ret)
		return ret;

	mutex_lock(&data->lock);
	ret = mma845x_recover(data);
	if (!ret)
		ret = mma845x_read_sample(data, axes);
	if (ret == -ENODATA) {
		ret = mma845x_replay_if_lost(data);
		/* configured, yet no data: report the wait */
		if (!ret)
			ret = -ETIMEDOUT;
		else if (ret > 0)
			ret = mma845x_read_sample(data, axes);
		if (ret == -ENODATA)
			ret = -ETIMEDOUT;
	}
	mutex_unlock(&data->lock);

	pm_runtime_mark_last_busy(data->dev);
	pm_runtime_put_autosuspend(data->dev);
	if (ret)
		return ret;

	*val = sign_extend32(be16_to_cpu(axes[chan->scan_index]) >> chan->scan_type.shift,
			     chan->scan_type.realbits - 1);
	return IIO_VAL_INT;
}

/* Caller holds data->lock. */
static int mma845x_read_setting(struct mma845x_data *data, const struct iio_chan_spec *chan,
				int *val, int *val2, long mask)
{
	unsigned int field, dr, mods, regval;
	int ret;

	switch (mask) {
	case IIO_CHAN_INFO_SCALE:
		ret = mma845x_field(data, MMA845X_XYZ_DATA_CFG, MMA845X_XYZ_DATA_CFG_FS, &field);
		if (ret)
			return ret;
		if (field > MMA845X_FS_8G)
			return -EINVAL;
		*val = data->scales[field][0];
		*val2 = data->scales[field][1];
		return IIO_VAL_INT_PLUS_NANO;
	case IIO_CHAN_INFO_CALIBBIAS:
		ret = regmap_read(data->regmap, MMA845X_OFF_X + chan->scan_index, &regval);
		if (ret)
			return ret;
		*val = sign_extend32(regval, 7);
		return IIO_VAL_INT;
	case IIO_CHAN_INFO_SAMP_FREQ:
		ret = mma845x_field(data, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_DR, &dr);
		if (ret)
			return ret;
		*val = mma845x_odr[dr][0];
		*val2 = mma845x_odr[dr][1];
		return IIO_VAL_INT_PLUS_MICRO;
	case IIO_CHAN_INFO_OVERSAMPLING_RATIO:
		ret = mma845x_rate_mode(data, &dr, &mods);
		if (ret)
			return ret;
		*val = mma845x_os_ratio[mods][dr];
		return IIO_VAL_INT;
	case IIO_CHAN_INFO_HIGH_PASS_FILTER_3DB_FREQUENCY:
		ret = regmap_read(data->regmap, MMA845X_XYZ_DATA_CFG, &regval);
		if (ret)
			return ret;
		*val = 0;
		*val2 = 0;
		if (!(regval & MMA845X_XYZ_DATA_CFG_HPF_OUT))
			return IIO_VAL_INT_PLUS_MICRO;
		ret = mma845x_rate_mode(data, &dr, &mods);
		if (!ret)
			ret = mma845x_field(data, MMA845X_HP_FILTER_CUTOFF,
					    MMA845X_HP_FILTER_SEL, &field);
		if (ret)
			return ret;
		*val = mma845x_hpf_uhz[mods][dr][field] / MICRO;
		*val2 = mma845x_hpf_uhz[mods][dr][field] % MICRO;
		return IIO_VAL_INT_PLUS_MICRO;
	default:
		return -EINVAL;
	}
}

/*
 * Settings come from the regmap cache, but under data->lock all the same: a
 * replay switches the map to cache-only or bypass for a moment.
 */
static int mma845x_read_raw(struct iio_dev *indio_dev, const struct iio_chan_spec *chan,
			    int *val, int *val2, long mask)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	int ret;

	if (mask == IIO_CHAN_INFO_RAW) {
		if (!iio_device_claim_direct(indio_dev))
			return -EBUSY;
		ret = mma845x_read_axis(data, chan, val);
		iio_device_release_direct(indio_dev);
		return ret;
	}
	mutex_lock(&data->lock);
	ret = mma845x_read_setting(data, chan, val, val2, mask);
	mutex_unlock(&data->lock);
	return ret;
}

/*
 * Per rate, the distinct ratios the modes offer (so the list reads without
 * repeats), and per rate and mode the four cut-offs as integer + micro Hz.
 */
static void mma845x_build_avail(struct mma845x_data *data)
{
	unsigned int dr, m, i, n, sel;

	for (dr = 0; dr < ARRAY_SIZE(mma845x_odr); dr++) {
		for (m = 0, n = 0; m < ARRAY_SIZE(mma845x_os_ratio); m++) {
			int ratio = mma845x_os_ratio[m][dr];

			for (i = 0; i < n; i++)
				if (data->os_avail[dr][i] == ratio)
					break;
			if (i == n)
				data->os_avail[dr][n++] = ratio;
			for (sel = 0; sel < 4; sel++) {
				data->hpf_avail[m][dr][2 * sel] =
					mma845x_hpf_uhz[m][dr][sel] / MICRO;
				data->hpf_avail[m][dr][2 * sel + 1] =
					mma845x_hpf_uhz[m][dr][sel] % MICRO;
			}
		}
		data->os_avail_len[dr] = n;
	}
}

/* Caller holds data->lock. */
static int mma845x_avail(struct mma845x_data *data, const int **vals, int *type, int *length,
			 long mask)
{
	unsigned int dr, mods, lnoise;
	int ret;

	switch (mask) {
	case IIO_CHAN_INFO_SCALE:
		ret = mma845x_field(data, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_LNOISE, &lnoise);
		if (ret)
			return ret;
		/* Low-noise mode limits the full scale to 4 g. */
		*vals = (const int *)data->scales;
		*type = IIO_VAL_INT_PLUS_NANO;
		*length = (lnoise ? MMA845X_FS_8G : MMA845X_FS_8G + 1) * 2;
		return IIO_AVAIL_LIST;
	case IIO_CHAN_INFO_CALIBBIAS:
		*vals = mma845x_calibbias_range;
		*type = IIO_VAL_INT;
		return IIO_AVAIL_RANGE;
	case IIO_CHAN_INFO_SAMP_FREQ:
		*vals = (const int *)mma845x_odr;
		*type = IIO_VAL_INT_PLUS_MICRO;
		*length = ARRAY_SIZE(mma845x_odr) * 2;
		return IIO_AVAIL_LIST;
	case IIO_CHAN_INFO_OVERSAMPLING_RATIO:
		ret = mma845x_rate_mode(data, &dr, &mods);
		if (ret)
			return ret;
		*vals = data->os_avail[dr];
		*type = IIO_VAL_INT;
		*length = data->os_avail_len[dr];
		return IIO_AVAIL_LIST;
	case IIO_CHAN_INFO_HIGH_PASS_FILTER_3DB_FREQUENCY:
		ret = mma845x_rate_mode(data, &dr, &mods);
		if (ret)
			return ret;
		*vals = data->hpf_avail[mods][dr];
		*type = IIO_VAL_INT_PLUS_MICRO;
		*length = ARRAY_SIZE(data->hpf_avail[mods][dr]);
		return IIO_AVAIL_LIST;
	default:
		return -EINVAL;
	}
}

static int mma845x_read_avail(struct iio_dev *indio_dev, const struct iio_chan_spec *chan,
			      const int **vals, int *type, int *length, long mask)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	int ret;

	mutex_lock(&data->lock);
	ret = mma845x_avail(data, vals, type, length, mask);
	mutex_unlock(&data->lock);
	return ret;
}

static int mma845x_find_hpf_sel(struct mma845x_data *data, int val, int val2,
				unsigned int *sel)
{
	unsigned int dr, mods, i;
	int ret;

	if (val < 0 || val2 < 0)
		return -EINVAL;
	ret = mma845x_rate_mode(data, &dr, &mods);
	if (ret)
		return ret;
	for (i = 0; i < 4; i++) {
		if (mma845x_hpf_uhz[mods][dr][i] == (unsigned int)val * MICRO + val2) {
			*sel = i;
			return 0;
		}
	}
	return -EINVAL;
}

static int mma845x_write_scale(struct mma845x_data *data, int val, int val2)
{
	unsigned int fs, lnoise;
	int ret;

	for (fs = 0; fs <= MMA845X_FS_8G; fs++)
		if (data->scales[fs][0] == val && data->scales[fs][1] == val2)
			break;
	if (fs > MMA845X_FS_8G)
		return -EINVAL;

	ret = mma845x_field(data, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_LNOISE, &lnoise);
	if (ret)
		return ret;
	/* Low-noise mode limits the full scale to 4 g. */
	if (lnoise && fs == MMA845X_FS_8G)
		return -EINVAL;
	return mma845x_update_one(data, MMA845X_XYZ_DATA_CFG, MMA845X_XYZ_DATA_CFG_FS,
				  FIELD_PREP(MMA845X_XYZ_DATA_CFG_FS, fs));
}

/* The debounce count closest to @us at a rate and mode, at most what the count holds. */
static unsigned int mma845x_period_count(unsigned int us, unsigned int dr, unsigned int mods)
{
	return min_t(unsigned int, DIV_ROUND_CLOSEST(us, mma845x_debounce_step_us[mods][dr]),
		     MMA845X_COUNT_MAX);
}

/* A new rate or mode, with the event periods carried over in seconds. */
static int mma845x_set_rate_mode(struct mma845x_data *data, unsigned int dr, unsigned int mods)
{
	const struct mma845x_reg_update updates[] = {
		{ MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_DR, FIELD_PREP(MMA845X_CTRL_REG1_DR, dr) },
		{ MMA845X_CTRL_REG2, MMA845X_CTRL_REG2_MODS,
		  FIELD_PREP(MMA845X_CTRL_REG2_MODS, mods) },
		{ MMA845X_TRANSIENT_COUNT, 0xff,
		  mma845x_period_count(data->period_us[0], dr, mods) },
		{ MMA845X_FF_MT_COUNT, 0xff,
		  mma845x_period_count(data->period_us[1], dr, mods) },
	};

	return mma845x_update_config(data, updates, ARRAY_SIZE(updates));
}

static int mma845x_write_os_ratio(struct mma845x_data *data, int val)
{
	unsigned int dr, mods, m;
	int ret;

	ret = mma845x_rate_mode(data, &dr, &mods);
	if (ret)
		return ret;
	/* Several modes share a ratio at some rates: keep the current one if it fits. */
	if (mma845x_os_ratio[mods][dr] == val)
		return 0;
	for (m = 0; m < ARRAY_SIZE(mma845x_os_ratio); m++)
		if (mma845x_os_ratio[m][dr] == val)
			break;
	if (m == ARRAY_SIZE(mma845x_os_ratio))
		return -EINVAL;
	return mma845x_set_rate_mode(data, dr, m);
}

static int mma845x_write_raw_locked(struct mma845x_data *data, const struct iio_chan_spec *chan,
				    int val, int val2, long mask)
{
	unsigned int i, sel, dr, mods;
	int ret;

	switch (mask) {
	case IIO_CHAN_INFO_SCALE:
		return mma845x_write_scale(data, val, val2);
	case IIO_CHAN_INFO_CALIBBIAS:
		if (val2 || val < S8_MIN || val > S8_MAX)
			return -EINVAL;
		return mma845x_update_one(data, MMA845X_OFF_X + chan->scan_index, 0xff, (u8)val);
	case IIO_CHAN_INFO_SAMP_FREQ:
		for (i = 0; i < ARRAY_SIZE(mma845x_odr); i++)
			if (mma845x_odr[i][0] == val && mma845x_odr[i][1] == val2)
				break;
		if (i == ARRAY_SIZE(mma845x_odr))
			return -EINVAL;
		ret = mma845x_rate_mode(data, &dr, &mods);
		if (ret)
			return ret;
		return mma845x_set_rate_mode(data, i, mods);
	case IIO_CHAN_INFO_OVERSAMPLING_RATIO:
		if (val2)
			return -EINVAL;
		return mma845x_write_os_ratio(data, val);
	case IIO_CHAN_INFO_HIGH_PASS_FILTER_3DB_FREQUENCY:
		if (!val && !val2)
			return mma845x_update_one(data, MMA845X_XYZ_DATA_CFG,
						  MMA845X_XYZ_DATA_CFG_HPF_OUT, 0);
		ret = mma845x_find_hpf_sel(data, val, val2, &sel);
		if (ret)
			return ret;
		{
			const struct mma845x_reg_update updates[] = {
				{ MMA845X_HP_FILTER_CUTOFF, MMA845X_HP_FILTER_SEL, sel },
				{ MMA845X_XYZ_DATA_CFG, MMA845X_XYZ_DATA_CFG_HPF_OUT,
				  MMA845X_XYZ_DATA_CFG_HPF_OUT },
			};

			return mma845x_update_config(data, updates, ARRAY_SIZE(updates));
		}
	default:
		return -EINVAL;
	}
}

static int mma845x_write_raw(struct iio_dev *indio_dev, const struct iio_chan_spec *chan,
			     int val, int val2, long mask)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	int ret;

	/* The buffer's sample layout depends on the range: no changes while it runs. */
	if (!iio_device_claim_direct(indio_dev))
		return -EBUSY;
	mutex_lock(&data->lock);
	ret = mma845x_write_raw_locked(data, chan, val, val2, mask);
	mutex_unlock(&data->lock);
	iio_device_release_direct(indio_dev);
	return ret;
}

static int mma845x_write_raw_get_fmt(struct iio_dev *indio_dev, const struct iio_chan_spec *chan,
				     long mask)
{
	switch (mask) {
	case IIO_CHAN_INFO_SCALE:
		return IIO_VAL_INT_PLUS_NANO;
	case IIO_CHAN_INFO_CALIBBIAS:
	case IIO_CHAN_INFO_OVERSAMPLING_RATIO:
		/* Parsed with a fraction so that "1.5" is refused rather than truncated. */
	case IIO_CHAN_INFO_SAMP_FREQ:
	case IIO_CHAN_INFO_HIGH_PASS_FILTER_3DB_FREQUENCY:
		return IIO_VAL_INT_PLUS_MICRO;
	default:
		return -EINVAL;
	}
}

static const struct iio_mount_matrix *
mma845x_get_mount_matrix(const struct iio_dev *indio_dev, const struct iio_chan_spec *chan)
{
	struct mma845x_data *data = iio_priv(indio_dev);

	return &data->orientation;
}

static const char * const mma845x_power_modes[] = {
	[MMA845X_MODS_NORMAL] = "normal",
	[MMA845X_MODS_LOW_NOISE_LOW_POWER] = "low_noise_low_power",
	[MMA845X_MODS_HIGH_RESOLUTION] = "high_resolution",
	[MMA845X_MODS_LOW_POWER] = "low_power",
};

static int mma845x_get_power_mode(struct iio_dev *indio_dev, const struct iio_chan_spec *chan)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	unsigned int mods;
	int ret;

	mutex_lock(&data->lock);
	ret = mma845x_field(data, MMA845X_CTRL_REG2, MMA845X_CTRL_REG2_MODS, &mods);
	mutex_unlock(&data->lock);
	return ret ?: mods;
}

/* Read only: the mode is the one in_accel_oversampling_ratio selected. */
static const struct iio_enum mma845x_power_mode_enum = {
	.items = mma845x_power_modes,
	.num_items = ARRAY_SIZE(mma845x_power_modes),
	.get = mma845x_get_power_mode,
};

static ssize_t mma845x_low_noise_show(struct iio_dev *indio_dev, uintptr_t private,
				      const struct iio_chan_spec *chan, char *buf)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	unsigned int lnoise;
	int ret;

	mutex_lock(&data->lock);
	ret = mma845x_field(data, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_LNOISE, &lnoise);
	mutex_unlock(&data->lock);
	if (ret)
		return ret;
	return sysfs_emit(buf, "%u\n", lnoise);
}

static ssize_t mma845x_low_noise_store(struct iio_dev *indio_dev, uintptr_t private,
				       const struct iio_chan_spec *chan, const char *buf,
				       size_t len)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	unsigned int fs;
	bool enable;
	int ret;

	ret = kstrtobool(buf, &enable);
	if (ret)
		return ret;

	if (!iio_device_claim_direct(indio_dev))
		return -EBUSY;
	mutex_lock(&data->lock);
	ret = mma845x_field(data, MMA845X_XYZ_DATA_CFG, MMA845X_XYZ_DATA_CFG_FS, &fs);
	/* Low-noise mode needs a full scale of 4 g or less. */
	if (!ret && enable && fs == MMA845X_FS_8G)
		ret = -EINVAL;
	if (!ret)
		ret = mma845x_update_one(data, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_LNOISE,
					 enable ? MMA845X_CTRL_REG1_LNOISE : 0);
	mutex_unlock(&data->lock);
	iio_device_release_direct(indio_dev);
	return ret ?: len;
}

static const struct iio_chan_spec_ext_info mma845x_ext_info[] = {
	IIO_MOUNT_MATRIX(IIO_SHARED_BY_TYPE, mma845x_get_mount_matrix),
	{
		.name = "power_mode",
		.shared = IIO_SHARED_BY_TYPE,
		.read = iio_enum_read,
		.private = (uintptr_t)&mma845x_power_mode_enum,
	},
	IIO_ENUM_AVAILABLE("power_mode", IIO_SHARED_BY_TYPE, &mma845x_power_mode_enum),
	{
		.name = "low_noise_en",
		.shared = IIO_SHARED_BY_TYPE,
		.read = mma845x_low_noise_show,
		.write = mma845x_low_noise_store,
	},
	{ }
};

/* Events */

static int mma845x_event_bit(const struct iio_chan_spec *chan, enum iio_event_type type,
			     enum iio_event_direction dir)
{
	if (chan->channel2 == IIO_MOD_X_AND_Y_AND_Z)
		return type == IIO_EV_TYPE_MAG && dir == IIO_EV_DIR_FALLING ?
		       MMA845X_EV_FREEFALL : -EINVAL;
	if (chan->scan_index < 0 || chan->scan_index > 2 || dir != IIO_EV_DIR_RISING)
		return -EINVAL;
	if (type == IIO_EV_TYPE_MAG)
		return MMA845X_EV_TRANSIENT_X + chan->scan_index;
	if (type == IIO_EV_TYPE_THRESH)
		return MMA845X_EV_MOTION_X + chan->scan_index;
	return -EINVAL;
}

static int mma845x_read_event_config(struct iio_dev *indio_dev, const struct iio_chan_spec *chan,
				     enum iio_event_type type, enum iio_event_direction dir)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	int bit = mma845x_event_bit(chan, type, dir);

	if (bit < 0)
		return bit;
	return test_bit(bit, &data->events_on);
}

/* Programs the event blocks and their interrupt enables from data->events_on. */
static int mma845x_apply_events(struct mma845x_data *data, unsigned long events)
{
	unsigned int trans_axes = events & MMA845X_EV_TRANSIENT_ALL;
	unsigned int motion_axes = (events & MMA845X_EV_MOTION_ALL) >> MMA845X_EV_MOTION_X;
	unsigned int ff_mt_cfg = 0, int_en = 0;
	struct mma845x_reg_update updates[3];

	if (events & BIT(MMA845X_EV_FREEFALL))
		ff_mt_cfg = MMA845X_FF_MT_CFG_ELE | MMA845X_FF_MT_CFG_AXES;
	else if (motion_axes)
		ff_mt_cfg = MMA845X_FF_MT_CFG_ELE | MMA845X_FF_MT_CFG_OAE |
			    FIELD_PREP(MMA845X_FF_MT_CFG_AXES, motion_axes);
	if (ff_mt_cfg)
		int_en |= MMA845X_INT_FF_MT;
	if (trans_axes)
		int_en |= MMA845X_INT_TRANS;

	updates[0] = (struct mma845x_reg_update){
		MMA845X_TRANSIENT_CFG, MMA845X_TRANSIENT_CFG_ELE | MMA845X_TRANSIENT_CFG_AXES,
		trans_axes ? MMA845X_TRANSIENT_CFG_ELE |
			     FIELD_PREP(MMA845X_TRANSIENT_CFG_AXES, trans_axes) : 0 };
	updates[1] = (struct mma845x_reg_update){ MMA845X_FF_MT_CFG, 0xff, ff_mt_cfg };
	updates[2] = (struct mma845x_reg_update){
		MMA845X_CTRL_REG4, MMA845X_INT_TRANS | MMA845X_INT_FF_MT, int_en };
	return mma845x_update_config(data, updates, ARRAY_SIZE(updates));
}

static int mma845x_write_event_config(struct iio_dev *indio_dev, const struct iio_chan_spec *chan,
				      enum iio_event_type type, enum iio_event_direction dir,
				      MMA845X_EVENT_STATE state)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	int bit = mma845x_event_bit(chan, type, dir);
	unsigned long old, events;
	unsigned int puts = 1;
	int ret;

	if (bit < 0)
		return bit;

	/*
	 * An armed detector needs the part measuring, so a non-empty event set
	 * holds one runtime PM reference. It is taken before the lock, and the
	 * set is computed and applied under the lock in one go, so that two
	 * enables at once can neither lose one another nor both keep one.
	 */
	ret = pm_runtime_resume_and_get(data->dev);
	if (ret)
		return ret;

	mutex_lock(&data->lock);
	old = data->events_on;
	events = state ? old | BIT(bit) : old & ~BIT(bit);
	/* Freefall and motion share one detector. */
	if ((events & BIT(MMA845X_EV_FREEFALL)) && (events & MMA845X_EV_MOTION_ALL))
		ret = -EBUSY;
	else if (events != old)
		ret = mma845x_apply_events(data, events);
	if (!ret)
		data->events_on = events;
	if (!old && data->events_on)
		puts = 0;	/* the set keeps this reference */
	else if (old && !data->events_on)
		puts = 2;	/* and the one the set kept */
	mutex_unlock(&data->lock);

	pm_runtime_mark_last_busy(data->dev);
	while (puts--)
		pm_runtime_put_autosuspend(data->dev);
	return ret;
}

/* Caller holds data->lock. */
static int mma845x_event_value(struct mma845x_data *data, bool transient,
			       enum iio_event_info info, int *val, int *val2)
{
	unsigned int regval, dr, mods, sel, us;
	int ret;

	ret = mma845x_rate_mode(data, &dr, &mods);
	if (ret)
		return ret;

	switch (info) {
	case IIO_EV_INFO_VALUE:
		ret = regmap_read(data->regmap, transient ? MMA845X_TRANSIENT_THS :
				  MMA845X_FF_MT_THS, &regval);
		if (ret)
			return ret;
		*val = regval & MMA845X_THS_MAX;
		return IIO_VAL_INT;
	case IIO_EV_INFO_PERIOD:
		ret = regmap_read(data->regmap, transient ? MMA845X_TRANSIENT_COUNT :
				  MMA845X_FF_MT_COUNT, &regval);
		if (ret)
			return ret;
		us = regval * mma845x_debounce_step_us[mods][dr];
		*val = us / MICRO;
		*val2 = us % MICRO;
		return IIO_VAL_INT_PLUS_MICRO;
	case IIO_EV_INFO_HIGH_PASS_FILTER_3DB:
		if (!transient)
			return -EINVAL;
		ret = regmap_read(data->regmap, MMA845X_TRANSIENT_CFG, &regval);
		if (!ret)
			ret = mma845x_field(data, MMA845X_HP_FILTER_CUTOFF,
					    MMA845X_HP_FILTER_SEL, &sel);
		if (ret)
			return ret;
		*val = 0;
		*val2 = 0;
		if (!(regval & MMA845X_TRANSIENT_CFG_HPF_BYP)) {
			*val = mma845x_hpf_uhz[mods][dr][sel] / MICRO;
			*val2 = mma845x_hpf_uhz[mods][dr][sel] % MICRO;
		}
		return IIO_VAL_INT_PLUS_MICRO;
	default:
		return -EINVAL;
	}
}

static int mma845x_read_event_value(struct iio_dev *indio_dev, const struct iio_chan_spec *chan,
				    enum iio_event_type type, enum iio_event_direction dir,
				    enum iio_event_info info, int *val, int *val2)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	int ret;

	mutex_lock(&data->lock);
	ret = mma845x_event_value(data, type == IIO_EV_TYPE_MAG && dir == IIO_EV_DIR_RISING,
				  info, val, val2);
	mutex_unlock(&data->lock);
	return ret;
}

static int mma845x_write_event_value_locked(struct mma845x_data *data, bool transient,
					    enum iio_event_info info, int val, int val2)
{
	unsigned int dr, mods, sel, step, count, us;
	int ret;

	ret = mma845x_rate_mode(data, &dr, &mods);
	if (ret)
		return ret;

	switch (info) {
	case IIO_EV_INFO_VALUE:
		if (val2 || val < 0 || val > MMA845X_THS_MAX)
			return -EINVAL;
		return mma845x_update_one(data, transient ? MMA845X_TRANSIENT_THS :
					  MMA845X_FF_MT_THS, MMA845X_THS_MAX, val);
	case IIO_EV_INFO_PERIOD:
		if (val < 0 || val2 < 0 || val > 1000)
			return -EINVAL;
		us = (unsigned int)val * MICRO + val2;
		step = mma845x_debounce_step_us[mods][dr];
		count = DIV_ROUND_CLOSEST(us, step);
		if (count > MMA845X_COUNT_MAX)
			return -EINVAL;
		ret = mma845x_update_one(data, transient ? MMA845X_TRANSIENT_COUNT :
					 MMA845X_FF_MT_COUNT, 0xff, count);
		if (!ret)
			data->period_us[transient ? 0 : 1] = us;
		return ret;
	case IIO_EV_INFO_HIGH_PASS_FILTER_3DB:
		if (!transient)
			return -EINVAL;
		if (!val && !val2)
			return mma845x_update_one(data, MMA845X_TRANSIENT_CFG,
						  MMA845X_TRANSIENT_CFG_HPF_BYP,
						  MMA845X_TRANSIENT_CFG_HPF_BYP);
		ret = mma845x_find_hpf_sel(data, val, val2, &sel);
		if (ret)
			return ret;
		{
			const struct mma845x_reg_update updates[] = {
				{ MMA845X_HP_FILTER_CUTOFF, MMA845X_HP_FILTER_SEL, sel },
				{ MMA845X_TRANSIENT_CFG, MMA845X_TRANSIENT_CFG_HPF_BYP, 0 },
			};

			return mma845x_update_config(data, updates, ARRAY_SIZE(updates));
		}
	default:
		return -EINVAL;
	}
}

static int mma845x_write_event_value(struct iio_dev *indio_dev, const struct iio_chan_spec *chan,
				     enum iio_event_type type, enum iio_event_direction dir,
				     enum iio_event_info info, int val, int val2)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	bool transient = type == IIO_EV_TYPE_MAG && dir == IIO_EV_DIR_RISING;
	unsigned int cfg;
	int ret = 0;

	mutex_lock(&data->lock);
	/*
	 * Event settings may change during capture, but the transient cut-off
	 * is SEL, which the data filter uses too: while that filter is on, a
	 * new cut-off would change the samples, as the refused data filter
	 * write would.
	 */
	if (transient && info == IIO_EV_INFO_HIGH_PASS_FILTER_3DB && (val || val2) &&
	    iio_buffer_enabled(indio_dev)) {
		ret = regmap_read(data->regmap, MMA845X_XYZ_DATA_CFG, &cfg);
		if (!ret && (cfg & MMA845X_XYZ_DATA_CFG_HPF_OUT))
			ret = -EBUSY;
	}
	if (!ret)
		ret = mma845x_write_event_value_locked(data, transient, info, val, val2);
	mutex_unlock(&data->lock);
	return ret;
}

static void mma845x_push_transient(struct iio_dev *indio_dev, unsigned int src, s64 ts)
{
	unsigned int axis;

	if (!(src & MMA845X_TRANSIENT_SRC_EA))
		return;
	/* Each axis reports in two bits: event flag above polarity. */
	for (axis = 0; axis < 3; axis++)
		if (src & BIT(2 * axis + 1))
			iio_push_event(indio_dev,
				       IIO_MOD_EVENT_CODE(IIO_ACCEL, 0, (IIO_MOD_X + axis),
							  IIO_EV_TYPE_MAG, IIO_EV_DIR_RISING),
				       ts);
}

static void mma845x_push_ff_mt(struct iio_dev *indio_dev, unsigned int src, s64 ts)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	unsigned int axis;

	if (!(src & MMA845X_FF_MT_SRC_EA))
		return;
	if (test_bit(MMA845X_EV_FREEFALL, &data->events_on)) {
		iio_push_event(indio_dev,
			       IIO_MOD_EVENT_CODE(IIO_ACCEL, 0, IIO_MOD_X_AND_Y_AND_Z,
						  IIO_EV_TYPE_MAG, IIO_EV_DIR_FALLING),
			       ts);
		return;
	}
	for (axis = 0; axis < 3; axis++)
		if (src & BIT(2 * axis + 1))
			iio_push_event(indio_dev,
				       IIO_MOD_EVENT_CODE(IIO_ACCEL, 0, (IIO_MOD_X + axis),
							  IIO_EV_TYPE_THRESH, IIO_EV_DIR_RISING),
				       ts);
}

/* Buffer */

static void mma845x_count_overrun(struct mma845x_data *data, const char *what)
{
	data->overruns++;
	dev_warn_ratelimited(data->dev, "%s: samples lost (%u overruns)\n", what, data->overruns);
}

/*
 * Reads @count samples from the FIFO. A read that ends inside a sample leaves
 * that sample in the FIFO, so a bus that splits long reads (SMBus I2C-block
 * transfers carry 32 bytes) is given whole samples at a time.
 */
static int mma845x_fifo_read(struct mma845x_data *data, unsigned int count)
{
	size_t max = regmap_get_raw_read_max(data->regmap);
	unsigned int chunk = MMA845X_FIFO_DEPTH, done, n;
	int ret;

	if (max)
		chunk = clamp_t(size_t, max / MMA845X_SAMPLE_BYTES, 1, MMA845X_FIFO_DEPTH);
	for (done = 0; done < count; done += n) {
		n = min(count - done, chunk);
		ret = regmap_noinc_read(data->regmap, MMA845X_OUT_X_MSB,
					&data->fifo_buf[done * MMA845X_SAMPLE_BYTES],
					n * MMA845X_SAMPLE_BYTES);
		if (ret)
			return ret;
	}
	return 0;
}

/*
 * Drains up to @max samples, the oldest first, and spreads their timestamps
 * at the measured sample period back from the newest sample the FIFO holds,
 * which was taken about now: a flush that takes fewer than F_CNT samples
 * stamps them as old as they are. Caller holds data->lock.
 */
static int mma845x_fifo_drain(struct iio_dev *indio_dev, unsigned int max)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	unsigned int fstatus, fill, count, dr, i;
	s64 now, period, nominal;
	int ret;

	ret = regmap_read(data->regmap, MMA845X_STATUS, &fstatus);
	if (ret)
		return ret;
	now = iio_get_time_ns(indio_dev);
	if (fstatus & MMA845X_F_STATUS_OVF)
		mma845x_count_overrun(data, "FIFO overflow");
	fill = min_t(unsigned int, fstatus & MMA845X_F_STATUS_CNT, MMA845X_FIFO_DEPTH);
	count = min(fill, max);
	if (!count)
		return 0;

	ret = mma845x_fifo_read(data, count);
	if (ret)
		return ret;

	ret = mma845x_field(data, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_DR, &dr);
	if (ret)
		return ret;
	nominal = (s64)mma845x_odr_period_us[dr] * NSEC_PER_USEC;
	period = nominal;
	if (data->fifo_last_ts) {
		/* @fill samples were taken since the last one pushed. */
		s64 measured = div_s64(now - data->fifo_last_ts, fill);

		/* A batch that waited on a delayed interrupt says nothing about the clock. */
		if (measured > nominal - nominal / 4 && measured < nominal + nominal / 4)
			period = measured;
		/* A burst after a stall must still start after the last batch ended. */
		if (now - (s64)(fill - 1) * period <= data->fifo_last_ts)
			period = measured;
	}
	for (i = 0; i < count; i++) {
		memcpy(data->scan.axes, &data->fifo_buf[i * MMA845X_SAMPLE_BYTES],
		       MMA845X_SAMPLE_BYTES);
		iio_push_to_buffers_with_ts(indio_dev, &data->scan, sizeof(data->scan),
					    now - (s64)(fill - 1 - i) * period);
	}
	data->fifo_last_ts = now - (s64)(fill - count) * period;
	return count;
}

static int mma845x_hwfifo_flush(struct iio_dev *indio_dev, unsigned int count)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	int ret = 0;

	mutex_lock(&data->lock);
	if (data->fifo_on)
		ret = mma845x_fifo_drain(indio_dev, count);
	mutex_unlock(&data->lock);
	return ret;
}

static int mma845x_hwfifo_set_watermark(struct iio_dev *indio_dev, unsigned int val)
{
	struct mma845x_data *data = iio_priv(indio_dev);

	mutex_lock(&data->lock);
	data->watermark = clamp_t(unsigned int, val, 1, MMA845X_FIFO_DEPTH);
	mutex_unlock(&data->lock);
	return 0;
}

static int mma845x_buffer_preenable(struct iio_dev *indio_dev)
{
	struct mma845x_data *data = iio_priv(indio_dev);

	/* Without a trigger the only source of samples is the FIFO watermark interrupt. */
	if (iio_device_get_current_mode(indio_dev) == INDIO_BUFFER_SOFTWARE &&
	    (!data->has_fifo || data->irq <= 0))
		return -EINVAL;
	return pm_runtime_resume_and_get(data->dev);
}

static int mma845x_buffer_postenable(struct iio_dev *indio_dev)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	struct mma845x_reg_update updates[2];
	int ret;

	if (iio_device_get_current_mode(indio_dev) != INDIO_BUFFER_SOFTWARE)
		return 0;

	mutex_lock(&data->lock);
	updates[0] = (struct mma845x_reg_update){ MMA845X_F_SETUP, 0xff,
		FIELD_PREP(MMA845X_F_SETUP_MODE, MMA845X_F_SETUP_MODE_CIRCULAR) |
		FIELD_PREP(MMA845X_F_SETUP_WMRK, data->watermark) };
	updates[1] = (struct mma845x_reg_update){ MMA845X_CTRL_REG4, MMA845X_INT_FIFO,
		MMA845X_INT_FIFO };
	data->fifo_last_ts = 0;
	data->fifo_on = true;
	ret = mma845x_update_config(data, updates, ARRAY_SIZE(updates));
	data->fifo_on = !ret;
	mma845x_stall_arm(data);
	mutex_unlock(&data->lock);
	return ret;
}

static int mma845x_buffer_predisable(struct iio_dev *indio_dev)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	const struct mma845x_reg_update updates[] = {
		{ MMA845X_CTRL_REG4, MMA845X_INT_FIFO, 0 },
		{ MMA845X_F_SETUP, 0xff, 0 },
	};
	int ret;

	if (!data->fifo_on)
		return 0;
	mutex_lock(&data->lock);
	/* What sits below the watermark would otherwise be lost with the FIFO. */
	ret = mma845x_fifo_drain(indio_dev, MMA845X_FIFO_DEPTH);
	if (ret < 0)
		dev_warn_ratelimited(data->dev, "FIFO read at disable failed: %d\n", ret);
	/* Stop draining first: after a bus error the cache, and a resync, still end it. */
	data->fifo_on = false;
	mma845x_force_config(data, updates, ARRAY_SIZE(updates));
	mma845x_stall_arm(data);
	mutex_unlock(&data->lock);
	return 0;
}

static int mma845x_buffer_postdisable(struct iio_dev *indio_dev)
{
	struct mma845x_data *data = iio_priv(indio_dev);

	pm_runtime_mark_last_busy(data->dev);
	pm_runtime_put_autosuspend(data->dev);
	return 0;
}

static const struct iio_buffer_setup_ops mma845x_buffer_ops = {
	.preenable = mma845x_buffer_preenable,
	.postenable = mma845x_buffer_postenable,
	.predisable = mma845x_buffer_predisable,
	.postdisable = mma845x_buffer_postdisable,
};

static irqreturn_t mma845x_trigger_handler(int irq, void *p)
{
	struct iio_poll_func *pf = p;
	struct iio_dev *indio_dev = pf->indio_dev;
	struct mma845x_data *data = iio_priv(indio_dev);
	/*
	 * The nested poll from our own interrupt skips the poll function's top
	 * half, and the core marks the trigger as our own only after enabling it.
	 */
	bool own = indio_dev->trig == data->drdy_trig;
	s64 ts = own ? data->irq_ts : pf->timestamp;
	u8 buf[1 + MMA845X_SAMPLE_BYTES];
	int ret;

	/* STATUS comes in the same burst and tells whether a sample was overwritten. */
	mutex_lock(&data->lock);
	ret = regmap_bulk_read(data->regmap, MMA845X_STATUS, buf, sizeof(buf));
	if (ret) {
		dev_warn_ratelimited(data->dev, "sample read failed: %d\n", ret);
	} else {
		if (own && (buf[0] & MMA845X_STATUS_ZYXOW))
			mma845x_count_overrun(data, "data-ready overrun");
		memcpy(data->scan.axes, &buf[1], MMA845X_SAMPLE_BYTES);
		iio_push_to_buffers_with_ts(indio_dev, &data->scan, sizeof(data->scan),
					    ts ?: iio_get_time_ns(indio_dev));
	}
	mutex_unlock(&data->lock);

	iio_trigger_notify_done(indio_dev->trig);
	return IRQ_HANDLED;
}

static ssize_t hwfifo_enabled_show(struct device *dev, struct device_attribute *attr, char *buf)
{
	struct mma845x_data *data = iio_priv(dev_to_iio_dev(dev));

	return sysfs_emit(buf, "%d\n", data->fifo_on);
}

static ssize_t hwfifo_watermark_show(struct device *dev, struct device_attribute *attr,
				     char *buf)
{
	struct mma845x_data *data = iio_priv(dev_to_iio_dev(dev));

	/* The FIFO has no level in use while it is off. */
	return sysfs_emit(buf, "%u\n", data->fifo_on ? data->watermark : 0);
}

static ssize_t hwfifo_watermark_min_show(struct device *dev, struct device_attribute *attr,
					 char *buf)
{
	return sysfs_emit(buf, "1\n");
}

static ssize_t hwfifo_watermark_max_show(struct device *dev, struct device_attribute *attr,
					 char *buf)
{
	return sysfs_emit(buf, "%d\n", MMA845X_FIFO_DEPTH);
}

static ssize_t overruns_show(struct device *dev, struct device_attribute *attr, char *buf)
{
	struct mma845x_data *data = iio_priv(dev_to_iio_dev(dev));

	return sysfs_emit(buf, "%u\n", data->overruns);
}

static IIO_DEVICE_ATTR_RO(hwfifo_enabled, 0);
static IIO_DEVICE_ATTR_RO(hwfifo_watermark, 0);
static IIO_DEVICE_ATTR_RO(hwfifo_watermark_min, 0);
static IIO_DEVICE_ATTR_RO(hwfifo_watermark_max, 0);
static IIO_DEVICE_ATTR_RO(overruns, 0);

static const MMA845X_BUFFER_ATTR_TYPE *mma845x_fifo_attrs[] = {
	MMA845X_BUFFER_ATTR(hwfifo_enabled),
	MMA845X_BUFFER_ATTR(hwfifo_watermark),
	MMA845X_BUFFER_ATTR(hwfifo_watermark_min),
	MMA845X_BUFFER_ATTR(hwfifo_watermark_max),
	MMA845X_BUFFER_ATTR(overruns),
	NULL
};

static const MMA845X_BUFFER_ATTR_TYPE *mma845x_buffer_attrs[] = {
	MMA845X_BUFFER_ATTR(overruns),
	NULL
};

/* Interrupts and trigger */

static int mma845x_drdy_set_state(struct iio_trigger *trig, bool state)
{
	struct iio_dev *indio_dev = iio_trigger_get_drvdata(trig);
	struct mma845x_data *data = iio_priv(indio_dev);
	const struct mma845x_reg_update enable = {
		MMA845X_CTRL_REG4, MMA845X_INT_DRDY, MMA845X_INT_DRDY };
	const struct mma845x_reg_update disable = { MMA845X_CTRL_REG4, MMA845X_INT_DRDY, 0 };
	u8 stale[MMA845X_SAMPLE_BYTES];
	int ret;

	mutex_lock(&data->lock);
	if (state) {
		/*
		 * A sample left from before would assert the line at once and
		 * enter the buffer with a time it was not taken at: drop it.
		 */
		ret = regmap_bulk_read(data->regmap, MMA845X_OUT_X_MSB, stale, sizeof(stale));
		if (ret) {
			mutex_unlock(&data->lock);
			return ret;
		}
		data->drdy_on = true;
		ret = mma845x_update_config(data, &enable, 1);
		data->drdy_on = !ret;
	} else {
		data->drdy_on = false;
		mma845x_force_config(data, &disable, 1);
		ret = 0;
	}
	mma845x_stall_arm(data);
	mutex_unlock(&data->lock);
	return ret;
}

/*
 * The core refuses a trigger change while a triggered buffer runs, but not
 * while the FIFO one does: the new trigger would only take over at the next
 * enable, and meanwhile current_trigger would name a trigger nothing uses.
 * Called with or without the core's lock, so it only looks at the mode.
 */
static int mma845x_validate_trigger(struct iio_dev *indio_dev, struct iio_trigger *trig)
{
	return iio_buffer_enabled(indio_dev) ? -EBUSY : 0;
}

static const struct iio_trigger_ops mma845x_trigger_ops = {
	.set_trigger_state = mma845x_drdy_set_state,
	.validate_device = iio_trigger_validate_own_device,
};

static irqreturn_t mma845x_irq_handler(int irq, void *private)
{
	struct iio_dev *indio_dev = private;
	struct mma845x_data *data = iio_priv(indio_dev);

	data->irq_ts = iio_get_time_ns(indio_dev);
	return IRQ_WAKE_THREAD;
}

/*
 * The line is level driven unless firmware says otherwise: a source left
 * asserted would fire again at once, so even one nobody waits for any more
 * gets its flag cleared.
 */
static void mma845x_handle_sources(struct iio_dev *indio_dev, unsigned int src)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	u8 stale[MMA845X_SAMPLE_BYTES];
	unsigned int evsrc;
	int ret;

	/* Not under data->lock: the trigger handler takes it. */
	if ((src & MMA845X_INT_DRDY) && READ_ONCE(data->drdy_on)) {
		mma845x_trigger_poll_nested(data->drdy_trig);
		src &= ~MMA845X_INT_DRDY;
	}

	mutex_lock(&data->lock);
	if (src & MMA845X_INT_FIFO) {
		if (data->fifo_on)
			ret = mma845x_fifo_drain(indio_dev, MMA845X_FIFO_DEPTH);
		else
			ret = regmap_read(data->regmap, MMA845X_STATUS, &evsrc);
		if (ret < 0)
			dev_warn_ratelimited(data->dev, "FIFO read failed: %d\n", ret);
	}
	if (src & MMA845X_INT_DRDY)
		regmap_bulk_read(data->regmap, MMA845X_OUT_X_MSB, stale, MMA845X_SAMPLE_BYTES);
	if ((src & MMA845X_INT_TRANS) &&
	    !regmap_read(data->regmap, MMA845X_TRANSIENT_SRC, &evsrc))
		mma845x_push_transient(indio_dev, evsrc, data->irq_ts);
	if ((src & MMA845X_INT_FF_MT) && !regmap_read(data->regmap, MMA845X_FF_MT_SRC, &evsrc))
		mma845x_push_ff_mt(indio_dev, evsrc, data->irq_ts);
	mutex_unlock(&data->lock);
}

/*
 * Which enabled sources the part asserts. With a single source enabled on a
 * level line of its own, INT_SOURCE cannot say more than the line did. A shared
 * line may have been another part's, and an edge line is read again until
 * INT_SOURCE is clear. Caller holds data->lock.
 */
static int mma845x_pending_sources(struct mma845x_data *data, unsigned int *src)
{
	unsigned int enabled;
	int ret;

	*src = 0;
	/* Unpowered, the part drives nothing: on a shared line it was another's. */
	if (!data->powered)
		return 0;
	/*
	 * After a failed write the part may drive a source the cache no longer
	 * enables; only the replay can quiet a level line nobody handles.
	 */
	mma845x_recover(data);

	ret = regmap_read(data->regmap, MMA845X_CTRL_REG4, &enabled);
	if (ret)
		return ret;
	if (!data->irq_shared && !data->irq_edge &&
	    (enabled == MMA845X_INT_DRDY || enabled == MMA845X_INT_FIFO)) {
		*src = enabled;
		return 0;
	}
	ret = regmap_read(data->regmap, MMA845X_INT_SOURCE, src);
	if (ret) {
		dev_warn_ratelimited(data->dev, "INT_SOURCE read failed: %d\n", ret);
		return ret;
	}
	*src &= enabled;
	return 0;
}

static irqreturn_t mma845x_irq_thread(int irq, void *private)
{
	struct iio_dev *indio_dev = private;
	struct mma845x_data *data = iio_priv(indio_dev);
	unsigned int src, round;
	bool handled = false;
	int ret;

	for (round = 0; round < MMA845X_EDGE_ROUNDS; round++) {
		mutex_lock(&data->lock);
		ret = mma845x_pending_sources(data, &src);
		mutex_unlock(&data->lock);
		if (ret || !src)
			break;
		mma845x_handle_sources(indio_dev, src);
		handled = true;
		/* A capture's interrupts coming in say the part is alive. */
		if ((src & (MMA845X_INT_FIFO | MMA845X_INT_DRDY)) &&
		    (READ_ONCE(data->fifo_on) || READ_ONCE(data->drdy_on)))
			mod_delayed_work(system_wq, &data->stall_check,
					 READ_ONCE(data->stall_timeout));
		if (!data->irq_edge)
			break;
	}
	return handled ? IRQ_HANDLED : IRQ_NONE;
}

/*
 * Picks the interrupt line and the pin it is wired to: the first pin that
 * interrupt-names lists (INT1 without names). Firmware that can map interrupts
 * by name (DT) gives that pin's line directly; otherwise the bus gives the
 * first interrupt, which is the same one.
 */
static int mma845x_find_irq(struct mma845x_data *data, int bus_irq, unsigned int *pin)
{
	bool int2 = device_property_match_string(data->dev, "interrupt-names", "INT2") == 0;
	int irq;

	*pin = int2 ? 2 : 1;
	irq = fwnode_irq_get_byname(dev_fwnode(data->dev), int2 ? "INT2" : "INT1");
	if (irq == -EPROBE_DEFER || irq > 0)
		return irq;
	return bus_irq > 0 ? bus_irq : 0;
}

static void mma845x_wakeup_off(void *dev)
{
	device_init_wakeup(dev, false);
}

static int mma845x_setup_irq(struct iio_dev *indio_dev, int irq, unsigned int pin)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	unsigned long irqflags = IRQF_ONESHOT;
	unsigned int routes = MMA845X_INT_ROUTES;
	struct device *dev = data->dev;
	unsigned int ctrl3 = 0;
	int ret;

	/* The cache must hold what the part keeps: no reserved bits. */
	if (!data->has_fifo)
		routes &= ~MMA845X_INT_FIFO;

	/* IPOL follows the active level or edge firmware gives the line. */
	switch (irq_get_trigger_type(irq)) {
	case IRQ_TYPE_NONE:
		/* No type given: ask for the level the part drives out of reset. */
		irqflags |= IRQF_TRIGGER_LOW;
		break;
	case IRQ_TYPE_LEVEL_LOW:
		break;
	case IRQ_TYPE_EDGE_FALLING:
		data->irq_edge = true;
		break;
	case IRQ_TYPE_LEVEL_HIGH:
		ctrl3 |= MMA845X_CTRL_REG3_IPOL;
		break;
	case IRQ_TYPE_EDGE_RISING:
		ctrl3 |= MMA845X_CTRL_REG3_IPOL;
		data->irq_edge = true;
		break;
	default:
		return dev_err_probe(dev, -EINVAL, "interrupt type %u: the part drives one level\n",
				     irq_get_trigger_type(irq));
	}
	/* An open-drain output may share a wired-OR line with other parts. */
	if (device_property_read_bool(dev, "drive-open-drain")) {
		ctrl3 |= MMA845X_CTRL_REG3_PP_OD;
		irqflags |= IRQF_SHARED;
		data->irq_shared = true;
	}

	/* Every source goes to the one wired pin. */
	ret = regmap_write(data->regmap, MMA845X_CTRL_REG3, ctrl3);
	if (!ret)
		ret = regmap_write(data->regmap, MMA845X_CTRL_REG5, pin == 1 ? routes : 0);
	if (ret)
		return ret;

	data->drdy_trig = devm_iio_trigger_alloc(dev, "%s-dev%d", indio_dev->name,
						 iio_device_id(indio_dev));
	if (!data->drdy_trig)
		return -ENOMEM;
	data->drdy_trig->ops = &mma845x_trigger_ops;
	iio_trigger_set_drvdata(data->drdy_trig, indio_dev);
	ret = devm_iio_trigger_register(dev, data->drdy_trig);
	if (ret)
		return ret;
	indio_dev->trig = iio_trigger_get(data->drdy_trig);

	ret = devm_request_threaded_irq(dev, irq, mma845x_irq_handler, mma845x_irq_thread,
					irqflags, dev_name(dev), indio_dev);
	if (ret)
		return dev_err_probe(dev, ret, "cannot request IRQ %d\n", irq);
	data->irq = irq;

	/* The motion and transient detectors may wake the system. */
	if (device_property_read_bool(dev, "wakeup-source")) {
		ret = device_init_wakeup(dev, true);
		if (ret)
			return ret;
		ret = devm_add_action_or_reset(dev, mma845x_wakeup_off, dev);
		if (ret)
			return ret;
	}
	return 0;
}

static int mma845x_reg_access(struct iio_dev *indio_dev, unsigned int reg,
			      unsigned int writeval, unsigned int *readval)
{
	struct mma845x_data *data = iio_priv(indio_dev);
	int ret;

	if (reg > MMA845X_MAX_REG)
		return -EINVAL;
	ret = pm_runtime_resume_and_get(data->dev);
	if (ret)
		return ret;
	mutex_lock(&data->lock);
	if (readval)
		ret = regmap_read(data->regmap, reg, readval);
	else
		ret = mma845x_update_one(data, reg, 0xff, writeval);
	mutex_unlock(&data->lock);
	pm_runtime_mark_last_busy(data->dev);
	pm_runtime_put_autosuspend(data->dev);
	return ret;
}

static const struct iio_info mma845x_info = {
	.read_raw = mma845x_read_raw,
	.read_avail = mma845x_read_avail,
	.write_raw = mma845x_write_raw,
	.write_raw_get_fmt = mma845x_write_raw_get_fmt,
	.read_event_config = mma845x_read_event_config,
	.write_event_config = mma845x_write_event_config,
	.read_event_value = mma845x_read_event_value,
	.write_event_value = mma845x_write_event_value,
	.validate_trigger = mma845x_validate_trigger,
	.hwfifo_set_watermark = mma845x_hwfifo_set_watermark,
	.hwfifo_flush_to_buffer = mma845x_hwfifo_flush,
	.debugfs_reg_access = mma845x_reg_access,
};

/* Channels */

static const struct iio_event_spec mma845x_axis_events[] = {
	{
		/* transient: high-pass filtered acceleration above a threshold */
		.type = IIO_EV_TYPE_MAG,
		.dir = IIO_EV_DIR_RISING,
		.mask_separate = BIT(IIO_EV_INFO_ENABLE),
		.mask_shared_by_type = BIT(IIO_EV_INFO_VALUE) | BIT(IIO_EV_INFO_PERIOD) |
				       BIT(IIO_EV_INFO_HIGH_PASS_FILTER_3DB),
	},
	{
		/* motion: unfiltered acceleration above a threshold */
		.type = IIO_EV_TYPE_THRESH,
		.dir = IIO_EV_DIR_RISING,
		.mask_separate = BIT(IIO_EV_INFO_ENABLE),
		.mask_shared_by_type = BIT(IIO_EV_INFO_VALUE) | BIT(IIO_EV_INFO_PERIOD),
	},
};

static const struct iio_event_spec mma845x_freefall_event[] = {
	{
		.type = IIO_EV_TYPE_MAG,
		.dir = IIO_EV_DIR_FALLING,
		.mask_separate = BIT(IIO_EV_INFO_ENABLE) | BIT(IIO_EV_INFO_VALUE) |
				 BIT(IIO_EV_INFO_PERIOD),
	},
};

#define MMA845X_INFO_SHARED \
	(BIT(IIO_CHAN_INFO_SCALE) | BIT(IIO_CHAN_INFO_SAMP_FREQ) | \
	 BIT(IIO_CHAN_INFO_OVERSAMPLING_RATIO))
#define MMA845X_INFO_AVAIL	(MMA845X_INFO_SHARED | BIT(IIO_CHAN_INFO_CALIBBIAS))
#define MMA845X_HPF_SHARED \
	(MMA845X_INFO_SHARED | BIT(IIO_CHAN_INFO_HIGH_PASS_FILTER_3DB_FREQUENCY))
#define MMA845X_HPF_AVAIL	(MMA845X_HPF_SHARED | BIT(IIO_CHAN_INFO_CALIBBIAS))

/* Samples are left-justified in 16 bits: shift is 16 - bits. */
#define MMA845X_AXIS(axis, index, bits, shift_bits, shared, avail, ev, n_ev) {	\
	.type = IIO_ACCEL,							\
	.modified = 1,								\
	.channel2 = IIO_MOD_##axis,						\
	.info_mask_separate = BIT(IIO_CHAN_INFO_RAW) | BIT(IIO_CHAN_INFO_CALIBBIAS), \
	.info_mask_shared_by_type = shared,					\
	.info_mask_shared_by_type_available = avail,				\
	.scan_index = index,							\
	.scan_type = {								\
		.sign = 's',							\
		.realbits = bits,						\
		.storagebits = 16,						\
		.shift = shift_bits,						\
		.endianness = IIO_BE,						\
	},									\
	.event_spec = ev,							\
	.num_event_specs = n_ev,						\
	.ext_info = mma845x_ext_info,						\
}

#define MMA845X_FREEFALL_CHANNEL {						\
	.type = IIO_ACCEL,							\
	.modified = 1,								\
	.channel2 = IIO_MOD_X_AND_Y_AND_Z,					\
	.scan_index = -1,							\
	.event_spec = mma845x_freefall_event,					\
	.num_event_specs = ARRAY_SIZE(mma845x_freefall_event),			\
}

/*
 * A part's channels: x, y, z at its resolution, with the high-pass data filter
 * or not, the timestamp, and the freefall channel (events only). Without an
 * interrupt line there are no events, and no freefall channel.
 */
#define MMA845X_EV_AXIS(axis, index, bits, shift_bits, shared, avail)		\
	MMA845X_AXIS(axis, index, bits, shift_bits, shared, avail,		\
		     mma845x_axis_events, ARRAY_SIZE(mma845x_axis_events))

static const struct iio_chan_spec mma8451_channels[] = {
	MMA845X_EV_AXIS(X, 0, 14, 2, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL),
	MMA845X_EV_AXIS(Y, 1, 14, 2, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL),
	MMA845X_EV_AXIS(Z, 2, 14, 2, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL),
	IIO_CHAN_SOFT_TIMESTAMP(3),
	MMA845X_FREEFALL_CHANNEL,
};

static const struct iio_chan_spec mma8451_channels_noirq[] = {
	MMA845X_AXIS(X, 0, 14, 2, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL, NULL, 0),
	MMA845X_AXIS(Y, 1, 14, 2, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL, NULL, 0),
	MMA845X_AXIS(Z, 2, 14, 2, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL, NULL, 0),
	IIO_CHAN_SOFT_TIMESTAMP(3),
};

static const struct iio_chan_spec mma8452_channels[] = {
	MMA845X_EV_AXIS(X, 0, 12, 4, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL),
	MMA845X_EV_AXIS(Y, 1, 12, 4, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL),
	MMA845X_EV_AXIS(Z, 2, 12, 4, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL),
	IIO_CHAN_SOFT_TIMESTAMP(3),
	MMA845X_FREEFALL_CHANNEL,
};

static const struct iio_chan_spec mma8452_channels_noirq[] = {
	MMA845X_AXIS(X, 0, 12, 4, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL, NULL, 0),
	MMA845X_AXIS(Y, 1, 12, 4, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL, NULL, 0),
	MMA845X_AXIS(Z, 2, 12, 4, MMA845X_HPF_SHARED, MMA845X_HPF_AVAIL, NULL, 0),
	IIO_CHAN_SOFT_TIMESTAMP(3),
};

static const struct iio_chan_spec mma8453_channels[] = {
	MMA845X_EV_AXIS(X, 0, 10, 6, MMA845X_INFO_SHARED, MMA845X_INFO_AVAIL),
	MMA845X_EV_AXIS(Y, 1, 10, 6, MMA845X_INFO_SHARED, MMA845X_INFO_AVAIL),
	MMA845X_EV_AXIS(Z, 2, 10, 6, MMA845X_INFO_SHARED, MMA845X_INFO_AVAIL),
	IIO_CHAN_SOFT_TIMESTAMP(3),
	MMA845X_FREEFALL_CHANNEL,
};

static const struct iio_chan_spec mma8453_channels_noirq[] = {
	MMA845X_AXIS(X, 0, 10, 6, MMA845X_INFO_SHARED, MMA845X_INFO_AVAIL, NULL, 0),
	MMA845X_AXIS(Y, 1, 10, 6, MMA845X_INFO_SHARED, MMA845X_INFO_AVAIL, NULL, 0),
	MMA845X_AXIS(Z, 2, 10, 6, MMA845X_INFO_SHARED, MMA845X_INFO_AVAIL, NULL, 0),
	IIO_CHAN_SOFT_TIMESTAMP(3),
};

/* Samples are always read as one X/Y/Z burst; the core picks what was asked for. */
static const unsigned long mma845x_scan_masks[] = { GENMASK(2, 0), 0 };

const struct mma845x_chip_info mma8451_chip_info = {
	.name = "mma8451",
	.who_am_i = 0x1a,
	.has_fifo = true,
	.channels = mma8451_channels,
	.num_channels = ARRAY_SIZE(mma8451_channels),
	.channels_noirq = mma8451_channels_noirq,
	.num_channels_noirq = ARRAY_SIZE(mma8451_channels_noirq),
	.scales = mma8451_scales,
	.regmap_config = &mma845x_regmap_config,
};
EXPORT_SYMBOL_NS_GPL(mma8451_chip_info, MMA845X_NS);

const struct mma845x_chip_info mma8452_chip_info = {
	.name = "mma8452",
	.who_am_i = 0x2a,
	.channels = mma8452_channels,
	.num_channels = ARRAY_SIZE(mma8452_channels),
	.channels_noirq = mma8452_channels_noirq,
	.num_channels_noirq = ARRAY_SIZE(mma8452_channels_noirq),
	.scales = mma8452_scales,
	.regmap_config = &mma845x_nofifo_regmap_config,
};
EXPORT_SYMBOL_NS_GPL(mma8452_chip_info, MMA845X_NS);

const struct mma845x_chip_info mma8453_chip_info = {
	.name = "mma8453",
	.who_am_i = 0x3a,
	.channels = mma8453_channels,
	.num_channels = ARRAY_SIZE(mma8453_channels),
	.channels_noirq = mma8453_channels_noirq,
	.num_channels_noirq = ARRAY_SIZE(mma8453_channels_noirq),
	.scales = mma8453_scales,
	.regmap_config = &mma845x_nofifo_regmap_config,
};
EXPORT_SYMBOL_NS_GPL(mma8453_chip_info, MMA845X_NS);

/* Power */

/* Not under data->lock: both works take it. */
static void mma845x_cancel_checks(struct mma845x_data *data)
{
	cancel_delayed_work_sync(&data->stall_check);
	cancel_delayed_work_sync(&data->supply_check);
}

static void mma845x_power_off(void *arg)
{
	struct mma845x_data *data = arg;

	mma845x_cancel_checks(data);
	if (!data->powered)
		return;
	regmap_clear_bits(data->regmap, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_ACTIVE);
	data->powered = false;
	regulator_bulk_disable(ARRAY_SIZE(data->supplies), data->supplies);
}

static const struct mma845x_chip_info * const mma845x_family[] = {
	&mma8451_chip_info, &mma8452_chip_info, &mma8453_chip_info,
};

/*
 * An armed event holds a runtime PM reference (mma845x_write_event_config());
 * with the device gone nothing will disarm it, so give the reference back.
 */
static void mma845x_events_release(void *arg)
{
	struct mma845x_data *data = arg;
	bool held;

	mutex_lock(&data->lock);
	held = data->events_on;
	data->events_on = 0;
	mutex_unlock(&data->lock);
	if (held)
		pm_runtime_put_noidle(data->dev);
}

static int mma845x_check_who_am_i(struct mma845x_data *data)
{
	unsigned int id = 0, i;
	int ret = 0, poll;

	/* Just powered: give the part its boot time before giving up on it. */
	for (poll = 0; poll < MMA845X_RESET_POLLS; poll++) {
		ret = regmap_read(data->regmap, MMA845X_WHO_AM_I, &id);
		if (!ret)
			break;
		usleep_range(1000, 1500);
	}
	if (ret)
		return dev_err_probe(data->dev, ret, "cannot read WHO_AM_I\n");
	data->has_fifo = data->chip->has_fifo;
	if (id == data->chip->who_am_i)
		return 0;
	/*
	 * Firmware may name this part as a fallback for a newer one: trust the
	 * compatible, and say what the part answered. A sibling without the
	 * FIFO would never raise its interrupt, nor keep F_SETUP.
	 */
	dev_warn(data->dev, "WHO_AM_I is 0x%02x, not %s's 0x%02x: going on as %s\n",
		 id, data->chip->name, data->chip->who_am_i, data->chip->name);
	for (i = 0; i < ARRAY_SIZE(mma845x_family); i++)
		if (id == mma845x_family[i]->who_am_i && !mma845x_family[i]->has_fifo)
			data->has_fifo = false;
	return 0;
}

static int mma845x_init_config(struct mma845x_data *data)
{
	const struct reg_sequence init[] = {
		{ MMA845X_XYZ_DATA_CFG, 0 },
		{ MMA845X_CTRL_REG2, FIELD_PREP(MMA845X_CTRL_REG2_MODS, MMA845X_MODS_NORMAL) },
		{ MMA845X_CTRL_REG4, 0 },
		{ MMA845X_CTRL_REG1, FIELD_PREP(MMA845X_CTRL_REG1_DR, MMA845X_DEFAULT_DR) },
	};

	return regmap_multi_reg_write(data->regmap, init, ARRAY_SIZE(init));
}

static int mma845x_runtime_suspend(struct device *dev)
{
	struct mma845x_data *data = iio_priv(dev_get_drvdata(dev));
	int ret;

	mutex_lock(&data->lock);
	/* The supplies go off next, so a failed standby write costs nothing. */
	ret = regmap_clear_bits(data->regmap, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_ACTIVE);
	if (ret)
		dev_dbg(dev, "standby before suspend failed: %d\n", ret);
	regcache_cache_only(data->regmap, true);
	data->powered = false;
	mutex_unlock(&data->lock);

	/*
	 * Not under data->lock: the regulator core's list lock, which
	 * regulator_unregister() holds while it flushes runtime PM work, then
	 * never orders against ours. The state above already says unpowered,
	 * so nothing done meanwhile under data->lock touches the part.
	 */
	ret = regulator_bulk_disable(ARRAY_SIZE(data->supplies), data->supplies);
	if (!ret)
		return 0;

	/*
	 * The part kept its supplies, so it goes on measuring. Any error but
	 * -EAGAIN or -EBUSY would stay in the PM core and fail every later
	 * resume; -EAGAIN leaves the device active for the next try.
	 */
	dev_warn(dev, "supplies stay on (%d): not suspended\n", ret);
	mutex_lock(&data->lock);
	regcache_cache_only(data->regmap, false);
	data->powered = true;
	data->resync_needed = true;
	ret = mma845x_recover(data);
	mutex_unlock(&data->lock);
	if (ret)
		dev_dbg(dev, "restart after the failed suspend: %d\n", ret);
	return -EAGAIN;
}

static int mma845x_runtime_resume(struct device *dev)
{
	struct mma845x_data *data = iio_priv(dev_get_drvdata(dev));
	int ret;

	/* Outside data->lock, as in mma845x_runtime_suspend(). */
	ret = regulator_bulk_enable(ARRAY_SIZE(data->supplies), data->supplies);
	if (ret)
		return ret;
	usleep_range(MMA845X_BOOT_US, 2 * MMA845X_BOOT_US);

	mutex_lock(&data->lock);
	regcache_cache_only(data->regmap, false);
	data->powered = true;

	/*
	 * The supplies may be shared or always on, so the part may have kept
	 * power: reset it, so that only the registers that differ from their
	 * defaults need a write. Errors stay for the next access to retry.
	 */
	ret = mma845x_soft_reset(data);
	if (!ret) {
		regcache_mark_dirty(data->regmap);
		ret = regcache_sync(data->regmap);
	}
	if (!ret)
		ret = regmap_set_bits(data->regmap, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_ACTIVE);
	data->resync_needed = ret != 0;
	mma845x_stall_arm(data);
	mutex_unlock(&data->lock);
	return 0;
}

/*
 * System sleep: with an event armed and the device allowed to wake the system,
 * the part stays powered and measuring, its data interrupts masked, and its
 * line becomes a wake-up interrupt. Otherwise the part is powered down as in
 * runtime suspend. The line is left enabled, since it may be shared, and the PM
 * core suspends device interrupts by itself: a handler that comes meanwhile
 * finds the part unpowered and leaves the line to the others.
 */
static int mma845x_suspend(struct device *dev)
{
	struct mma845x_data *data = iio_priv(dev_get_drvdata(dev));
	int ret;

	if (data->irq <= 0)
		return pm_runtime_force_suspend(dev);

	mutex_lock(&data->lock);
	data->wake_armed = device_may_wakeup(dev) && data->events_on && data->powered;
	if (data->wake_armed) {
		ret = regmap_read(data->regmap, MMA845X_CTRL_REG4, &data->sleep_int_data);
		data->sleep_int_data &= MMA845X_INT_FIFO | MMA845X_INT_DRDY;
		if (!ret)
			ret = mma845x_update_one(data, MMA845X_CTRL_REG4,
						 MMA845X_INT_FIFO | MMA845X_INT_DRDY, 0);
		if (!ret) {
			ret = enable_irq_wake(data->irq);
			/* Sleeping unpowered instead: the data sources come back with resume. */
			if (ret)
				mma845x_update_one(data, MMA845X_CTRL_REG4,
						   MMA845X_INT_FIFO | MMA845X_INT_DRDY,
						   data->sleep_int_data);
		}
		data->wake_armed = !ret;
	}
	mutex_unlock(&data->lock);
	if (data->wake_armed) {
		/* The bus sleeps too: nothing may reach for it before resume checks the part. */
		mma845x_cancel_checks(data);
		return 0;
	}

	ret = pm_runtime_force_suspend(dev);
	/* A handler still running found the part powered: let it finish. */
	synchronize_irq(data->irq);
	return ret;
}

static int mma845x_resume(struct device *dev)
{
	struct mma845x_data *data = iio_priv(dev_get_drvdata(dev));
	int ret;

	if (data->irq <= 0)
		return pm_runtime_force_resume(dev);

	if (data->wake_armed) {
		disable_irq_wake(data->irq);
		mutex_lock(&data->lock);
		data->wake_armed = false;
		/* A supply fault during the sleep went unchecked. */
		ret = mma845x_replay_if_lost(data);
		if (ret >= 0)
			ret = mma845x_update_one(data, MMA845X_CTRL_REG4,
						 MMA845X_INT_FIFO | MMA845X_INT_DRDY,
						 data->sleep_int_data);
		mma845x_stall_arm(data);
		mutex_unlock(&data->lock);
		return ret;
	}

	return pm_runtime_force_resume(dev);
}

/*
 * Spelt out: before 6.3 the EXPORT_*_RUNTIME_DEV_PM_OPS() helpers leave out the
 * system sleep callbacks.
 */
EXPORT_NS_GPL_DEV_PM_OPS(mma845x_pm_ops, IIO_MMA845X) = {
	SYSTEM_SLEEP_PM_OPS(mma845x_suspend, mma845x_resume)
	RUNTIME_PM_OPS(mma845x_runtime_suspend, mma845x_runtime_resume, NULL)
};

/* Probe */

int mma845x_core_probe(struct device *dev, struct regmap *regmap,
		       const struct mma845x_chip_info *chip, int bus_irq)
{
	struct mma845x_data *data;
	struct iio_dev *indio_dev;
	unsigned int pin, i;
	int irq, ret;
	bool fifo;

	indio_dev = devm_iio_device_alloc(dev, sizeof(*data));
	if (!indio_dev)
		return -ENOMEM;
	data = iio_priv(indio_dev);
	data->dev = dev;
	data->regmap = regmap;
	data->chip = chip;
	data->watermark = MMA845X_FIFO_DEPTH / 2;
	mutex_init(&data->lock);
	INIT_DELAYED_WORK(&data->stall_check, mma845x_stall_work);
	INIT_DELAYED_WORK(&data->supply_check, mma845x_supply_work);
	dev_set_drvdata(dev, indio_dev);
	mma845x_build_avail(data);

	data->scales = chip->scales;

	for (i = 0; i < ARRAY_SIZE(mma845x_supply_names); i++)
		data->supplies[i].supply = mma845x_supply_names[i];
	ret = devm_regulator_bulk_get(dev, ARRAY_SIZE(data->supplies), data->supplies);
	if (ret)
		return dev_err_probe(dev, ret, "cannot get supplies\n");
	ret = regulator_bulk_enable(ARRAY_SIZE(data->supplies), data->supplies);
	if (ret)
		return dev_err_probe(dev, ret, "cannot enable supplies\n");
	data->powered = true;
	ret = devm_add_action_or_reset(dev, mma845x_power_off, data);
	if (ret)
		return ret;
	/* After mma845x_power_off(), so that it is gone before that cancels its work. */
	for (i = 0; i < ARRAY_SIZE(data->supplies); i++) {
		data->supply_nb[i].data = data;
		data->supply_nb[i].nb.notifier_call = mma845x_supply_event;
		ret = devm_regulator_register_notifier(data->supplies[i].consumer,
						       &data->supply_nb[i].nb);
		if (ret)
			return dev_err_probe(dev, ret, "cannot watch supply %s\n",
					     data->supplies[i].supply);
	}
	usleep_range(MMA845X_BOOT_US, 2 * MMA845X_BOOT_US);

	ret = mma845x_check_who_am_i(data);
	if (ret)
		return ret;
	ret = mma845x_soft_reset(data);
	if (ret)
		return ret;
	ret = mma845x_init_config(data);
	if (ret)
		return dev_err_probe(dev, ret, "cannot configure the part\n");

	ret = iio_read_mount_matrix(dev, &data->orientation);
	if (ret)
		return dev_err_probe(dev, ret, "invalid mount-matrix\n");

	indio_dev->name = chip->name;
	indio_dev->info = &mma845x_info;
	indio_dev->modes = INDIO_DIRECT_MODE;
	indio_dev->available_scan_masks = mma845x_scan_masks;

	irq = mma845x_find_irq(data, bus_irq, &pin);
	if (irq < 0)
		return dev_err_probe(dev, irq, "cannot get the interrupt\n");
	if (irq) {
		ret = mma845x_setup_irq(indio_dev, irq, pin);
		if (ret)
			return ret;
		indio_dev->channels = chip->channels;
		indio_dev->num_channels = chip->num_channels;
	} else {
		/* No interrupt line: no events, and samples only from other triggers. */
		indio_dev->channels = chip->channels_noirq;
		indio_dev->num_channels = chip->num_channels_noirq;
	}

	fifo = data->has_fifo && irq;
	ret = devm_iio_triggered_buffer_setup_ext(dev, indio_dev, iio_pollfunc_store_time,
						  mma845x_trigger_handler,
						  IIO_BUFFER_DIRECTION_IN, &mma845x_buffer_ops,
						  fifo ? mma845x_fifo_attrs : mma845x_buffer_attrs);
	if (ret)
		return ret;
	/* Buffer enabled without a trigger: the FIFO watermark interrupt feeds it. */
	if (fifo)
		indio_dev->modes |= INDIO_BUFFER_SOFTWARE;

	ret = regmap_set_bits(regmap, MMA845X_CTRL_REG1, MMA845X_CTRL_REG1_ACTIVE);
	if (ret)
		return ret;

	pm_runtime_set_autosuspend_delay(dev, MMA845X_AUTOSUSPEND_MS);
	pm_runtime_use_autosuspend(dev);
	ret = pm_runtime_set_active(dev);
	if (ret)
		return ret;
	ret = devm_pm_runtime_enable(dev);
	if (ret)
		return ret;
	ret = devm_add_action_or_reset(dev, mma845x_events_release, data);
	if (ret)
		return ret;

	return devm_iio_device_register(dev, indio_dev);
}
EXPORT_SYMBOL_NS_GPL(mma845x_core_probe, MMA845X_NS);

MODULE_DESCRIPTION("NXP MMA8451Q/MMA8452Q/MMA8453Q accelerometer core driver");
MODULE_LICENSE("GPL");
MODULE_VERSION(MMA845X_VERSION);
