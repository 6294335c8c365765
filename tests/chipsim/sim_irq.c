// SPDX-License-Identifier: GPL-2.0
/*
 * The INT1/INT2 lines of the simulated parts, seen by the host through an
 * interrupt domain of the model's own. The chip emulates what a GPIO
 * interrupt controller does with a real line: a level request fires while
 * the line sits at that level (and again on unmask if it still does), an
 * edge request fires on transitions.
 */
#include <linux/interrupt.h>
#include <linux/irq.h>
#include <linux/irqdomain.h>
#include <linux/mutex.h>

#include "mma845x_sim.h"

static DEFINE_MUTEX(sim_irq_test_lock);

static bool sim_pin_level_active(const struct sim_pin *pin)
{
	switch (pin->trigger) {
	case IRQ_TYPE_LEVEL_HIGH:
		return pin->level_high;
	case IRQ_TYPE_LEVEL_LOW:
		return !pin->level_high;
	default:
		return false;
	}
}

static bool sim_pin_wants_fire(const struct sim_pin *pin)
{
	if (!pin->wired || !pin->virq || pin->masked)
		return false;
	if (pin->edge_pending)
		return true;
	return sim_pin_level_active(pin) && !pin->storm_hold;
}

/* Called with the part's lock held, after anything that may move a line. */
void sim_update_lines(struct sim_part *part)
{
	u8 src = sim_peek_reg(part, SIM_REG_INT_SOURCE);
	u8 route = part->regs[SIM_REG_CTRL5];
	bool ipol = part->regs[SIM_REG_CTRL3] & SIM_CTRL3_IPOL;
	bool powered = sim_powered(part), kick = false;
	unsigned int i;

	for (i = 0; i < SIM_PINS; i++) {
		struct sim_pin *pin = &part->pins[i];
		bool asserted, level, idle;

		if (!pin->wired)
			continue;
		asserted = powered && (i == 0 ? src & route : src & ~route);
		/*
		 * Push-pull drives the IPOL level when asserted and the other
		 * one at rest; open drain only pulls low, and the pull-up
		 * supplies the high level, which looks the same to the host.
		 * An unpowered part leaves the line to the pull-up.
		 */
		level = powered ? asserted == ipol : true;
		if (level != pin->level_high) {
			if ((level && (pin->trigger & IRQ_TYPE_EDGE_RISING)) ||
			    (!level && (pin->trigger & IRQ_TYPE_EDGE_FALLING)))
				pin->edge_pending = true;
			pin->level_high = level;
		}
		if (!sim_pin_level_active(pin)) {
			pin->storm_hold = false;
			pin->storm_fires = 0;
		}
		idle = !asserted && sim_pin_level_active(pin);
		if (idle && !pin->idle_active) {
			part->counters[SIM_CNT_IRQ_IDLE_ACTIVE]++;
			pr_warn_ratelimited("mma845x_sim %u: INT%u is active at idle: trigger type %u does not match IPOL=%d\n",
					    part->index, i + 1, pin->trigger, ipol);
		}
		pin->idle_active = idle;
		kick |= sim_pin_wants_fire(pin);
	}
	if (kick)
		irq_work_queue(&part->bus->irq_work);
}

/* Called with the lock held: a reset or power cut drops latched edges. */
void sim_clear_pin_state(struct sim_part *part)
{
	unsigned int i;

	for (i = 0; i < SIM_PINS; i++) {
		part->pins[i].edge_pending = false;
		part->pins[i].storm_hold = false;
		part->pins[i].storm_fires = 0;
	}
}

static bool sim_storm_check(struct sim_part *part, struct sim_pin *pin)
{
	ktime_t now = ktime_get();

	if (ktime_ms_delta(now, pin->storm_window) >= MSEC_PER_SEC) {
		pin->storm_window = now;
		pin->storm_fires = 0;
	}
	if (++pin->storm_fires <= SIM_STORM_FIRES_PER_S)
		return false;
	pin->storm_hold = true;
	part->counters[SIM_CNT_IRQ_STORMS]++;
	pr_warn_ratelimited("mma845x_sim %u: INT%u storm: held after %u fires in 1 s until the line goes inactive\n",
			    part->index, pin->index + 1, SIM_STORM_FIRES_PER_S);
	return true;
}

static void sim_irq_work_fn(struct irq_work *work)
{
	struct sim_bus *bus = container_of(work, struct sim_bus, irq_work);
	unsigned int p, i;

	for (p = 0; p < bus->num_parts; p++) {
		struct sim_part *part = &bus->parts[p];

		for (i = 0; i < SIM_PINS; i++) {
			struct sim_pin *pin = &part->pins[i];
			unsigned long flags;
			bool fire;

			raw_spin_lock_irqsave(&part->lock, flags);
			fire = sim_pin_wants_fire(pin);
			if (fire) {
				if (pin->edge_pending)
					pin->edge_pending = false;
				else if (sim_storm_check(part, pin))
					fire = false;
			}
			if (fire)
				part->counters[SIM_CNT_IRQS_INT1 + i]++;
			raw_spin_unlock_irqrestore(&part->lock, flags);
			if (fire)
				generic_handle_irq_safe(pin->virq);
		}
	}
}

static void sim_irq_mask(struct irq_data *d)
{
	struct sim_pin *pin = irq_data_get_irq_chip_data(d);
	unsigned long flags;

	raw_spin_lock_irqsave(&pin->part->lock, flags);
	pin->masked = true;
	raw_spin_unlock_irqrestore(&pin->part->lock, flags);
}

static void sim_irq_unmask(struct irq_data *d)
{
	struct sim_pin *pin = irq_data_get_irq_chip_data(d);
	unsigned long flags;
	bool kick;

	raw_spin_lock_irqsave(&pin->part->lock, flags);
	pin->masked = false;
	kick = sim_pin_wants_fire(pin);
	raw_spin_unlock_irqrestore(&pin->part->lock, flags);
	if (kick)
		irq_work_queue(&pin->part->bus->irq_work);
}

/* Edges are consumed when delivered; handle_edge_irq still wants an ack. */
static void sim_irq_ack(struct irq_data *d)
{
}

/*
 * A wake-capable controller: the model keeps no wake state of its own (its
 * lines fire in any system state), it counts the requests so a test sees
 * what a driver armed for sleep.
 */
static int sim_irq_set_wake(struct irq_data *d, unsigned int on)
{
	struct sim_pin *pin = irq_data_get_irq_chip_data(d);
	unsigned long flags;

	raw_spin_lock_irqsave(&pin->part->lock, flags);
	pin->part->counters[on ? SIM_CNT_IRQ_WAKE_ENABLES :
			    SIM_CNT_IRQ_WAKE_DISABLES]++;
	raw_spin_unlock_irqrestore(&pin->part->lock, flags);
	return 0;
}

static int sim_irq_set_type(struct irq_data *d, unsigned int type)
{
	struct sim_pin *pin = irq_data_get_irq_chip_data(d);
	unsigned long flags;

	type &= IRQ_TYPE_SENSE_MASK;
	if (type == IRQ_TYPE_NONE)
		return 0;
	if ((type & IRQ_TYPE_LEVEL_MASK) == IRQ_TYPE_LEVEL_MASK ||
	    ((type & IRQ_TYPE_LEVEL_MASK) && (type & IRQ_TYPE_EDGE_BOTH)))
		return -EINVAL;
	if (type & IRQ_TYPE_LEVEL_MASK)
		irq_set_handler_locked(d, handle_level_irq);
	else
		irq_set_handler_locked(d, handle_edge_irq);

	raw_spin_lock_irqsave(&pin->part->lock, flags);
	pin->trigger = type;
	pin->edge_pending = false;
	pin->storm_hold = false;
	pin->storm_fires = 0;
	pin->idle_active = false;
	sim_update_lines(pin->part);
	raw_spin_unlock_irqrestore(&pin->part->lock, flags);
	return IRQ_SET_MASK_OK;
}

static struct irq_chip sim_irq_chip = {
	.name = "mma845x-sim",
	.irq_ack = sim_irq_ack,
	.irq_mask = sim_irq_mask,
	.irq_unmask = sim_irq_unmask,
	.irq_set_type = sim_irq_set_type,
	.irq_set_wake = sim_irq_set_wake,
};

static int sim_irq_map(struct irq_domain *d, unsigned int virq,
		       irq_hw_number_t hw)
{
	struct sim_bus *bus = d->host_data;
	struct sim_pin *pin = NULL;
	unsigned int p, i;

	for (p = 0; p < bus->num_parts && !pin; p++)
		for (i = 0; i < SIM_PINS && !pin; i++)
			if (bus->parts[p].pins[i].wired &&
			    bus->parts[p].pins[i].hwirq == hw)
				pin = &bus->parts[p].pins[i];
	/* a line no pin of a simulated part drives */
	if (!pin)
		return -EINVAL;
	irq_set_chip_data(virq, pin);
	irq_set_chip_and_handler(virq, &sim_irq_chip, handle_level_irq);
	irq_set_noprobe(virq);
	return 0;
}

static const struct irq_domain_ops sim_irq_domain_ops = {
	.map = sim_irq_map,
	.xlate = irq_domain_xlate_twocell,
};

/* The trigger type firmware gives the lines in parameter mode (a DT says its own). */
static char *irq_type;
module_param(irq_type, charp, 0444);
MODULE_PARM_DESC(irq_type, "parameter mode: level-low (default), level-high, edge-rising, edge-falling or none");

static int sim_irq_param_type(unsigned int *type)
{
	static const struct {
		const char *name;
		unsigned int type;
	} types[] = {
		{ "level-low", IRQ_TYPE_LEVEL_LOW },
		{ "level-high", IRQ_TYPE_LEVEL_HIGH },
		{ "edge-rising", IRQ_TYPE_EDGE_RISING },
		{ "edge-falling", IRQ_TYPE_EDGE_FALLING },
		{ "none", IRQ_TYPE_NONE },
	};
	unsigned int i;

	*type = IRQ_TYPE_LEVEL_LOW;
	if (!irq_type)
		return 0;
	for (i = 0; i < ARRAY_SIZE(types); i++) {
		if (!strcmp(irq_type, types[i].name)) {
			*type = types[i].type;
			return 0;
		}
	}
	pr_err("mma845x_sim: irq_type '%s' is not level-low, level-high, edge-rising, edge-falling or none\n",
	       irq_type);
	return -EINVAL;
}

int sim_irq_setup(struct sim_bus *bus)
{
	unsigned int p, i, type;
	int ret;

	if (bus->from_dt && irq_type) {
		pr_err("mma845x_sim: irq_type must stay unset with a device tree: its interrupts give the type\n");
		return -EINVAL;
	}
	ret = sim_irq_param_type(&type);
	if (ret)
		return ret;

	init_irq_work(&bus->irq_work, sim_irq_work_fn);
	/* Parameters wire part p's pins to lines 2p and 2p + 1; a device tree says. */
	if (!bus->from_dt) {
		bus->irq_fwnode = irq_domain_alloc_named_fwnode("mma845x-sim");
		if (!bus->irq_fwnode)
			return -ENOMEM;
		bus->irq_lines = bus->num_parts * SIM_PINS;
		for (p = 0; p < bus->num_parts; p++)
			for (i = 0; i < SIM_PINS; i++)
				bus->parts[p].pins[i].hwirq = p * SIM_PINS + i;
	}
	bus->irq_domain = irq_domain_create_linear(bus->irq_fwnode,
						   bus->irq_lines,
						   &sim_irq_domain_ops, bus);
	if (!bus->irq_domain) {
		if (!bus->from_dt)
			irq_domain_free_fwnode(bus->irq_fwnode);
		bus->irq_fwnode = NULL;
		return -ENOMEM;
	}
	for (p = 0; p < bus->num_parts; p++) {
		for (i = 0; i < SIM_PINS; i++) {
			struct sim_pin *pin = &bus->parts[p].pins[i];
			unsigned int virq;

			if (!pin->wired)
				continue;
			virq = irq_create_mapping(bus->irq_domain, pin->hwirq);
			if (!virq)
				return -ENOMEM;
			pin->virq = virq;
			/*
			 * The type firmware states for the line (the part resets
			 * to IPOL = 0, active low; a DT's mapping sets its own
			 * later); none leaves it to the driver's request.
			 */
			if (type != IRQ_TYPE_NONE)
				irq_set_irq_type(virq, type);
		}
	}
	return 0;
}

void sim_irq_teardown(struct sim_bus *bus)
{
	unsigned int p, i;

	mutex_lock(&sim_irq_test_lock);
	for (p = 0; p < bus->num_parts; p++) {
		for (i = 0; i < SIM_PINS; i++) {
			struct sim_pin *pin = &bus->parts[p].pins[i];

			if (pin->test_requested)
				free_irq(pin->virq, pin);
			pin->test_requested = false;
		}
	}
	mutex_unlock(&sim_irq_test_lock);
	irq_work_sync(&bus->irq_work);
	for (p = 0; p < bus->num_parts; p++) {
		for (i = 0; i < SIM_PINS; i++) {
			struct sim_pin *pin = &bus->parts[p].pins[i];

			if (pin->virq)
				irq_dispose_mapping(pin->virq);
			pin->virq = 0;
		}
	}
	if (bus->irq_domain)
		irq_domain_remove(bus->irq_domain);
	bus->irq_domain = NULL;
	if (bus->irq_fwnode && !bus->from_dt)
		irq_domain_free_fwnode(bus->irq_fwnode);
	bus->irq_fwnode = NULL;
}

static irqreturn_t sim_irq_test_thread(int irq, void *data)
{
	struct sim_pin *pin = data;
	unsigned long flags;

	raw_spin_lock_irqsave(&pin->part->lock, flags);
	pin->part->counters[SIM_CNT_IRQ_TEST_HANDLED]++;
	raw_spin_unlock_irqrestore(&pin->part->lock, flags);
	return IRQ_HANDLED;
}

/*
 * The model's own stand-in for a driver: a oneshot threaded handler that
 * only counts, so scenarios can watch the line emulation without a driver.
 * @trigger 0 releases the lines.
 */
int sim_irq_test_set(struct sim_part *part, unsigned int trigger)
{
	unsigned int i;
	int ret = 0;

	mutex_lock(&sim_irq_test_lock);
	for (i = 0; i < SIM_PINS; i++) {
		struct sim_pin *pin = &part->pins[i];

		if (pin->test_requested)
			free_irq(pin->virq, pin);
		pin->test_requested = false;
	}
	part->test_trigger = 0;
	for (i = 0; trigger && i < SIM_PINS; i++) {
		struct sim_pin *pin = &part->pins[i];

		if (!pin->virq)
			continue;
		ret = request_threaded_irq(pin->virq, NULL, sim_irq_test_thread,
					   IRQF_ONESHOT | trigger,
					   "mma845x-sim-test", pin);
		if (ret)
			break;
		pin->test_requested = true;
	}
	if (ret) {
		for (i = 0; i < SIM_PINS; i++) {
			struct sim_pin *pin = &part->pins[i];

			if (pin->test_requested)
				free_irq(pin->virq, pin);
			pin->test_requested = false;
		}
	} else {
		part->test_trigger = trigger;
	}
	mutex_unlock(&sim_irq_test_lock);
	return ret;
}
