// SPDX-License-Identifier: GPL-2.0
/*
 * The chip model as a board from the device tree: one platform node that is
 * the interrupt controller the parts' INT pins are wired to, with an "i2c"
 * child (the adapter's node, whose children the i2c core instantiates) and a
 * "regulators" child (the supply rails). The parts are the i2c children
 * that name an MMA845x, at their reg address; their interrupts say which
 * lines of this controller the pins drive, their supplies which rails feed
 * them. Documentation/chip-model.md describes the node.
 */
#include <linux/debugfs.h>
#include <linux/of.h>
#include <linux/of_irq.h>
#include <linux/platform_device.h>
#include <linux/regulator/of_regulator.h>
#include <linux/seq_file.h>
#include <linux/slab.h>

#include "mma845x_sim.h"
#include "sim_compat.h"

#define SIM_OF_COMPATIBLE "mma845x-sim,board"

static const char *const sim_of_supply_props[2] = { "vdd-supply", "vddio-supply" };

bool sim_of_board_present(void)
{
	struct device_node *np;

	np = of_find_compatible_node(NULL, NULL, SIM_OF_COMPATIBLE);
	if (!np)
		return false;
	of_node_put(np);
	return true;
}

/* The core serialises a rail's operations, so its own fields need no lock. */
static void sim_rail_switch(struct sim_rail *rail, bool on)
{
	struct sim_bus *bus = rail->bus;
	unsigned int p, id;

	rail->on = on;
	if (on)
		rail->enables++;
	else
		rail->disables++;
	for (p = 0; p < bus->num_parts; p++) {
		struct sim_part *part = &bus->parts[p];
		unsigned long flags;
		bool was;

		raw_spin_lock_irqsave(&part->lock, flags);
		was = sim_powered(part);
		for (id = 0; id < 2; id++)
			if (part->rail[id] == rail)
				part->supply_on[id] = on;
		sim_supply_changed(part, was);
		raw_spin_unlock_irqrestore(&part->lock, flags);
	}
}

static int sim_rail_enable(struct regulator_dev *rdev)
{
	sim_rail_switch(rdev_get_drvdata(rdev), true);
	return 0;
}

static int sim_rail_disable(struct regulator_dev *rdev)
{
	/* use_count 0 is the core's clean-up of unused rails: they stay on */
	if (!rdev->use_count)
		return 0;
	sim_rail_switch(rdev_get_drvdata(rdev), false);
	return 0;
}

static int sim_rail_is_enabled(struct regulator_dev *rdev)
{
	struct sim_rail *rail = rdev_get_drvdata(rdev);

	return READ_ONCE(rail->on);
}

static const struct regulator_ops sim_rail_ops = {
	.enable = sim_rail_enable,
	.disable = sim_rail_disable,
	.is_enabled = sim_rail_is_enabled,
};

static int sim_of_parse_rails(struct sim_bus *bus, struct device_node *np)
{
	struct device_node *rails, *child;
	int ret = 0;

	rails = of_get_child_by_name(np, "regulators");
	if (!rails)
		return 0;
	for_each_available_child_of_node(rails, child) {
		struct sim_rail *rail;

		if (bus->num_rails == SIM_MAX_RAILS) {
			dev_err(bus->root, "%pOF: more than %d rails\n", rails,
				SIM_MAX_RAILS);
			of_node_put(child);
			ret = -EINVAL;
			break;
		}
		rail = &bus->rails[bus->num_rails++];
		rail->bus = bus;
		rail->np = of_node_get(child);
		/* a board's rails are up before anything probes */
		rail->on = true;
	}
	of_node_put(rails);
	return ret;
}

static struct sim_rail *sim_of_find_rail(struct sim_bus *bus, struct device_node *np)
{
	unsigned int r;

	for (r = 0; r < bus->num_rails; r++)
		if (bus->rails[r].np == np)
			return &bus->rails[r];
	return NULL;
}

static int sim_of_pin_of(struct device_node *child, int index)
{
	const char *name;

	/* as the driver does: without interrupt-names the only line is INT1 */
	if (of_property_read_string_index(child, "interrupt-names", index, &name))
		return index == 0 ? 0 : -EINVAL;
	if (!strcmp(name, "INT1"))
		return 0;
	if (!strcmp(name, "INT2"))
		return 1;
	return -EINVAL;
}

/* Wires the part's pins to the lines its node's interrupts name. */
static int sim_of_parse_pins(struct sim_bus *bus, struct sim_part *part,
			     struct device_node *child, struct device_node *ctrl,
			     irq_hw_number_t *hwirq)
{
	struct of_phandle_args args;
	int index, pin;

	for (index = 0; index < SIM_PINS; index++) {
		if (of_irq_parse_one(child, index, &args))
			break;
		if (args.np != ctrl) {
			dev_warn(bus->root, "%pOF: interrupt %d goes to %pOF, not to the model: that pin stays unwired\n",
				 child, index, args.np);
			of_node_put(args.np);
			continue;
		}
		of_node_put(args.np);
		pin = sim_of_pin_of(child, index);
		if (pin < 0) {
			dev_err(bus->root, "%pOF: interrupt %d has no INT1/INT2 name\n",
				child, index);
			return -EINVAL;
		}
		if (args.args_count < 1 || args.args[0] >= SIM_OF_IRQ_LINES) {
			dev_err(bus->root, "%pOF: line %u is not below %d\n",
				child, args.args_count ? args.args[0] : 0,
				SIM_OF_IRQ_LINES);
			return -EINVAL;
		}
		part->int_pins |= BIT(pin);
		hwirq[pin] = args.args[0];
	}
	return 0;
}

static int sim_of_parse_supplies(struct sim_bus *bus, struct sim_part *part,
				 struct device_node *child)
{
	struct device_node *np;
	unsigned int id;

	for (id = 0; id < 2; id++) {
		np = of_parse_phandle(child, sim_of_supply_props[id], 0);
		if (!np)
			continue;
		part->rail[id] = sim_of_find_rail(bus, np);
		of_node_put(np);
		if (!part->rail[id]) {
			dev_err(bus->root, "%pOF: %s is not one of the model's rails\n",
				child, sim_of_supply_props[id]);
			return -EINVAL;
		}
	}
	return 0;
}

static int sim_of_parse_part(struct sim_bus *bus, struct device_node *child,
			     struct device_node *ctrl,
			     const struct sim_part_info *info)
{
	irq_hw_number_t hwirq[SIM_PINS] = { 0 };
	struct sim_part *part;
	unsigned int i;
	u32 addr;
	int ret;

	if (bus->num_parts == SIM_MAX_PARTS) {
		dev_err(bus->root, "%pOF: more than %d parts\n", child, SIM_MAX_PARTS);
		return -EINVAL;
	}
	if (of_property_read_u32(child, "reg", &addr) ||
	    (addr != 0x1c && addr != 0x1d)) {
		dev_err(bus->root, "%pOF: reg must be 0x1c or 0x1d\n", child);
		return -EINVAL;
	}
	for (i = 0; i < bus->num_parts; i++) {
		if (bus->parts[i].addr == addr) {
			dev_err(bus->root, "%pOF: address 0x%x used twice\n",
				child, addr);
			return -EINVAL;
		}
	}
	part = &bus->parts[bus->num_parts];
	part->bus = bus;
	part->index = bus->num_parts;
	part->info = info;
	part->addr = addr;
	ret = sim_of_parse_pins(bus, part, child, ctrl, hwirq);
	if (ret)
		return ret;
	ret = sim_of_parse_supplies(bus, part, child);
	if (ret)
		return ret;
	sim_part_init_state(part, sim_load_seed());
	for (i = 0; i < SIM_PINS; i++) {
		part->pins[i].hwirq = hwirq[i];
		if (part->rail[i])
			part->supply_on[i] = part->rail[i]->on;
	}
	sim_timer_init(part);
	part->np = of_node_get(child);
	bus->num_parts++;
	return 0;
}

static int sim_of_parse_parts(struct sim_bus *bus, struct device_node *ctrl,
			      struct device_node *i2c_np)
{
	const struct sim_part_info *info;
	struct device_node *child;
	int ret;

	for_each_available_child_of_node(i2c_np, child) {
		info = sim_info_by_compatible(child);
		if (!info)
			continue;
		ret = sim_of_parse_part(bus, child, ctrl, info);
		if (ret) {
			of_node_put(child);
			return ret;
		}
	}
	return 0;
}

static int sim_of_register_rails(struct sim_bus *bus)
{
	unsigned int r;

	for (r = 0; r < bus->num_rails; r++) {
		struct sim_rail *rail = &bus->rails[r];
		struct regulator_config cfg = {};
		struct regulator_init_data *init;

		rail->desc.name = rail->np->name;
		rail->desc.ops = &sim_rail_ops;
		rail->desc.type = REGULATOR_VOLTAGE;
		/* No owner: rmmod must work while a driver holds a rail. */
		rail->desc.owner = NULL;
		init = of_get_regulator_init_data(bus->root, rail->np, &rail->desc);
		if (!init)
			return -ENOMEM;
		init->constraints.valid_ops_mask |= REGULATOR_CHANGE_STATUS;
		if (init->constraints.min_uV &&
		    init->constraints.min_uV == init->constraints.max_uV) {
			rail->desc.n_voltages = 1;
			rail->desc.fixed_uV = init->constraints.min_uV;
		}
		cfg.dev = bus->root;
		cfg.init_data = init;
		cfg.of_node = rail->np;
		cfg.driver_data = rail;
		rail->rdev = regulator_register(bus->root, &rail->desc, &cfg);
		if (IS_ERR(rail->rdev)) {
			int ret = PTR_ERR(rail->rdev);

			rail->rdev = NULL;
			dev_err(bus->root, "cannot register rail %pOF: %d\n",
				rail->np, ret);
			return ret;
		}
		sim_rail_lockdep_class(rail->rdev);
	}
	return 0;
}

void sim_of_rails_unregister(struct sim_bus *bus)
{
	unsigned int r;

	for (r = 0; r < bus->num_rails; r++) {
		if (bus->rails[r].rdev)
			regulator_unregister(bus->rails[r].rdev);
		bus->rails[r].rdev = NULL;
		of_node_put(bus->rails[r].np);
		bus->rails[r].np = NULL;
	}
}

static int sim_rails_show(struct seq_file *s, void *unused)
{
	struct sim_bus *bus = s->private;
	unsigned int r;

	for (r = 0; r < bus->num_rails; r++)
		seq_printf(s, "%s on=%d enables=%llu disables=%llu\n",
			   bus->rails[r].np->name, READ_ONCE(bus->rails[r].on),
			   bus->rails[r].enables, bus->rails[r].disables);
	return 0;
}
DEFINE_SHOW_ATTRIBUTE(sim_rails);

static int sim_of_probe(struct platform_device *pdev)
{
	struct device_node *np = pdev->dev.of_node, *i2c_np;
	struct sim_bus *bus;
	unsigned int i;
	int ret;

	if (!of_property_read_bool(np, "interrupt-controller")) {
		dev_err(&pdev->dev, "%pOF is not an interrupt-controller\n", np);
		return -EINVAL;
	}
	i2c_np = of_get_child_by_name(np, "i2c");
	if (!i2c_np) {
		dev_err(&pdev->dev, "%pOF has no i2c child node\n", np);
		return -EINVAL;
	}
	bus = kzalloc(sizeof(*bus), GFP_KERNEL);
	if (!bus) {
		of_node_put(i2c_np);
		return -ENOMEM;
	}
	bus->from_dt = true;
	bus->root = &pdev->dev;
	bus->irq_fwnode = of_fwnode_handle(np);
	bus->irq_lines = SIM_OF_IRQ_LINES;

	ret = sim_of_parse_rails(bus, np);
	if (!ret)
		ret = sim_of_parse_parts(bus, np, i2c_np);
	if (!ret && !bus->num_parts) {
		dev_err(&pdev->dev, "%pOF has no fsl,mma8451/2/3 child\n", i2c_np);
		ret = -ENODEV;
	}
	if (ret)
		goto fail;
	ret = sim_irq_setup(bus);
	if (ret)
		goto fail;
	ret = sim_of_register_rails(bus);
	if (ret)
		goto fail;

	ret = sim_add_adapter(bus, i2c_np);
	if (ret)
		goto fail;
	for (i = 0; i < bus->num_parts; i++)
		bus->parts[i].client = of_find_i2c_device_by_node(bus->parts[i].np);
	sim_debugfs_init(bus);
	debugfs_create_file("rails", 0444, bus->dbg_root, bus, &sim_rails_fops);
	platform_set_drvdata(pdev, bus);
	of_node_put(i2c_np);
	dev_info(&pdev->dev, "%u part(s) on i2c-%d from %pOF\n", bus->num_parts,
		 bus->adap.nr, np);
	return 0;

fail:
	sim_teardown(bus);
	of_node_put(i2c_np);
	return ret;
}

static void sim_of_remove(struct platform_device *pdev)
{
	sim_teardown(platform_get_drvdata(pdev));
}

static const struct of_device_id sim_of_match[] = {
	{ .compatible = SIM_OF_COMPATIBLE },
	{ }
};
MODULE_DEVICE_TABLE(of, sim_of_match);

static struct platform_driver sim_of_driver = {
	.driver = {
		.name = "mma845x-sim",
		.of_match_table = sim_of_match,
	},
	.probe = sim_of_probe,
	/* the void callback; sim_compat.h picks its name */
	.SIM_PLATFORM_REMOVE = sim_of_remove,
};

static int sim_of_match_bound(struct device *dev, void *data)
{
	return 1;
}

int sim_of_register(void)
{
	int ret;

	ret = platform_driver_register(&sim_of_driver);
	if (ret)
		return ret;
	/* a board the probe refused leaves nothing to test: fail the load */
	if (!driver_for_each_device(&sim_of_driver.driver, NULL, NULL,
				    sim_of_match_bound)) {
		platform_driver_unregister(&sim_of_driver);
		pr_err("mma845x_sim: the device-tree board did not probe (see above)\n");
		return -ENODEV;
	}
	return 0;
}

void sim_of_unregister(void)
{
	platform_driver_unregister(&sim_of_driver);
}
