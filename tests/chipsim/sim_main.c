// SPDX-License-Identifier: GPL-2.0
/*
 * mma845x_sim: simulated NXP MMA8451Q/8452Q/8453Q accelerometers on a
 * virtual I2C adapter, for testing drivers without hardware. The contract
 * with the test scenarios is tests/chipsim/INTERFACE.md.
 */
#include <linux/delay.h>
#include <linux/err.h>
#include <linux/i2c.h>
#include <linux/kernel.h>
#include <linux/lockdep.h>
#include <linux/module.h>
#include <linux/moduleparam.h>
#include <linux/of.h>
#include <linux/slab.h>
#include <linux/string.h>

#include "mma845x_sim.h"
#include "sim_compat.h"

static const struct sim_part_info sim_part_infos[] = {
	{ 8451, "mma8451", 0x1a, 14, true, true },
	{ 8452, "mma8452", 0x2a, 12, false, true },
	{ 8453, "mma8453", 0x3a, 10, false, false },
};

const char *const sim_counter_names[SIM_CNT_NUM] = {
	[SIM_CNT_TRANSFERS] = "transfers",
	[SIM_CNT_BYTES_READ] = "bytes_read",
	[SIM_CNT_BYTES_WRITTEN] = "bytes_written",
	[SIM_CNT_IRQS_INT1] = "irqs_int1",
	[SIM_CNT_IRQS_INT2] = "irqs_int2",
	[SIM_CNT_ACTIVE_WRITE_VIOLATIONS] = "active_write_violations",
	[SIM_CNT_SAMPLES_GENERATED] = "samples_generated",
	[SIM_CNT_SAMPLES_OVERWRITTEN] = "samples_overwritten",
	[SIM_CNT_FAULTS_INJECTED] = "faults_injected",
	[SIM_CNT_RESETS] = "resets",
	[SIM_CNT_POWER_CYCLES] = "power_cycles",
	[SIM_CNT_IRQ_STORMS] = "irq_storms",
	[SIM_CNT_IRQ_IDLE_ACTIVE] = "irq_idle_active",
	[SIM_CNT_IRQ_TEST_HANDLED] = "irq_test_handled",
	[SIM_CNT_SAMPLES_SLIPPED] = "samples_slipped",
	[SIM_CNT_IRQ_WAKE_ENABLES] = "irq_wake_enables",
	[SIM_CNT_IRQ_WAKE_DISABLES] = "irq_wake_disables",
	[SIM_CNT_IRQ_LINE_CONTENTION] = "irq_line_contention",
	[SIM_CNT_IRQ_WHILE_MASKED] = "irq_while_masked",
	[SIM_CNT_IRQ_LEFT_ASSERTED] = "irq_left_asserted",
	[SIM_CNT_SAMPLES_UNREAD] = "samples_unread",
	[SIM_CNT_SAMPLES_UNWATCHED] = "samples_unwatched",
};

static int param_parts[SIM_MAX_PARTS];
static unsigned int n_parts;
module_param_array_named(parts, param_parts, int, &n_parts, 0444);
MODULE_PARM_DESC(parts, "comma list of simulated parts: 8451, 8452 or 8453 (default 8451)");

static int param_addrs[SIM_MAX_PARTS];
static unsigned int n_addrs;
module_param_array_named(addrs, param_addrs, int, &n_addrs, 0444);
MODULE_PARM_DESC(addrs, "7-bit address per part, 0x1c or 0x1d (default 0x1c)");

static int param_int_pins[SIM_MAX_PARTS];
static unsigned int n_int_pins;
module_param_array_named(int_pins, param_int_pins, int, &n_int_pins, 0444);
MODULE_PARM_DESC(int_pins, "pins wired to the host per part: 0 none, 1 INT1, 2 INT2, 3 both (default 1)");

static bool instantiate = true;
module_param(instantiate, bool, 0444);
MODULE_PARM_DESC(instantiate, "create the I2C clients (default 1); 0: adapter only");

static char *client_names[SIM_MAX_PARTS];
static unsigned int n_client_names;
module_param_array(client_names, charp, &n_client_names, 0444);
MODULE_PARM_DESC(client_names, "I2C id per instantiated client (default: the part's name)");

#define SIM_MATRIX_LEN 9
static char *mount_matrix[SIM_MATRIX_LEN];
static unsigned int n_mount_matrix;
module_param_array(mount_matrix, charp, &n_mount_matrix, 0444);
MODULE_PARM_DESC(mount_matrix, "mount-matrix property of every client, 9 strings");

static char *label;
module_param(label, charp, 0444);
MODULE_PARM_DESC(label, "label property of every client");

static unsigned long long seed = 1;
module_param(seed, ullong, 0444);
MODULE_PARM_DESC(seed, "PRNG seed applied at load (default 1)");

unsigned int sim_reset_busy_us = SIM_RESET_BUSY_US;
module_param_named(reset_busy_us, sim_reset_busy_us, uint, 0644);
MODULE_PARM_DESC(reset_busy_us, "how long a part NAKs after a software reset, in us (default 1000, at most 10 s; writable)");

int sim_nak_errno = ENXIO;
module_param_named(nak_errno, sim_nak_errno, int, 0444);
MODULE_PARM_DESC(nak_errno, "errno of a NAK: 6 (ENXIO, default) or 5 (EIO, as some adapters report it)");

/*
 * An adapter that offers only SMBus transfers, as many SoC controllers do:
 * nothing longer than an SMBus I2C-block transfer (one register byte and at
 * most 32 data bytes) gets through.
 */
static bool smbus_only;
module_param(smbus_only, bool, 0444);
MODULE_PARM_DESC(smbus_only, "1: the adapter offers only SMBus byte, word and I2C-block transfers");

static bool drive_open_drain;
module_param(drive_open_drain, bool, 0444);
MODULE_PARM_DESC(drive_open_drain, "give every instantiated client the drive-open-drain property");

static bool wakeup_source;
module_param(wakeup_source, bool, 0444);
MODULE_PARM_DESC(wakeup_source, "give every instantiated client the wakeup-source property");

static struct sim_bus *sim_bus;

static struct sim_part *sim_find_part(struct sim_bus *bus, u16 addr)
{
	unsigned int i;

	for (i = 0; i < bus->num_parts; i++)
		if (bus->parts[i].addr == addr)
			return &bus->parts[i];
	return NULL;
}

/* Decides, once per transfer, whether an injected fault hits it. */
static int sim_fault_gate(struct sim_part *part)
{
	ktime_t now = ktime_get();
	unsigned long flags;
	s64 wait_us = 0;
	int err = 0;

	raw_spin_lock_irqsave(&part->lock, flags);
	part->counters[SIM_CNT_TRANSFERS]++;
	if (ktime_before(now, part->stuck_until)) {
		wait_us = ktime_us_delta(part->stuck_until, now);
		err = -ETIMEDOUT;
	} else if (ktime_before(now, part->stall_window.until)) {
		/* a slow bus, not a failing one: the transfer goes through late */
		wait_us = ktime_us_delta(part->stall_window.until, now);
	} else if (ktime_before(now, part->fail_window.until)) {
		err = -part->fail_errno;
	} else if (part->fail_nth && --part->fail_nth == 0) {
		err = -part->fail_errno;
	} else if (part->fail_rate_ppm &&
		   (u32)(sim_rng_next(&part->fault_rng) >> 32) % 1000000 <
		   part->fail_rate_ppm) {
		err = -part->fail_errno;
	}
	if (err)
		part->counters[SIM_CNT_FAULTS_INJECTED]++;
	raw_spin_unlock_irqrestore(&part->lock, flags);
	if (wait_us > 0)
		fsleep(wait_us);
	return err;
}

static int sim_do_msg(struct sim_part *part, struct i2c_msg *msg)
{
	unsigned long flags;
	int ret = 0;
	u16 i;

	if (msg->flags & (I2C_M_TEN | I2C_M_RECV_LEN))
		return -EOPNOTSUPP;

	raw_spin_lock_irqsave(&part->lock, flags);
	if (!sim_powered(part) || ktime_before(ktime_get(), part->deaf_until)) {
		ret = -sim_nak_errno;
		goto out;
	}
	if (msg->flags & I2C_M_RD) {
		for (i = 0; i < msg->len; i++) {
			msg->buf[i] = sim_read_reg(part, part->ptr);
			part->ptr = sim_next_read_addr(part, part->ptr);
		}
		part->counters[SIM_CNT_BYTES_READ] += msg->len;
	} else {
		part->counters[SIM_CNT_BYTES_WRITTEN] += msg->len;
		if (msg->len)
			part->ptr = msg->buf[0];
		for (i = 1; i < msg->len; i++) {
			ret = sim_write_reg(part, part->ptr, msg->buf[i]);
			if (ret) {
				ret = -sim_nak_errno;
				break;
			}
			part->ptr++;
		}
	}
	sim_update_lines(part);
out:
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return ret;
}

static int sim_xfer(struct i2c_adapter *adap, struct i2c_msg *msgs, int num)
{
	struct sim_bus *bus = i2c_get_adapdata(adap);
	struct sim_part *part;
	int i, ret;

	if (num < 1)
		return -EINVAL;
	part = sim_find_part(bus, msgs[0].addr);
	if (!part)
		return -sim_nak_errno;
	ret = sim_fault_gate(part);
	if (ret)
		return ret;
	for (i = 0; smbus_only && i < num; i++)
		if (num > 2 || msgs[i].len > I2C_SMBUS_BLOCK_MAX + 1)
			return -EOPNOTSUPP;
	for (i = 0; i < num; i++) {
		part = sim_find_part(bus, msgs[i].addr);
		if (!part)
			return -sim_nak_errno;
		ret = sim_do_msg(part, &msgs[i]);
		if (ret)
			return ret;
	}
	return num;
}

static u32 sim_functionality(struct i2c_adapter *adap)
{
	if (smbus_only)
		return I2C_FUNC_SMBUS_QUICK | I2C_FUNC_SMBUS_BYTE | I2C_FUNC_SMBUS_BYTE_DATA |
		       I2C_FUNC_SMBUS_WORD_DATA | I2C_FUNC_SMBUS_I2C_BLOCK;
	return I2C_FUNC_I2C | I2C_FUNC_SMBUS_EMUL;
}

static const struct i2c_algorithm sim_algo = {
	.SIM_I2C_ALGO_XFER = sim_xfer,
	.functionality = sim_functionality,
};

/* Called with the lock held whenever a supply changes. */
void sim_supply_changed(struct sim_part *part, bool was_powered)
{
	bool powered = sim_powered(part);

	if (was_powered == powered)
		return;
	sim_power_on_reset(part);
	if (powered)
		part->counters[SIM_CNT_POWER_CYCLES]++;
	sim_update_lines(part);
}

static int sim_supply_enable(struct regulator_dev *rdev)
{
	struct sim_part *part = rdev_get_drvdata(rdev);
	unsigned long flags;
	bool was;

	raw_spin_lock_irqsave(&part->lock, flags);
	was = sim_powered(part);
	part->supply_on[rdev_get_id(rdev)] = true;
	sim_supply_changed(part, was);
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return 0;
}

static int sim_supply_disable(struct regulator_dev *rdev)
{
	struct sim_part *part = rdev_get_drvdata(rdev);
	unsigned long flags;
	bool was;

	/*
	 * A consumer's last disable arrives with use_count 1; 0 means the
	 * core's clean-up of unused supplies (it runs on DT systems), and an
	 * unused supply of this board stays on.
	 */
	if (!rdev->use_count)
		return 0;
	if (READ_ONCE(part->supply_fail_disable))
		return -EIO;
	raw_spin_lock_irqsave(&part->lock, flags);
	was = sim_powered(part);
	part->supply_on[rdev_get_id(rdev)] = false;
	sim_supply_changed(part, was);
	raw_spin_unlock_irqrestore(&part->lock, flags);
	return 0;
}

static int sim_supply_is_enabled(struct regulator_dev *rdev)
{
	struct sim_part *part = rdev_get_drvdata(rdev);

	return READ_ONCE(part->supply_on[rdev_get_id(rdev)]);
}

static const struct regulator_ops sim_supply_ops = {
	.enable = sim_supply_enable,
	.disable = sim_supply_disable,
	.is_enabled = sim_supply_is_enabled,
};

static int sim_register_supplies(struct sim_bus *bus, struct sim_part *part)
{
	static const char *const supply[2] = { "vdd", "vddio" };
	static const int microvolts[2] = { 3300000, 1800000 };
	unsigned int id;

	for (id = 0; id < 2; id++) {
		struct regulator_config cfg = {};
		struct regulator_desc *desc = &part->rdesc[id];
		struct regulator_init_data *init = &part->rinit[id];

		snprintf(part->rname[id], sizeof(part->rname[id]),
			 "mma845x-sim.%u-%s", part->index, supply[id]);
		desc->name = part->rname[id];
		desc->id = id;
		desc->ops = &sim_supply_ops;
		desc->type = REGULATOR_VOLTAGE;
		/*
		 * No owner: a consumer would pin the module, and rmmod must
		 * work while a driver holds the supplies (teardown unbinds the
		 * clients before it unregisters the regulators).
		 */
		desc->owner = NULL;
		desc->n_voltages = 1;
		desc->fixed_uV = microvolts[id];

		part->rsupply[id].supply = supply[id];
		part->rsupply[id].dev_name = part->client_name;
		init->constraints.valid_ops_mask = REGULATOR_CHANGE_STATUS;
		init->constraints.boot_on = 1;
		init->num_consumer_supplies = 1;
		init->consumer_supplies = &part->rsupply[id];

		cfg.dev = bus->root;
		cfg.init_data = init;
		cfg.driver_data = part;
		part->rdev[id] = regulator_register(bus->root, desc, &cfg);
		if (IS_ERR(part->rdev[id])) {
			int ret = PTR_ERR(part->rdev[id]);

			part->rdev[id] = NULL;
			pr_err("mma845x_sim: cannot register %s: %d\n",
			       part->rname[id], ret);
			return ret;
		}
		sim_rail_lockdep_class(part->rdev[id]);
	}
	return 0;
}

/*
 * All devices' runtime PM work shares one lockdep class, and
 * regulator_unregister() flushes the regulator device's under
 * regulator_list_mutex. A consumer that disables its supply in runtime
 * suspend, which runs as that work, then closes a cycle in lockdep's eyes,
 * though a regulator device has no runtime PM callback to take the mutex in.
 * The model unregisters its rails at every unload, which real boards rarely
 * do: a class of their own keeps the debug kernel's reports about the driver.
 */
void sim_rail_lockdep_class(struct regulator_dev *rdev)
{
#if defined(CONFIG_LOCKDEP) && defined(CONFIG_PM)
	static struct lock_class_key key;

	lockdep_init_map(&rdev_get_dev(rdev)->power.work.lockdep_map,
			 "mma845x_sim rail power.work", &key, 0);
#endif
}

static int sim_add_client(struct sim_bus *bus, struct sim_part *part)
{
	struct i2c_board_info info = {};
	unsigned int n = 0, names = 0, i;
	const char *type;
	int ret;

	type = n_client_names ? client_names[part->index] : part->info->name;
	strscpy(info.type, type, sizeof(info.type));
	info.addr = part->addr;
	for (i = 0; i < SIM_PINS; i++) {
		if (!part->pins[i].wired)
			continue;
		part->irq_names[names++] = i ? "INT2" : "INT1";
		if (!info.irq)
			info.irq = sim_pin_virq(&part->pins[i]);
	}
	if (names)
		part->props[n++] = PROPERTY_ENTRY_STRING_ARRAY_LEN("interrupt-names",
								   part->irq_names,
								   names);
	if (n_mount_matrix)
		part->props[n++] = PROPERTY_ENTRY_STRING_ARRAY_LEN("mount-matrix",
								   mount_matrix,
								   SIM_MATRIX_LEN);
	if (label)
		part->props[n++] = PROPERTY_ENTRY_STRING("label", label);
	if (drive_open_drain)
		part->props[n++] = PROPERTY_ENTRY_BOOL("drive-open-drain");
	if (wakeup_source)
		part->props[n++] = PROPERTY_ENTRY_BOOL("wakeup-source");
	snprintf(part->swnode_name, sizeof(part->swnode_name), "mma845x-sim.%u",
		 part->index);
	part->swnode.name = part->swnode_name;
	part->swnode.properties = part->props;
	ret = software_node_register(&part->swnode);
	if (ret)
		return ret;
	part->swnode_registered = true;
	info.swnode = &part->swnode;

	part->client = i2c_new_client_device(&bus->adap, &info);
	if (IS_ERR(part->client)) {
		ret = PTR_ERR(part->client);
		part->client = NULL;
		return ret;
	}
	return 0;
}

static int sim_check_params(void)
{
	unsigned int np = n_parts ? n_parts : 1, i, j;

	if (n_addrs ? n_addrs != np : np != 1) {
		pr_err("mma845x_sim: addrs needs one address per part (%u parts)\n",
		       np);
		return -EINVAL;
	}
	if (n_int_pins && n_int_pins != np) {
		pr_err("mma845x_sim: int_pins needs one entry per part\n");
		return -EINVAL;
	}
	if (n_client_names && n_client_names != np) {
		pr_err("mma845x_sim: client_names needs one name per part\n");
		return -EINVAL;
	}
	if (sim_nak_errno != ENXIO && sim_nak_errno != EIO) {
		pr_err("mma845x_sim: nak_errno must be 6 (ENXIO) or 5 (EIO)\n");
		return -EINVAL;
	}
	if (sim_reset_busy_us > 10000000) {
		pr_err("mma845x_sim: reset_busy_us above 10 s\n");
		return -EINVAL;
	}
	if (n_mount_matrix && n_mount_matrix != SIM_MATRIX_LEN) {
		pr_err("mma845x_sim: mount_matrix needs 9 values, got %u\n",
		       n_mount_matrix);
		return -EINVAL;
	}
	for (i = 0; i < np; i++) {
		int addr = n_addrs ? param_addrs[i] : 0x1c;

		if (n_parts) {
			for (j = 0; j < ARRAY_SIZE(sim_part_infos); j++)
				if (sim_part_infos[j].id == param_parts[i])
					break;
			if (j == ARRAY_SIZE(sim_part_infos)) {
				pr_err("mma845x_sim: unknown part %d (8451, 8452 or 8453)\n",
				       param_parts[i]);
				return -EINVAL;
			}
		}
		if (addr != 0x1c && addr != 0x1d) {
			pr_err("mma845x_sim: address 0x%x is not 0x1c or 0x1d\n",
			       addr);
			return -EINVAL;
		}
		for (j = 0; j < i; j++) {
			if (param_addrs[j] == addr) {
				pr_err("mma845x_sim: address 0x%x used twice\n",
				       addr);
				return -EINVAL;
			}
		}
		if (n_int_pins && (param_int_pins[i] < 0 || param_int_pins[i] > 3)) {
			pr_err("mma845x_sim: int_pins entry %d is not 0..3\n",
			       param_int_pins[i]);
			return -EINVAL;
		}
		if (n_client_names && (!client_names[i][0] ||
				       strlen(client_names[i]) >= I2C_NAME_SIZE)) {
			pr_err("mma845x_sim: bad client name '%s'\n",
			       client_names[i]);
			return -EINVAL;
		}
	}
	return 0;
}

static const struct sim_part_info *sim_info_of(int id)
{
	unsigned int j;

	for (j = 0; j < ARRAY_SIZE(sim_part_infos); j++)
		if (sim_part_infos[j].id == id)
			return &sim_part_infos[j];
	return &sim_part_infos[0];
}

/* The part a device-tree client node describes: "fsl,<name>", or NULL. */
const struct sim_part_info *sim_info_by_compatible(const struct device_node *np)
{
	char compatible[24];
	unsigned int j;

	for (j = 0; j < ARRAY_SIZE(sim_part_infos); j++) {
		snprintf(compatible, sizeof(compatible), "fsl,%s",
			 sim_part_infos[j].name);
		if (of_device_is_compatible(np, compatible))
			return &sim_part_infos[j];
	}
	return NULL;
}

/* A device tree describes the parts itself; these parameters would contradict it. */
bool sim_params_describe_parts(void)
{
	return n_parts || n_addrs || n_int_pins || n_client_names ||
	       n_mount_matrix || label || !instantiate ||
	       drive_open_drain || wakeup_source;
}

u64 sim_load_seed(void)
{
	return seed;
}

void sim_teardown(struct sim_bus *bus)
{
	unsigned int i, id;

	sim_debugfs_exit(bus);
	for (i = 0; i < bus->num_parts; i++) {
		struct sim_part *part = &bus->parts[i];

		/* the i2c core made and unmakes the clients of a device tree */
		if (part->client && bus->from_dt)
			put_device(&part->client->dev);
		else if (part->client)
			i2c_unregister_device(part->client);
		part->client = NULL;
		of_node_put(part->np);
		part->np = NULL;
		if (part->swnode_registered)
			software_node_unregister(&part->swnode);
		part->swnode_registered = false;
	}
	if (bus->adap_added)
		i2c_del_adapter(&bus->adap);
	for (i = 0; i < bus->num_parts; i++)
		sim_timer_stop_sync(&bus->parts[i]);
	sim_irq_teardown(bus);
	for (i = 0; i < bus->num_parts; i++)
		for (id = 0; id < 2; id++)
			if (bus->parts[i].rdev[id])
				regulator_unregister(bus->parts[i].rdev[id]);
	if (bus->from_dt)
		sim_of_rails_unregister(bus);
	else if (bus->root)
		root_device_unregister(bus->root);
	kfree(bus);
}

/*
 * Adds the bus's adapter under bus->root; with @of_node the i2c core
 * instantiates that node's children as clients on it.
 */
int sim_add_adapter(struct sim_bus *bus, struct device_node *of_node)
{
	unsigned int i;
	int ret;

	bus->adap.owner = THIS_MODULE;
	bus->adap.algo = &sim_algo;
	bus->adap.dev.parent = bus->root;
	bus->adap.dev.of_node = of_node;
	strscpy(bus->adap.name, "mma845x-sim", sizeof(bus->adap.name));
	i2c_set_adapdata(&bus->adap, bus);
	ret = i2c_add_adapter(&bus->adap);
	if (ret)
		return ret;
	bus->adap_added = true;
	for (i = 0; i < bus->num_parts; i++)
		snprintf(bus->parts[i].client_name,
			 sizeof(bus->parts[i].client_name), "%d-%04x",
			 bus->adap.nr, bus->parts[i].addr);
	return 0;
}

static int __init sim_init(void)
{
	struct sim_bus *bus;
	unsigned int i;
	int ret;

	if (sim_of_board_present()) {
		if (sim_params_describe_parts()) {
			pr_err("mma845x_sim: the device tree describes the parts; parts, addrs, int_pins, instantiate, client_names, mount_matrix, label, drive_open_drain and wakeup_source must stay unset\n");
			return -EINVAL;
		}
		if (sim_nak_errno != ENXIO && sim_nak_errno != EIO) {
			pr_err("mma845x_sim: nak_errno must be 6 (ENXIO) or 5 (EIO)\n");
			return -EINVAL;
		}
		return sim_of_register();
	}
	ret = sim_check_params();
	if (ret)
		return ret;
	bus = kzalloc(sizeof(*bus), GFP_KERNEL);
	if (!bus)
		return -ENOMEM;
	bus->num_parts = n_parts ? n_parts : 1;
	for (i = 0; i < bus->num_parts; i++) {
		struct sim_part *part = &bus->parts[i];

		part->bus = bus;
		part->index = i;
		part->info = sim_info_of(n_parts ? param_parts[i] : 8451);
		part->addr = n_addrs ? param_addrs[i] : 0x1c;
		part->int_pins = n_int_pins ? param_int_pins[i] : 1;
		sim_part_init_state(part, seed);
		sim_timer_init(part);
	}

	bus->root = root_device_register("mma845x_sim");
	if (IS_ERR(bus->root)) {
		ret = PTR_ERR(bus->root);
		bus->root = NULL;
		goto fail;
	}
	ret = sim_irq_setup(bus);
	if (ret)
		goto fail;

	ret = sim_add_adapter(bus, NULL);
	if (ret)
		goto fail;
	for (i = 0; i < bus->num_parts; i++) {
		ret = sim_register_supplies(bus, &bus->parts[i]);
		if (ret)
			goto fail;
	}
	sim_debugfs_init(bus);
	if (instantiate) {
		for (i = 0; i < bus->num_parts; i++) {
			ret = sim_add_client(bus, &bus->parts[i]);
			if (ret) {
				pr_err("mma845x_sim: cannot create client %u: %d\n",
				       i, ret);
				goto fail;
			}
		}
	}
	sim_bus = bus;
	pr_info("mma845x_sim: %u part(s) on i2c-%d\n", bus->num_parts,
		bus->adap.nr);
	return 0;

fail:
	sim_teardown(bus);
	return ret;
}

static void __exit sim_exit(void)
{
	if (sim_bus)
		sim_teardown(sim_bus);
	else
		sim_of_unregister();
}

module_init(sim_init);
module_exit(sim_exit);

MODULE_DESCRIPTION("Simulated NXP MMA8451Q/8452Q/8453Q accelerometers on a virtual I2C bus");
MODULE_AUTHOR("mma845x project");
MODULE_LICENSE("GPL");
