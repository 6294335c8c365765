/* SPDX-License-Identifier: GPL-2.0 */
/*
 * NXP MMA8451Q/MMA8452Q/MMA8453Q 3-axis accelerometer: interface between the
 * bus-independent core and the bus glue.
 */
#ifndef _MMA845X_H_
#define _MMA845X_H_

#include <linux/types.h>

struct device;
struct regmap;
struct regmap_config;

/**
 * struct mma845x_chip_info - what differs between the parts
 * @name:		part name, also the IIO device name
 * @who_am_i:		expected content of WHO_AM_I
 * @resolution:		significant bits in each OUT_x sample
 * @has_fifo:		the part has the 32-sample FIFO (F_SETUP)
 * @has_hpf_data:	HPF_OUT may route high-pass data to the outputs
 * @regmap_config:	register map, which differs where the FIFO registers are
 */
struct mma845x_chip_info {
	const char *name;
	u8 who_am_i;
	u8 resolution;
	bool has_fifo;
	bool has_hpf_data;
	const struct regmap_config *regmap_config;
};

extern const struct mma845x_chip_info mma8451_chip_info;
extern const struct mma845x_chip_info mma8452_chip_info;
extern const struct mma845x_chip_info mma8453_chip_info;
extern const struct dev_pm_ops mma845x_pm_ops;

int mma845x_core_probe(struct device *dev, struct regmap *regmap,
		       const struct mma845x_chip_info *chip, int irq);

#endif /* _MMA845X_H_ */
