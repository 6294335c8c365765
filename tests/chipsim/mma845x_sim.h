/* SPDX-License-Identifier: GPL-2.0 */
/*
 * Simulated NXP MMA8451Q/8452Q/8453Q accelerometers on a virtual I2C bus.
 * Shared declarations of the model's parts (bus, register model, interrupt
 * lines, debugfs). Documentation/chip-model.md describes the behaviour.
 */
#ifndef MMA845X_SIM_H
#define MMA845X_SIM_H

#include <linux/device.h>
#include <linux/hrtimer.h>
#include <linux/i2c.h>
#include <linux/irq_work.h>
#include <linux/property.h>
#include <linux/regulator/driver.h>
#include <linux/regulator/machine.h>
#include <linux/spinlock.h>
#include <linux/types.h>

#define SIM_MAX_PARTS		4
#define SIM_NUM_REGS		0x32
#define SIM_FIFO_DEPTH		32
#define SIM_AXES		3
#define SIM_PINS		2

/*
 * How long the part stays deaf after a software reset, by default. The
 * datasheet gives no exact figure; the model takes about 1 ms and the
 * reset_busy_us module parameter overrides it.
 */
#define SIM_RESET_BUSY_US	1000
extern unsigned int sim_reset_busy_us;
extern int sim_nak_errno;

/*
 * A level line that fires this many times in a row without once going inactive is
 * a storm. A count of fires, not a rate: a slow guest (TCG on a loaded host) storms
 * as surely as a fast one, only later.
 */
#define SIM_STORM_FIRES		2000

/* Register addresses, as in mma845x-facts.md */
#define SIM_REG_STATUS		0x00
#define SIM_REG_OUT_X_MSB	0x01
#define SIM_REG_OUT_X_LSB	0x02
#define SIM_REG_OUT_Y_MSB	0x03
#define SIM_REG_OUT_Y_LSB	0x04
#define SIM_REG_OUT_Z_MSB	0x05
#define SIM_REG_OUT_Z_LSB	0x06
#define SIM_REG_F_SETUP		0x09
#define SIM_REG_TRIG_CFG	0x0a
#define SIM_REG_SYSMOD		0x0b
#define SIM_REG_INT_SOURCE	0x0c
#define SIM_REG_WHO_AM_I	0x0d
#define SIM_REG_XYZ_DATA_CFG	0x0e
#define SIM_REG_HP_FILTER_CUTOFF 0x0f
#define SIM_REG_PL_STATUS	0x10
#define SIM_REG_PL_CFG		0x11
#define SIM_REG_PL_BF_ZCOMP	0x13
#define SIM_REG_P_L_THS		0x14
#define SIM_REG_FF_MT_CFG	0x15
#define SIM_REG_FF_MT_SRC	0x16
#define SIM_REG_FF_MT_THS	0x17
#define SIM_REG_FF_MT_COUNT	0x18
#define SIM_REG_TRANSIENT_CFG	0x1d
#define SIM_REG_TRANSIENT_SRC	0x1e
#define SIM_REG_TRANSIENT_THS	0x1f
#define SIM_REG_TRANSIENT_COUNT	0x20
#define SIM_REG_PULSE_SRC	0x22
#define SIM_REG_CTRL1		0x2a
#define SIM_REG_CTRL2		0x2b
#define SIM_REG_CTRL3		0x2c
#define SIM_REG_CTRL4		0x2d
#define SIM_REG_CTRL5		0x2e
#define SIM_REG_OFF_X		0x2f
#define SIM_REG_OFF_Z		0x31

#define SIM_STATUS_ZYXOW	BIT(7)
#define SIM_STATUS_ZYXDR	BIT(3)
#define SIM_F_STATUS_OVF	BIT(7)
#define SIM_F_STATUS_WMRK	BIT(6)
#define SIM_F_MODE_SHIFT	6
#define SIM_F_WMRK_MASK		0x3f
#define SIM_F_MODE_OFF		0
#define SIM_F_MODE_CIRCULAR	1
#define SIM_F_MODE_FILL		2
#define SIM_F_MODE_TRIGGER	3

#define SIM_INT_FIFO		BIT(6)
#define SIM_INT_TRANS		BIT(5)
#define SIM_INT_FF_MT		BIT(2)
#define SIM_INT_DRDY		BIT(0)

#define SIM_CFG_FS_MASK		0x03
#define SIM_CFG_HPF_OUT		BIT(4)
#define SIM_HPF_SEL_MASK	0x03

#define SIM_CTRL1_DR_SHIFT	3
#define SIM_CTRL1_DR_MASK	(7 << SIM_CTRL1_DR_SHIFT)
#define SIM_CTRL1_LNOISE	BIT(2)
#define SIM_CTRL1_F_READ	BIT(1)
#define SIM_CTRL1_ACTIVE	BIT(0)
#define SIM_CTRL2_RST		BIT(6)
#define SIM_CTRL2_MODS_MASK	0x03
#define SIM_CTRL3_IPOL		BIT(1)
#define SIM_CTRL3_PP_OD		BIT(0)

#define SIM_FF_MT_ELE		BIT(7)
#define SIM_FF_MT_OAE		BIT(6)
#define SIM_FF_MT_EN_SHIFT	3
#define SIM_SRC_EA_FF_MT	BIT(7)
#define SIM_TRANS_ELE		BIT(4)
#define SIM_TRANS_EN_SHIFT	1
#define SIM_TRANS_HPF_BYP	BIT(0)
#define SIM_SRC_EA_TRANS	BIT(6)
#define SIM_THS_DBCNTM		BIT(7)
#define SIM_THS_MASK		0x7f

/* Threshold step of FF_MT_THS and TRANSIENT_THS: 0.063 g per LSB. */
#define SIM_THS_STEP_UG		63000

/* One OFF_X/Y/Z LSB is exactly 1/512 g: 1953125 ng. */
#define SIM_OFF_LSB_NG		1953125LL
#define SIM_NG_PER_G		1000000000LL

enum sim_counter_id {
	SIM_CNT_TRANSFERS,
	SIM_CNT_BYTES_READ,
	SIM_CNT_BYTES_WRITTEN,
	SIM_CNT_IRQS_INT1,
	SIM_CNT_IRQS_INT2,
	SIM_CNT_ACTIVE_WRITE_VIOLATIONS,
	SIM_CNT_SAMPLES_GENERATED,
	SIM_CNT_SAMPLES_OVERWRITTEN,
	SIM_CNT_FAULTS_INJECTED,
	SIM_CNT_RESETS,
	SIM_CNT_POWER_CYCLES,
	SIM_CNT_IRQ_STORMS,
	SIM_CNT_IRQ_IDLE_ACTIVE,
	SIM_CNT_IRQ_TEST_HANDLED,
	SIM_CNT_SAMPLES_SLIPPED,
	SIM_CNT_IRQ_WAKE_ENABLES,
	SIM_CNT_IRQ_WAKE_DISABLES,
	SIM_CNT_IRQ_LINE_CONTENTION,
	SIM_CNT_IRQ_WHILE_MASKED,
	SIM_CNT_IRQ_LEFT_ASSERTED,
	SIM_CNT_SAMPLES_UNREAD,
	SIM_CNT_SAMPLES_UNWATCHED,
	SIM_CNT_NUM
};

extern const char *const sim_counter_names[SIM_CNT_NUM];

struct sim_part_info {
	unsigned int id;
	const char *name;
	u8 who_am_i;
	u8 data_bits;
	bool has_fifo;
	bool has_hpf_out;
};

struct sim_part;

struct sim_dbg_file {
	struct sim_part *part;
	const void *attr;
};

#define SIM_DBG_FILES		24

/* What a pin does to its line: nothing (high impedance), drive high or low. */
enum sim_drive {
	SIM_DRIVE_NONE,
	SIM_DRIVE_HIGH,
	SIM_DRIVE_LOW,
};

struct sim_line;

struct sim_pin {
	struct sim_part *part;
	unsigned int index;		/* 0 = INT1, 1 = INT2 */
	bool wired;
	irq_hw_number_t hwirq;		/* the line of the model's interrupt controller */
	struct sim_line *line;		/* the line it is wired to, NULL if not wired */
	bool test_requested;		/* under sim_irq_test_lock */
	/* under the bus's line_lock */
	enum sim_drive drive;
	bool asserted;
	u64 counters[SIM_CNT_NUM];	/* line events, added to the part's */
};

/* The most pins a bus has, so the most lines that may be in use. */
#define SIM_MAX_LINES		(SIM_MAX_PARTS * SIM_PINS)

/*
 * A line (hwirq) of the model's interrupt controller: a wire with a pull-up
 * that one or more pins drive, and what the host programmed for it. Every
 * field but the constant ones is under the bus's line_lock.
 */
struct sim_line {
	struct sim_bus *bus;
	irq_hw_number_t hwirq;
	unsigned int virq;
	unsigned int num_pins;
	struct sim_pin *pins[SIM_MAX_LINES];
	unsigned int trigger;		/* IRQ_TYPE_* the host programmed */
	bool in_use;			/* requested (irq_request_resources) */
	bool masked;
	bool level_high;		/* electrical level the host sees */
	bool edge_pending;
	bool idle_active;
	bool contention;
	bool delivering;		/* inside generic_handle_irq_safe() */
	bool flow_masked;		/* masked while delivering a level */
	bool storm_hold;
	unsigned int storm_fires;	/* level fires since the line was last inactive */
};

struct sim_rng {
	u64 s[4];
};

/*
 * Bus trouble that the next write of one register opens, in the model, so a test can
 * land it between two writes of one procedure however late its shell gets to run.
 */
struct sim_write_window {
	bool armed;
	u8 reg;
	u32 ms;
	ktime_t until;
};

struct sim_part {
	struct sim_bus *bus;
	unsigned int index;
	const struct sim_part_info *info;
	u16 addr;
	unsigned int int_pins;		/* bit 0: INT1 wired, bit 1: INT2 wired */
	raw_spinlock_t lock;		/* guards everything below; irq_chip callbacks take it */

	u8 regs[SIM_NUM_REGS];
	u8 ptr;				/* register address pointer */
	s16 out[SIM_AXES];		/* latest sample, left-justified */
	s16 latch[SIM_AXES];		/* sample captured by an MSB read */
	u8 status;			/* STATUS in non-FIFO mode */
	s16 fifo[SIM_FIFO_DEPTH][SIM_AXES];
	unsigned int fifo_head, fifo_count;
	bool fifo_ovf, src_fifo;
	unsigned int ff_mt_debounce, trans_debounce;

	/* high-pass filter state, nano-g */
	bool hpf_primed;
	s64 hpf_prev_in[SIM_AXES];
	s64 hpf_out[SIM_AXES];
	u64 sample_index;
	u64 vib_phase_num;

	/* physical truth */
	s32 grav_ug[SIM_AXES];
	s32 bias_ug[SIM_AXES];
	s32 gain_ppm[SIM_AXES];
	s32 cross_ppm[6];		/* xy xz yx yz zx zy */
	u32 noise_ug_rthz[2];		/* normal, LNOISE */
	u32 vib_amp_ug, vib_freq_mhz;
	u64 seed;
	struct sim_rng noise_rng, fault_rng;

	/* power and bus faults */
	bool supply_on[2];		/* vdd, vddio */
	bool supply_fail_disable;	/* a disable of either fails with -EIO */
	ktime_t deaf_until;
	ktime_t stuck_until;
	u32 fail_nth, fail_rate_ppm, fail_errno;
	/* fail_after_write: transfers fail in the window */
	struct sim_write_window fail_window;
	/* stall_after_write: transfers wait until the window ends, then go through */
	struct sim_write_window stall_window;

	u64 counters[SIM_CNT_NUM];
	u64 reg_writes[SIM_NUM_REGS];

	struct hrtimer timer;
	bool dying;

	struct sim_pin pins[SIM_PINS];
	unsigned int test_trigger;
	unsigned int test_hold_ms;	/* the irq_test thread sleeps this long */

	/* host-side objects */
	struct i2c_client *client;
	char client_name[32];
	struct software_node swnode;
	char swnode_name[24];
	struct property_entry props[6];
	const char *irq_names[SIM_PINS];
	bool swnode_registered;
	struct regulator_desc rdesc[2];
	struct regulator_init_data rinit[2];
	struct regulator_consumer_supply rsupply[2];
	char rname[2][32];
	struct regulator_dev *rdev[2];
	struct sim_rail *rail[2];		/* device-tree mode: NULL is always on */
	struct device_node *np;			/* device-tree mode: the client's node */
	struct regulator *test_supply[2];	/* the supply_test consumer */
	bool test_supply_on[2];
	struct dentry *dbg_dir;
	struct sim_dbg_file dbg_files[SIM_DBG_FILES];
};

/* Device-tree mode: a supply rail of the simulated board, shared by parts. */
#define SIM_MAX_RAILS		4

struct sim_rail {
	struct sim_bus *bus;
	struct device_node *np;
	struct regulator_desc desc;
	struct regulator_dev *rdev;
	bool on;
	u64 enables, disables;
};

/* Device-tree mode: lines of the model's interrupt controller. */
#define SIM_OF_IRQ_LINES	64

struct sim_bus {
	struct device *root;
	bool from_dt;			/* built from a device-tree node, not parameters */
	struct i2c_adapter adap;
	bool adap_added;
	struct fwnode_handle *irq_fwnode;	/* the domain's: named, or the DT node's */
	unsigned int irq_lines;
	struct sim_rail rails[SIM_MAX_RAILS];
	unsigned int num_rails;
	struct irq_domain *irq_domain;
	struct irq_work irq_work;
	/* inside a part's lock when both are taken */
	raw_spinlock_t line_lock;
	unsigned int num_lines;
	struct sim_line lines[SIM_MAX_LINES];
	struct dentry *dbg_root;
	unsigned int num_parts;
	struct sim_part parts[SIM_MAX_PARTS];
};

/* sim_main.c */
int sim_add_adapter(struct sim_bus *bus, struct device_node *of_node);
const struct sim_part_info *sim_info_by_compatible(const struct device_node *np);
bool sim_params_describe_parts(void);
u64 sim_load_seed(void);
void sim_supply_changed(struct sim_part *part, bool was_powered);
void sim_teardown(struct sim_bus *bus);

/* sim_of.c: the model as a platform device from the device tree */
#if IS_ENABLED(CONFIG_OF)
bool sim_of_board_present(void);
int sim_of_register(void);
void sim_of_unregister(void);
void sim_of_rails_unregister(struct sim_bus *bus);
#else
static inline bool sim_of_board_present(void) { return false; }
static inline int sim_of_register(void) { return -ENODEV; }
static inline void sim_of_unregister(void) { }
static inline void sim_of_rails_unregister(struct sim_bus *bus) { }
#endif

/* sim_model.c */
void sim_part_init_state(struct sim_part *part, u64 seed);
void sim_power_on_reset(struct sim_part *part);
void sim_set_seed(struct sim_part *part, u64 seed);
bool sim_powered(struct sim_part *part);
u8 sim_peek_reg(struct sim_part *part, u8 reg);
u8 sim_read_reg(struct sim_part *part, u8 reg);
int sim_write_reg(struct sim_part *part, u8 reg, u8 val);
u8 sim_next_read_addr(struct sim_part *part, u8 reg);
u64 sim_rng_next(struct sim_rng *rng);
void sim_timer_init(struct sim_part *part);
void sim_timer_stop_sync(struct sim_part *part);
s64 sim_truth_offset_ng(struct sim_part *part, unsigned int axis);

/* sim_irq.c */
int sim_irq_setup(struct sim_bus *bus);
void sim_irq_teardown(struct sim_bus *bus);
void sim_update_lines(struct sim_part *part);
void sim_clear_pin_state(struct sim_part *part);
int sim_irq_test_set(struct sim_part *part, unsigned int trigger);
unsigned int sim_pin_virq(const struct sim_pin *pin);
void sim_pin_counters(struct sim_part *part, u64 *c, bool reset);
void sim_irq_debugfs_init(struct sim_bus *bus);

/* sim_debugfs.c */
void sim_rail_lockdep_class(struct regulator_dev *rdev);
void sim_debugfs_init(struct sim_bus *bus);
void sim_debugfs_exit(struct sim_bus *bus);

static inline bool sim_active(const struct sim_part *part)
{
	return part->regs[SIM_REG_CTRL1] & SIM_CTRL1_ACTIVE;
}

static inline bool sim_fifo_on(const struct sim_part *part)
{
	return part->info->has_fifo &&
	       (part->regs[SIM_REG_F_SETUP] >> SIM_F_MODE_SHIFT);
}

#endif /* MMA845X_SIM_H */
