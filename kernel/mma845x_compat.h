/* SPDX-License-Identifier: GPL-2.0 */
/*
 * The few kernel interfaces the driver uses that changed between the 6.1 and
 * 6.12 kernels it is built for. Kbuild probes the headers for each one and
 * defines the MMA845X_HAVE_* flags, so no version numbers appear here.
 */
#ifndef _MMA845X_COMPAT_H_
#define _MMA845X_COMPAT_H_

/* Before 6.3 the one-argument i2c probe was called probe_new. */
#ifdef MMA845X_HAVE_I2C_PROBE_NEW
#define MMA845X_I2C_PROBE	probe_new
#else
#define MMA845X_I2C_PROBE	probe
#endif

/* 6.4 added the maple tree register cache. */
#ifdef MMA845X_HAVE_REGCACHE_MAPLE
#define MMA845X_REGCACHE	REGCACHE_MAPLE
#else
#define MMA845X_REGCACHE	REGCACHE_RBTREE
#endif

/* 6.4 renamed iio_trigger_poll_chained(). */
#ifdef MMA845X_HAVE_TRIGGER_POLL_NESTED
#define mma845x_trigger_poll_nested	iio_trigger_poll_nested
#else
#define mma845x_trigger_poll_nested	iio_trigger_poll_chained
#endif

/* 6.2 changed extra buffer attributes from struct attribute to iio_dev_attr. */
#ifdef MMA845X_HAVE_BUFFER_IIO_DEV_ATTR
#define MMA845X_BUFFER_ATTR_TYPE	struct iio_dev_attr
#define MMA845X_BUFFER_ATTR(name)	(&iio_dev_attr_##name)
#else
#define MMA845X_BUFFER_ATTR_TYPE	struct attribute
#define MMA845X_BUFFER_ATTR(name)	(&iio_dev_attr_##name.dev_attr.attr)
#endif

#endif /* _MMA845X_COMPAT_H_ */
