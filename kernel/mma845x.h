/* SPDX-License-Identifier: GPL-2.0 */
/*
 * NXP MMA8451Q/MMA8452Q/MMA8453Q 3-axis accelerometer: interface between the
 * bus-independent core and the bus glue.
 */
#ifndef _MMA845X_H_
#define _MMA845X_H_

#include <linux/types.h>

struct device;
struct iio_chan_spec;
struct regmap;
struct regmap_config;

/**
 * struct mma845x_chip_info - what differs between the parts
 * @name:		part name, also the IIO device name
 * @who_am_i:		expected content of WHO_AM_I
 * @has_fifo:		the part has the 32-sample FIFO (F_SETUP)
 * @channels:		IIO channels at the part's resolution, with its events
 * @num_channels:	number of @channels
 * @channels_noirq:	the same without events, for a part with no interrupt line
 * @num_channels_noirq:	number of @channels_noirq
 * @scales:		m/s^2 per count (integer, nano) at 2, 4 and 8 g
 * @regmap_config:	register map, which differs where the FIFO registers are
 */
struct mma845x_chip_info {
	const char *name;
	u8 who_am_i;
	bool has_fifo;
	const struct iio_chan_spec *channels;
	unsigned int num_channels;
	const struct iio_chan_spec *channels_noirq;
	unsigned int num_channels_noirq;
	const int (*scales)[2];
	const struct regmap_config *regmap_config;
};

extern const struct mma845x_chip_info mma8451_chip_info;
extern const struct mma845x_chip_info mma8452_chip_info;
extern const struct mma845x_chip_info mma8453_chip_info;
extern const struct dev_pm_ops mma845x_pm_ops;

int mma845x_core_probe(struct device *dev, struct regmap *regmap,
		       const struct mma845x_chip_info *chip, int irq);

#endif /* _MMA845X_H_ */
