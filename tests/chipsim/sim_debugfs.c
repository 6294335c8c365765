// SPDX-License-Identifier: GPL-2.0
/*
 * debugfs face of the model: /sys/kernel/debug/mma845x_sim/<index>/.
 * Every write parses completely before it changes anything.
 */
#include <linux/debugfs.h>
#include <linux/interrupt.h>
#include <linux/irq.h>
#include <linux/kernel.h>
#include <linux/mutex.h>
#include <linux/regulator/consumer.h>
#include <linux/regulator/driver.h>
#include <linux/seq_file.h>
#include <linux/string.h>
#include <linux/uaccess.h>

#include "mma845x_sim.h"

struct sim_dbg_attr {
	const char *name;
	umode_t mode;
	void (*show)(struct sim_part *part, struct seq_file *s);
	int (*store)(struct sim_part *part, char *buf);
};

#define SIM_DBG_MAX_WRITE	256
#define SIM_MAX_ACCEL_UG	16000000
#define SIM_MAX_PPM		500000

/* Exactly @n decimal integers in [lo, hi], separated by blanks. */
static int sim_parse_ints(char *buf, s64 *vals, unsigned int n, s64 lo, s64 hi)
{
	unsigned int i = 0;
	char *tok;

	while ((tok = strsep(&buf, " \t\n")) != NULL) {
		if (!*tok)
			continue;
		if (i == n || kstrtoll(tok, 10, &vals[i]))
			return -EINVAL;
		if (vals[i] < lo || vals[i] > hi)
			return -EINVAL;
		i++;
	}
	return i == n ? 0 : -EINVAL;
}

static void sim_show_info(struct sim_part *part, struct seq_file *s)
{
	seq_printf(s, "part=%u bus=%d addr=0x%02x int1_irq=%u int2_irq=%u client=%s\n",
		   part->info->id, part->bus->adap.nr, part->addr,
		   sim_pin_virq(&part->pins[0]), sim_pin_virq(&part->pins[1]),
		   part->client_name);
}

static void sim_show_triple(struct seq_file *s, const s32 *v)
{
	seq_printf(s, "%d %d %d\n", v[0], v[1], v[2]);
}

static void sim_show_orientation(struct sim_part *part, struct seq_file *s)
{
	unsigned long flags;
	s32 v[SIM_AXES];

	raw_spin_lock_irqsave(&part->lock, flags);
	memcpy(v, part->grav_ug, sizeof(v));
	raw_spin_unlock_irqrestore(&part->lock, flags);
	sim_show_triple(s, v);
}

static int sim_store_s32s(struct sim_part *part, char *buf, s32 *dst,
			  unsigned int n, s64 lo, s64 hi)
{
	unsigned long flags;
	s64 vals[6];
	unsigned int i;
	int ret;

	ret = sim_parse_ints(buf, vals, n, lo, hi);
	if (ret)
		return ret;
	raw_spin_lock_irqsave(&part->lock, flags);
	for (i = 0; i < n; i++)
		dst[i] = vals[i];
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return 0;
}

static int sim_store_orientation(struct sim_part *part, char *buf)
{
	static const char *const faces[] = { "+X", "-X", "+Y", "-Y", "+Z", "-Z" };
	unsigned long flags;
	int face;

	face = match_string(faces, ARRAY_SIZE(faces), buf);
	if (face < 0)
		return sim_store_s32s(part, buf, part->grav_ug, SIM_AXES,
				      -SIM_MAX_ACCEL_UG, SIM_MAX_ACCEL_UG);
	raw_spin_lock_irqsave(&part->lock, flags);
	memset(part->grav_ug, 0, sizeof(part->grav_ug));
	part->grav_ug[face / 2] = face & 1 ? -1000000 : 1000000;
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return 0;
}

static void sim_show_bias(struct sim_part *part, struct seq_file *s)
{
	sim_show_triple(s, part->bias_ug);
}

static int sim_store_bias(struct sim_part *part, char *buf)
{
	return sim_store_s32s(part, buf, part->bias_ug, SIM_AXES,
			      -SIM_MAX_ACCEL_UG, SIM_MAX_ACCEL_UG);
}

static void sim_show_gain(struct sim_part *part, struct seq_file *s)
{
	sim_show_triple(s, part->gain_ppm);
}

static int sim_store_gain(struct sim_part *part, char *buf)
{
	return sim_store_s32s(part, buf, part->gain_ppm, SIM_AXES,
			      -SIM_MAX_PPM, SIM_MAX_PPM);
}

static void sim_show_cross(struct sim_part *part, struct seq_file *s)
{
	const s32 *c = part->cross_ppm;

	seq_printf(s, "%d %d %d %d %d %d\n", c[0], c[1], c[2], c[3], c[4], c[5]);
}

static int sim_store_cross(struct sim_part *part, char *buf)
{
	return sim_store_s32s(part, buf, part->cross_ppm, 6,
			      -SIM_MAX_PPM, SIM_MAX_PPM);
}

static void sim_show_noise(struct sim_part *part, struct seq_file *s)
{
	seq_printf(s, "%u %u\n", part->noise_ug_rthz[0], part->noise_ug_rthz[1]);
}

static int sim_store_noise(struct sim_part *part, char *buf)
{
	unsigned long flags;
	s64 v[2];
	int ret;

	/* the upper bound keeps the 64-bit noise arithmetic from overflowing */
	ret = sim_parse_ints(buf, v, 2, 0, 10000);
	if (ret)
		return ret;
	raw_spin_lock_irqsave(&part->lock, flags);
	part->noise_ug_rthz[0] = v[0];
	part->noise_ug_rthz[1] = v[1];
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return 0;
}

static void sim_show_seed(struct sim_part *part, struct seq_file *s)
{
	seq_printf(s, "%llu\n", part->seed);
}

static int sim_store_seed(struct sim_part *part, char *buf)
{
	unsigned long flags;
	u64 v;

	if (kstrtoull(buf, 0, &v))
		return -EINVAL;
	raw_spin_lock_irqsave(&part->lock, flags);
	sim_set_seed(part, v);
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return 0;
}

static void sim_show_vibration(struct sim_part *part, struct seq_file *s)
{
	seq_printf(s, "%u %u\n", part->vib_amp_ug, part->vib_freq_mhz);
}

static int sim_store_vibration(struct sim_part *part, char *buf)
{
	unsigned long flags;
	s64 v[2];
	int ret;

	ret = sim_parse_ints(buf, v, 2, 0, SIM_MAX_ACCEL_UG);
	if (ret)
		return ret;
	if (v[1] > 400000)	/* above the Nyquist rate of the fastest ODR */
		return -EINVAL;
	raw_spin_lock_irqsave(&part->lock, flags);
	part->vib_amp_ug = v[0];
	part->vib_freq_mhz = v[1];
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return 0;
}

static void sim_show_truth_offset(struct sim_part *part, struct seq_file *s)
{
	unsigned long flags;
	s64 ng[SIM_AXES];
	unsigned int axis;

	raw_spin_lock_irqsave(&part->lock, flags);
	for (axis = 0; axis < SIM_AXES; axis++)
		ng[axis] = sim_truth_offset_ng(part, axis);
	raw_spin_unlock_irqrestore(&part->lock, flags);
	/* rounded to the nearest micro-g */
	for (axis = 0; axis < SIM_AXES; axis++)
		ng[axis] = ng[axis] >= 0 ? div_s64(ng[axis] + 500, 1000) :
			   -div_s64(-ng[axis] + 500, 1000);
	seq_printf(s, "%lld %lld %lld\n", ng[0], ng[1], ng[2]);
}

static void sim_show_regs(struct sim_part *part, struct seq_file *s)
{
	u8 v[SIM_NUM_REGS];
	unsigned long flags;
	unsigned int r;

	raw_spin_lock_irqsave(&part->lock, flags);
	for (r = 0; r < SIM_NUM_REGS; r++)
		v[r] = sim_peek_reg(part, r);
	raw_spin_unlock_irqrestore(&part->lock, flags);
	for (r = 0; r < SIM_NUM_REGS; r++)
		seq_printf(s, "0x%02x: 0x%02x\n", r, v[r]);
}

static int sim_parse_one(const char *buf)
{
	return strcmp(buf, "1") ? -EINVAL : 0;
}

/*
 * 1: a loss nothing reports; 2: the vdd regulator reports an under-voltage
 * to its consumers once the part has reset, as a supervised rail would.
 */
static int sim_store_power_loss(struct sim_part *part, char *buf)
{
	struct regulator_dev *rdev = part->rail[0] ? part->rail[0]->rdev : part->rdev[0];
	unsigned long flags;
	bool reported;

	if (!strcmp(buf, "1"))
		reported = false;
	else if (!strcmp(buf, "2"))
		reported = true;
	else
		return -EINVAL;
	if (reported && !rdev)
		return -ENODEV;
	raw_spin_lock_irqsave(&part->lock, flags);
	sim_power_on_reset(part);
	part->counters[SIM_CNT_POWER_CYCLES]++;
	sim_update_lines(part);
	raw_spin_unlock_irqrestore(&part->lock, flags);
	if (reported)
		regulator_notifier_call_chain(rdev, REGULATOR_EVENT_UNDER_VOLTAGE, NULL);
	return 0;
}

static void sim_show_supply_fail_disable(struct sim_part *part, struct seq_file *s)
{
	seq_printf(s, "%d\n", READ_ONCE(part->supply_fail_disable));
}

static int sim_store_supply_fail_disable(struct sim_part *part, char *buf)
{
	if (strcmp(buf, "0") && strcmp(buf, "1"))
		return -EINVAL;
	WRITE_ONCE(part->supply_fail_disable, buf[0] == '1');
	return 0;
}

static int sim_store_reset_counters(struct sim_part *part, char *buf)
{
	unsigned long flags;

	if (sim_parse_one(buf))
		return -EINVAL;
	raw_spin_lock_irqsave(&part->lock, flags);
	memset(part->counters, 0, sizeof(part->counters));
	memset(part->reg_writes, 0, sizeof(part->reg_writes));
	raw_spin_unlock_irqrestore(&part->lock, flags);
	sim_pin_counters(part, NULL, true);
	return 0;
}

static void sim_show_fail_nth(struct sim_part *part, struct seq_file *s)
{
	seq_printf(s, "%u\n", READ_ONCE(part->fail_nth));
}

static int sim_store_u32(struct sim_part *part, char *buf, u32 *dst, s64 lo,
			 s64 hi)
{
	unsigned long flags;
	s64 v;
	int ret;

	ret = sim_parse_ints(buf, &v, 1, lo, hi);
	if (ret)
		return ret;
	raw_spin_lock_irqsave(&part->lock, flags);
	*dst = v;
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return 0;
}

static int sim_store_fail_nth(struct sim_part *part, char *buf)
{
	return sim_store_u32(part, buf, &part->fail_nth, 0, 1000000000);
}

static void sim_show_fail_rate(struct sim_part *part, struct seq_file *s)
{
	seq_printf(s, "%u\n", READ_ONCE(part->fail_rate_ppm));
}

static int sim_store_fail_rate(struct sim_part *part, char *buf)
{
	return sim_store_u32(part, buf, &part->fail_rate_ppm, 0, 1000000);
}

static void sim_show_fail_errno(struct sim_part *part, struct seq_file *s)
{
	seq_printf(s, "%u\n", READ_ONCE(part->fail_errno));
}

static int sim_store_fail_errno(struct sim_part *part, char *buf)
{
	s64 v;

	if (sim_parse_ints(buf, &v, 1, 0, 255) || (v != EIO && v != ENXIO))
		return -EINVAL;
	WRITE_ONCE(part->fail_errno, v);
	return 0;
}

/* "armed REG MS" until the write comes, then "LABEL MS-LEFT" */
static void sim_show_write_window(struct sim_part *part,
				  struct sim_write_window *w, const char *label,
				  struct seq_file *s)
{
	unsigned long flags;
	bool armed;
	u32 reg, ms;
	s64 left;

	raw_spin_lock_irqsave(&part->lock, flags);
	armed = w->armed;
	reg = w->reg;
	ms = w->ms;
	left = ktime_ms_delta(w->until, ktime_get());
	raw_spin_unlock_irqrestore(&part->lock, flags);
	if (armed)
		seq_printf(s, "armed %u %u\n", reg, ms);
	else
		seq_printf(s, "%s %lld\n", label, max_t(s64, left, 0));
}

/* "REG MS" arms the window; MS 0 disarms it and closes an open one */
static int sim_store_write_window(struct sim_part *part,
				  struct sim_write_window *w, char *buf)
{
	unsigned long flags;
	s64 v[2];
	int ret;

	ret = sim_parse_ints(buf, v, 2, 0, 60000);
	if (ret || v[0] >= SIM_NUM_REGS)
		return -EINVAL;
	raw_spin_lock_irqsave(&part->lock, flags);
	w->reg = v[0];
	w->ms = v[1];
	w->armed = v[1] != 0;
	if (!v[1])
		w->until = 0;
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return 0;
}

static void sim_show_fail_after_write(struct sim_part *part,
				      struct seq_file *s)
{
	sim_show_write_window(part, &part->fail_window, "failing", s);
}

static int sim_store_fail_after_write(struct sim_part *part, char *buf)
{
	return sim_store_write_window(part, &part->fail_window, buf);
}

static void sim_show_stall_after_write(struct sim_part *part,
				       struct seq_file *s)
{
	sim_show_write_window(part, &part->stall_window, "stalling", s);
}

static int sim_store_stall_after_write(struct sim_part *part, char *buf)
{
	return sim_store_write_window(part, &part->stall_window, buf);
}

static void sim_show_stuck(struct sim_part *part, struct seq_file *s)
{
	unsigned long flags;
	s64 left;

	raw_spin_lock_irqsave(&part->lock, flags);
	left = ktime_ms_delta(part->stuck_until, ktime_get());
	raw_spin_unlock_irqrestore(&part->lock, flags);
	seq_printf(s, "%lld\n", max_t(s64, left, 0));
}

static int sim_store_stuck(struct sim_part *part, char *buf)
{
	unsigned long flags;
	s64 v;
	int ret;

	ret = sim_parse_ints(buf, &v, 1, 0, 60000);
	if (ret)
		return ret;
	raw_spin_lock_irqsave(&part->lock, flags);
	part->stuck_until = ktime_add_ms(ktime_get(), v);
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return 0;
}

static void sim_show_counters(struct sim_part *part, struct seq_file *s)
{
	u64 c[SIM_CNT_NUM], w[SIM_NUM_REGS];
	unsigned long flags;
	unsigned int i;

	raw_spin_lock_irqsave(&part->lock, flags);
	memcpy(c, part->counters, sizeof(c));
	memcpy(w, part->reg_writes, sizeof(w));
	raw_spin_unlock_irqrestore(&part->lock, flags);
	sim_pin_counters(part, c, false);
	for (i = 0; i < SIM_CNT_NUM; i++)
		seq_printf(s, "%s %llu\n", sim_counter_names[i], c[i]);
	for (i = 0; i < SIM_NUM_REGS; i++)
		if (w[i])
			seq_printf(s, "writes_0x%02x %llu\n", i, w[i]);
}

static const struct {
	const char *name;
	unsigned int type;
} sim_triggers[] = {
	{ "none", IRQ_TYPE_NONE },
	{ "edge-rising", IRQ_TYPE_EDGE_RISING },
	{ "edge-falling", IRQ_TYPE_EDGE_FALLING },
	{ "edge-both", IRQ_TYPE_EDGE_BOTH },
	{ "level-high", IRQ_TYPE_LEVEL_HIGH },
	{ "level-low", IRQ_TYPE_LEVEL_LOW },
};

static void sim_show_irq_test(struct sim_part *part, struct seq_file *s)
{
	unsigned int i;

	for (i = 0; i < ARRAY_SIZE(sim_triggers); i++)
		if (sim_triggers[i].type == READ_ONCE(part->test_trigger))
			seq_printf(s, "%s\n", sim_triggers[i].name);
}

static int sim_store_irq_test(struct sim_part *part, char *buf)
{
	unsigned int i;

	for (i = 0; i < ARRAY_SIZE(sim_triggers); i++)
		if (!strcmp(buf, sim_triggers[i].name))
			return sim_irq_test_set(part, sim_triggers[i].type);
	return -EINVAL;
}

static void sim_show_irq_test_hold(struct sim_part *part, struct seq_file *s)
{
	seq_printf(s, "%u\n", READ_ONCE(part->test_hold_ms));
}

static int sim_store_irq_test_hold(struct sim_part *part, char *buf)
{
	unsigned int ms;

	if (kstrtouint(buf, 10, &ms) || ms > 10000)
		return -EINVAL;
	WRITE_ONCE(part->test_hold_ms, ms);
	return 0;
}

static DEFINE_MUTEX(sim_supply_test_lock);
static const char *const sim_supply_names[2] = { "vdd", "vddio" };

static void sim_show_supply_test(struct sim_part *part, struct seq_file *s)
{
	seq_printf(s, "vdd=%d vddio=%d\n", READ_ONCE(part->supply_on[0]),
		   READ_ONCE(part->supply_on[1]));
}

/*
 * "vdd 0" / "vddio 1": the model acts as a consumer of its client's supply,
 * found the way a driver's regulator_get(dev, "vdd") finds it, and switches
 * it. The first use takes the supply and enables it once, so that the
 * consumer's count matches the boot-on state.
 */
static int sim_store_supply_test(struct sim_part *part, char *buf)
{
	char *name = strsep(&buf, " ");
	struct regulator *reg;
	int id, ret = 0;
	bool on;

	id = match_string(sim_supply_names, 2, name);
	if (id < 0 || !buf || kstrtobool(strim(buf), &on))
		return -EINVAL;
	if (!part->client)
		return -ENODEV;
	mutex_lock(&sim_supply_test_lock);
	if (!part->test_supply[id]) {
		reg = regulator_get(&part->client->dev, sim_supply_names[id]);
		if (IS_ERR(reg)) {
			ret = PTR_ERR(reg);
			goto out;
		}
		ret = regulator_enable(reg);
		if (ret) {
			regulator_put(reg);
			goto out;
		}
		part->test_supply[id] = reg;
		part->test_supply_on[id] = true;
	}
	if (on != part->test_supply_on[id]) {
		ret = on ? regulator_enable(part->test_supply[id]) :
			   regulator_disable(part->test_supply[id]);
		if (!ret)
			part->test_supply_on[id] = on;
	}
out:
	mutex_unlock(&sim_supply_test_lock);
	return ret;
}

static void sim_supply_test_release(struct sim_part *part)
{
	unsigned int id;

	mutex_lock(&sim_supply_test_lock);
	for (id = 0; id < 2; id++) {
		if (!part->test_supply[id])
			continue;
		if (part->test_supply_on[id])
			regulator_disable(part->test_supply[id]);
		regulator_put(part->test_supply[id]);
		part->test_supply[id] = NULL;
	}
	mutex_unlock(&sim_supply_test_lock);
}

static const struct sim_dbg_attr sim_dbg_attrs[] = {
	{ "info", 0444, sim_show_info, NULL },
	{ "orientation", 0644, sim_show_orientation, sim_store_orientation },
	{ "bias_ug", 0644, sim_show_bias, sim_store_bias },
	{ "gain_ppm", 0644, sim_show_gain, sim_store_gain },
	{ "cross_ppm", 0644, sim_show_cross, sim_store_cross },
	{ "noise_ug_rthz", 0644, sim_show_noise, sim_store_noise },
	{ "seed", 0644, sim_show_seed, sim_store_seed },
	{ "vibration", 0644, sim_show_vibration, sim_store_vibration },
	{ "truth_offset_ug", 0444, sim_show_truth_offset, NULL },
	{ "regs", 0444, sim_show_regs, NULL },
	{ "power_loss", 0200, NULL, sim_store_power_loss },
	{ "reset_counters", 0200, NULL, sim_store_reset_counters },
	{ "fail_nth", 0644, sim_show_fail_nth, sim_store_fail_nth },
	{ "fail_rate_ppm", 0644, sim_show_fail_rate, sim_store_fail_rate },
	{ "fail_errno", 0644, sim_show_fail_errno, sim_store_fail_errno },
	{ "fail_after_write", 0644, sim_show_fail_after_write,
	  sim_store_fail_after_write },
	{ "stall_after_write", 0644, sim_show_stall_after_write,
	  sim_store_stall_after_write },
	{ "stuck_ms", 0644, sim_show_stuck, sim_store_stuck },
	{ "counters", 0444, sim_show_counters, NULL },
	{ "irq_test", 0644, sim_show_irq_test, sim_store_irq_test },
	{ "irq_test_hold_ms", 0644, sim_show_irq_test_hold,
	  sim_store_irq_test_hold },
	{ "supply_test", 0644, sim_show_supply_test, sim_store_supply_test },
	{ "supply_fail_disable", 0644, sim_show_supply_fail_disable,
	  sim_store_supply_fail_disable },
};

static_assert(ARRAY_SIZE(sim_dbg_attrs) <= SIM_DBG_FILES);

static int sim_dbg_show(struct seq_file *s, void *unused)
{
	struct sim_dbg_file *f = s->private;
	const struct sim_dbg_attr *attr = f->attr;

	if (!attr->show)
		return -EPERM;
	attr->show(f->part, s);
	return 0;
}

static int sim_dbg_open(struct inode *inode, struct file *file)
{
	return single_open(file, sim_dbg_show, inode->i_private);
}

static ssize_t sim_dbg_write(struct file *file, const char __user *ubuf,
			     size_t count, loff_t *ppos)
{
	struct seq_file *s = file->private_data;
	struct sim_dbg_file *f = s->private;
	const struct sim_dbg_attr *attr = f->attr;
	char buf[SIM_DBG_MAX_WRITE];
	int ret;

	if (!attr->store)
		return -EPERM;
	if (count >= sizeof(buf))
		return -EINVAL;
	if (copy_from_user(buf, ubuf, count))
		return -EFAULT;
	buf[count] = '\0';
	ret = attr->store(f->part, strim(buf));
	return ret ? ret : count;
}

static const struct file_operations sim_dbg_fops = {
	.owner = THIS_MODULE,
	.open = sim_dbg_open,
	.read = seq_read,
	.write = sim_dbg_write,
	.llseek = seq_lseek,
	.release = single_release,
};

void sim_debugfs_init(struct sim_bus *bus)
{
	unsigned int p, i;
	char name[12];

	bus->dbg_root = debugfs_create_dir("mma845x_sim", NULL);
	sim_irq_debugfs_init(bus);
	for (p = 0; p < bus->num_parts; p++) {
		struct sim_part *part = &bus->parts[p];

		snprintf(name, sizeof(name), "%u", p);
		part->dbg_dir = debugfs_create_dir(name, bus->dbg_root);
		for (i = 0; i < ARRAY_SIZE(sim_dbg_attrs); i++) {
			part->dbg_files[i].part = part;
			part->dbg_files[i].attr = &sim_dbg_attrs[i];
			debugfs_create_file(sim_dbg_attrs[i].name,
					    sim_dbg_attrs[i].mode, part->dbg_dir,
					    &part->dbg_files[i], &sim_dbg_fops);
		}
	}
}

void sim_debugfs_exit(struct sim_bus *bus)
{
	unsigned int p;

	debugfs_remove_recursive(bus->dbg_root);
	bus->dbg_root = NULL;
	for (p = 0; p < bus->num_parts; p++)
		sim_supply_test_release(&bus->parts[p]);
}
