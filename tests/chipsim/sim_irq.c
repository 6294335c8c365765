// SPDX-License-Identifier: GPL-2.0
/*
 * The INT1/INT2 pins of the simulated parts and the lines they drive, seen
 * by the host through an interrupt domain of the model's own. A line is a
 * wire with a pull-up: one pin or several (a board may tie the open-drain
 * outputs of two parts together) set its level, and the chip emulates what
 * a GPIO interrupt controller does with it: a level request fires while the
 * line sits at that level (and again on unmask if it still does), an edge
 * request fires on transitions.
 *
 * Locking: a part's lock guards its registers and so what its pins drive;
 * the bus's line_lock guards every line and the pins' drive state, and is
 * taken inside a part's lock, never the other way round. Interrupts are
 * raised from the irq_work with neither held.
 */
#include <linux/debugfs.h>
#include <linux/delay.h>
#include <linux/interrupt.h>
#include <linux/irq.h>
#include <linux/irqdomain.h>
#include <linux/mutex.h>
#include <linux/seq_file.h>

#include "mma845x_sim.h"

static DEFINE_MUTEX(sim_irq_test_lock);

unsigned int sim_pin_virq(const struct sim_pin *pin)
{
	return pin->line ? pin->line->virq : 0;
}

static bool sim_line_level_active(const struct sim_line *line)
{
	switch (line->trigger) {
	case IRQ_TYPE_LEVEL_HIGH:
		return line->level_high;
	case IRQ_TYPE_LEVEL_LOW:
		return !line->level_high;
	default:
		return false;
	}
}

static bool sim_line_wants_fire(const struct sim_line *line)
{
	if (!line->virq || line->masked)
		return false;
	if (line->edge_pending)
		return true;
	return sim_line_level_active(line) && !line->storm_hold;
}

/* A line event counts on every part with a pin on the line. */
static void sim_line_count(struct sim_line *line, enum sim_counter_id id)
{
	unsigned int i;

	for (i = 0; i < line->num_pins; i++)
		line->pins[i]->counters[id]++;
}

/*
 * Called with line_lock held, after a pin's drive or the line's trigger
 * changed: the wired-AND of the drives (the pull-up gives high when no pin
 * pulls low), the edges and levels it makes for the host. True when the
 * line wants to fire.
 */
static bool sim_line_update(struct sim_line *line)
{
	bool low = false, high = false, asserted = false;
	bool was_active, active, idle, level;
	unsigned int i;

	for (i = 0; i < line->num_pins; i++) {
		low |= line->pins[i]->drive == SIM_DRIVE_LOW;
		high |= line->pins[i]->drive == SIM_DRIVE_HIGH;
		asserted |= line->pins[i]->asserted;
	}
	/* a push-pull pin driving high against a pin pulling low: low wins */
	if (high && low && !line->contention) {
		sim_line_count(line, SIM_CNT_IRQ_LINE_CONTENTION);
		pr_warn_ratelimited("mma845x_sim: line %lu: a push-pull pin drives high while another pulls low\n",
				    line->hwirq);
	}
	line->contention = high && low;
	level = !low;

	was_active = sim_line_level_active(line);
	if (level != line->level_high) {
		if ((level && (line->trigger & IRQ_TYPE_EDGE_RISING)) ||
		    (!level && (line->trigger & IRQ_TYPE_EDGE_FALLING))) {
			if (line->masked && line->in_use)
				sim_line_count(line, SIM_CNT_IRQ_WHILE_MASKED);
			line->edge_pending = true;
		}
		line->level_high = level;
	}
	active = sim_line_level_active(line);
	if (active && !was_active && line->masked && line->in_use)
		sim_line_count(line, SIM_CNT_IRQ_WHILE_MASKED);
	if (!active) {
		line->storm_hold = false;
		line->storm_fires = 0;
	}
	idle = !asserted && active;
	if (idle && !line->idle_active) {
		sim_line_count(line, SIM_CNT_IRQ_IDLE_ACTIVE);
		pr_warn_ratelimited("mma845x_sim: line %lu is active at idle: trigger type %u does not match IPOL\n",
				    line->hwirq, line->trigger);
	}
	line->idle_active = idle;
	return sim_line_wants_fire(line);
}

/* Called with the part's lock held, after anything that may move a pin. */
void sim_update_lines(struct sim_part *part)
{
	u8 src = sim_peek_reg(part, SIM_REG_INT_SOURCE);
	u8 route = part->regs[SIM_REG_CTRL5];
	bool ipol = part->regs[SIM_REG_CTRL3] & SIM_CTRL3_IPOL;
	bool od = part->regs[SIM_REG_CTRL3] & SIM_CTRL3_PP_OD;
	bool powered = sim_powered(part), kick = false;
	struct sim_bus *bus = part->bus;
	unsigned int i;

	for (i = 0; i < SIM_PINS; i++) {
		struct sim_pin *pin = &part->pins[i];
		enum sim_drive drive;
		bool asserted, high;

		if (!pin->line)
			continue;
		asserted = powered && (i == 0 ? src & route : src & ~route);
		/*
		 * The pin's level is IPOL when asserted and the other one at
		 * rest. Push-pull drives both; open drain only pulls low and
		 * leaves the high level to the pull-up. An unpowered part
		 * drives nothing.
		 */
		high = asserted == ipol;
		if (!powered)
			drive = SIM_DRIVE_NONE;
		else if (!high)
			drive = SIM_DRIVE_LOW;
		else
			drive = od ? SIM_DRIVE_NONE : SIM_DRIVE_HIGH;
		raw_spin_lock(&bus->line_lock);
		pin->drive = drive;
		pin->asserted = asserted;
		kick |= sim_line_update(pin->line);
		raw_spin_unlock(&bus->line_lock);
	}
	if (kick)
		irq_work_queue(&bus->irq_work);
}

/*
 * Called with the part's lock held: a reset or power cut drops the edges its
 * lines latched, on a line of its own (another part's edge on a shared line
 * stays latched).
 */
void sim_clear_pin_state(struct sim_part *part)
{
	unsigned int i;

	for (i = 0; i < SIM_PINS; i++) {
		struct sim_line *line = part->pins[i].line;

		if (!line || line->num_pins != 1)
			continue;
		raw_spin_lock(&part->bus->line_lock);
		line->edge_pending = false;
		line->storm_hold = false;
		line->storm_fires = 0;
		raw_spin_unlock(&part->bus->line_lock);
	}
}

/*
 * The part's counters with its pins' line events added (@c has the part's
 * own), or with @reset those events cleared.
 */
void sim_pin_counters(struct sim_part *part, u64 *c, bool reset)
{
	unsigned long flags;
	unsigned int i, k;

	raw_spin_lock_irqsave(&part->bus->line_lock, flags);
	for (i = 0; i < SIM_PINS; i++) {
		for (k = 0; k < SIM_CNT_NUM; k++) {
			if (c)
				c[k] += part->pins[i].counters[k];
			if (reset)
				part->pins[i].counters[k] = 0;
		}
	}
	raw_spin_unlock_irqrestore(&part->bus->line_lock, flags);
}

/*
 * debugfs "lines": one line per line in use, its hwirq, virq, the level the
 * host sees, its trigger and mask, and the pins on it as part.INTn=drive.
 */
static int sim_lines_show(struct seq_file *s, void *unused)
{
	static const char drives[] = { 'z', 'h', 'l' };
	struct sim_bus *bus = s->private;
	struct sim_line copy;
	char pins[SIM_MAX_LINES][4];
	unsigned long flags;
	unsigned int l, i;

	for (l = 0; l < bus->num_lines; l++) {
		raw_spin_lock_irqsave(&bus->line_lock, flags);
		copy = bus->lines[l];
		for (i = 0; i < copy.num_pins; i++) {
			pins[i][0] = '0' + copy.pins[i]->part->index;
			pins[i][1] = '1' + copy.pins[i]->index;
			pins[i][2] = drives[copy.pins[i]->drive];
		}
		raw_spin_unlock_irqrestore(&bus->line_lock, flags);
		seq_printf(s, "%lu virq=%u level=%d trigger=%u masked=%d in_use=%d pins=",
			   copy.hwirq, copy.virq, copy.level_high, copy.trigger,
			   copy.masked, copy.in_use);
		for (i = 0; i < copy.num_pins; i++)
			seq_printf(s, "%s%c.INT%c=%c", i ? "," : "", pins[i][0],
				   pins[i][1], pins[i][2]);
		seq_putc(s, '\n');
	}
	return 0;
}
DEFINE_SHOW_ATTRIBUTE(sim_lines);

void sim_irq_debugfs_init(struct sim_bus *bus)
{
	debugfs_create_file("lines", 0444, bus->dbg_root, bus, &sim_lines_fops);
}

static bool sim_storm_check(struct sim_line *line)
{
	if (++line->storm_fires <= SIM_STORM_FIRES)
		return false;
	line->storm_hold = true;
	sim_line_count(line, SIM_CNT_IRQ_STORMS);
	pr_warn_ratelimited("mma845x_sim: line %lu storm: held after %u fires in a row until the line goes inactive\n",
			    line->hwirq, SIM_STORM_FIRES);
	return true;
}

static void sim_line_count_irq(struct sim_line *line)
{
	unsigned int i;

	for (i = 0; i < line->num_pins; i++) {
		struct sim_pin *pin = line->pins[i];

		pin->counters[SIM_CNT_IRQS_INT1 + pin->index]++;
	}
}

static void sim_irq_work_fn(struct irq_work *work)
{
	struct sim_bus *bus = container_of(work, struct sim_bus, irq_work);
	unsigned long flags;
	unsigned int l;

	for (l = 0; l < bus->num_lines; l++) {
		struct sim_line *line = &bus->lines[l];
		bool fire;

		raw_spin_lock_irqsave(&bus->line_lock, flags);
		fire = sim_line_wants_fire(line);
		if (fire) {
			if (line->edge_pending)
				line->edge_pending = false;
			else if (sim_storm_check(line))
				fire = false;
		}
		if (fire) {
			sim_line_count_irq(line);
			line->delivering = true;
		}
		raw_spin_unlock_irqrestore(&bus->line_lock, flags);
		if (!fire)
			continue;
		generic_handle_irq_safe(line->virq);
		raw_spin_lock_irqsave(&bus->line_lock, flags);
		line->delivering = false;
		raw_spin_unlock_irqrestore(&bus->line_lock, flags);
	}
}

static void sim_irq_mask(struct irq_data *d)
{
	struct sim_line *line = irq_data_get_irq_chip_data(d);
	unsigned long flags;

	raw_spin_lock_irqsave(&line->bus->line_lock, flags);
	line->masked = true;
	/* the flow handler masks a level line it delivers until handled */
	if (line->delivering && sim_line_level_active(line))
		line->flow_masked = true;
	raw_spin_unlock_irqrestore(&line->bus->line_lock, flags);
}

static void sim_irq_unmask(struct irq_data *d)
{
	struct sim_line *line = irq_data_get_irq_chip_data(d);
	unsigned long flags;
	bool kick;

	raw_spin_lock_irqsave(&line->bus->line_lock, flags);
	line->masked = false;
	/* the handlers are done and the level is still there: they run again */
	if (line->flow_masked && sim_line_level_active(line))
		sim_line_count(line, SIM_CNT_IRQ_LEFT_ASSERTED);
	line->flow_masked = false;
	kick = sim_line_wants_fire(line);
	raw_spin_unlock_irqrestore(&line->bus->line_lock, flags);
	if (kick)
		irq_work_queue(&line->bus->irq_work);
}

/* Edges are consumed when delivered; handle_edge_irq still wants an ack. */
static void sim_irq_ack(struct irq_data *d)
{
}

static int sim_irq_request_resources(struct irq_data *d)
{
	struct sim_line *line = irq_data_get_irq_chip_data(d);
	unsigned long flags;

	raw_spin_lock_irqsave(&line->bus->line_lock, flags);
	line->in_use = true;
	raw_spin_unlock_irqrestore(&line->bus->line_lock, flags);
	return 0;
}

static void sim_irq_release_resources(struct irq_data *d)
{
	struct sim_line *line = irq_data_get_irq_chip_data(d);
	unsigned long flags;

	raw_spin_lock_irqsave(&line->bus->line_lock, flags);
	line->in_use = false;
	line->flow_masked = false;
	raw_spin_unlock_irqrestore(&line->bus->line_lock, flags);
}

/*
 * A wake-capable controller: the model keeps no wake state of its own (its
 * lines fire in any system state), it counts the requests so a test sees
 * what a driver armed for sleep.
 */
static int sim_irq_set_wake(struct irq_data *d, unsigned int on)
{
	struct sim_line *line = irq_data_get_irq_chip_data(d);
	unsigned long flags;

	raw_spin_lock_irqsave(&line->bus->line_lock, flags);
	sim_line_count(line, on ? SIM_CNT_IRQ_WAKE_ENABLES :
		       SIM_CNT_IRQ_WAKE_DISABLES);
	raw_spin_unlock_irqrestore(&line->bus->line_lock, flags);
	return 0;
}

static int sim_irq_set_type(struct irq_data *d, unsigned int type)
{
	struct sim_line *line = irq_data_get_irq_chip_data(d);
	unsigned long flags;
	bool kick;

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

	raw_spin_lock_irqsave(&line->bus->line_lock, flags);
	line->trigger = type;
	line->edge_pending = false;
	line->storm_hold = false;
	line->storm_fires = 0;
	line->idle_active = false;
	kick = sim_line_update(line);
	raw_spin_unlock_irqrestore(&line->bus->line_lock, flags);
	if (kick)
		irq_work_queue(&line->bus->irq_work);
	return IRQ_SET_MASK_OK;
}

static struct irq_chip sim_irq_chip = {
	.name = "mma845x-sim",
	.irq_ack = sim_irq_ack,
	.irq_mask = sim_irq_mask,
	.irq_unmask = sim_irq_unmask,
	.irq_set_type = sim_irq_set_type,
	.irq_set_wake = sim_irq_set_wake,
	.irq_request_resources = sim_irq_request_resources,
	.irq_release_resources = sim_irq_release_resources,
};

static struct sim_line *sim_line_of(struct sim_bus *bus, irq_hw_number_t hw)
{
	unsigned int l;

	for (l = 0; l < bus->num_lines; l++)
		if (bus->lines[l].hwirq == hw)
			return &bus->lines[l];
	return NULL;
}

static int sim_irq_map(struct irq_domain *d, unsigned int virq,
		       irq_hw_number_t hw)
{
	struct sim_line *line = sim_line_of(d->host_data, hw);

	/* a line no pin of a simulated part drives */
	if (!line)
		return -EINVAL;
	irq_set_chip_data(virq, line);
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

static bool shared_line;
module_param(shared_line, bool, 0444);
MODULE_PARM_DESC(shared_line, "parameter mode: every part's INT1 on line 0, one wire for all");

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

/* Gathers the wired pins on their lines: pins naming one hwirq share it. */
static void sim_irq_wire(struct sim_bus *bus)
{
	unsigned int p, i;

	for (p = 0; p < bus->num_parts; p++) {
		for (i = 0; i < SIM_PINS; i++) {
			struct sim_pin *pin = &bus->parts[p].pins[i];
			struct sim_line *line;

			if (!pin->wired)
				continue;
			line = sim_line_of(bus, pin->hwirq);
			if (!line) {
				line = &bus->lines[bus->num_lines++];
				line->bus = bus;
				line->hwirq = pin->hwirq;
				line->masked = true;
				line->level_high = true;
				line->trigger = IRQ_TYPE_LEVEL_LOW;
			}
			line->pins[line->num_pins++] = pin;
			pin->line = line;
		}
	}
}

int sim_irq_setup(struct sim_bus *bus)
{
	unsigned int p, i, l, type;
	unsigned long flags;
	int ret;

	if (bus->from_dt && (irq_type || shared_line)) {
		pr_err("mma845x_sim: irq_type and shared_line must stay unset with a device tree: its interrupts give the lines and types\n");
		return -EINVAL;
	}
	ret = sim_irq_param_type(&type);
	if (ret)
		return ret;

	raw_spin_lock_init(&bus->line_lock);
	init_irq_work(&bus->irq_work, sim_irq_work_fn);
	/*
	 * Parameters wire part p's pins to lines 2p and 2p + 1, or with
	 * shared_line every INT1 to line 0; a device tree says.
	 */
	if (!bus->from_dt) {
		bus->irq_fwnode = irq_domain_alloc_named_fwnode("mma845x-sim");
		if (!bus->irq_fwnode)
			return -ENOMEM;
		bus->irq_lines = bus->num_parts * SIM_PINS;
		for (p = 0; p < bus->num_parts; p++)
			for (i = 0; i < SIM_PINS; i++)
				bus->parts[p].pins[i].hwirq =
					i == 0 && shared_line ? 0 : p * SIM_PINS + i;
	}
	sim_irq_wire(bus);
	bus->irq_domain = irq_domain_create_linear(bus->irq_fwnode,
						   bus->irq_lines,
						   &sim_irq_domain_ops, bus);
	if (!bus->irq_domain) {
		if (!bus->from_dt)
			irq_domain_free_fwnode(bus->irq_fwnode);
		bus->irq_fwnode = NULL;
		return -ENOMEM;
	}
	for (l = 0; l < bus->num_lines; l++) {
		struct sim_line *line = &bus->lines[l];
		unsigned int virq;

		virq = irq_create_mapping(bus->irq_domain, line->hwirq);
		if (!virq)
			return -ENOMEM;
		raw_spin_lock_irqsave(&bus->line_lock, flags);
		line->virq = virq;
		raw_spin_unlock_irqrestore(&bus->line_lock, flags);
		/*
		 * The type firmware states for the line (the part resets to
		 * IPOL = 0, active low; a DT's mapping sets its own later);
		 * none leaves it to the driver's request.
		 */
		if (type != IRQ_TYPE_NONE)
			irq_set_irq_type(virq, type);
	}
	/* the pins' drive as the parts stand now */
	for (p = 0; p < bus->num_parts; p++) {
		struct sim_part *part = &bus->parts[p];

		raw_spin_lock_irqsave(&part->lock, flags);
		sim_update_lines(part);
		raw_spin_unlock_irqrestore(&part->lock, flags);
	}
	return 0;
}

void sim_irq_teardown(struct sim_bus *bus)
{
	unsigned int p, i, l;

	mutex_lock(&sim_irq_test_lock);
	for (p = 0; p < bus->num_parts; p++) {
		for (i = 0; i < SIM_PINS; i++) {
			struct sim_pin *pin = &bus->parts[p].pins[i];

			if (pin->test_requested)
				free_irq(pin->line->virq, pin);
			pin->test_requested = false;
		}
	}
	mutex_unlock(&sim_irq_test_lock);
	irq_work_sync(&bus->irq_work);
	for (l = 0; l < bus->num_lines; l++) {
		struct sim_line *line = &bus->lines[l];

		if (line->virq)
			irq_dispose_mapping(line->virq);
		line->virq = 0;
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
	unsigned int hold_ms = READ_ONCE(pin->part->test_hold_ms);
	unsigned long flags;

	if (hold_ms)
		msleep(hold_ms);
	raw_spin_lock_irqsave(&pin->part->lock, flags);
	pin->part->counters[SIM_CNT_IRQ_TEST_HANDLED]++;
	raw_spin_unlock_irqrestore(&pin->part->lock, flags);
	return IRQ_HANDLED;
}

static void sim_irq_test_free(struct sim_part *part)
{
	unsigned int i;

	for (i = 0; i < SIM_PINS; i++) {
		struct sim_pin *pin = &part->pins[i];

		if (pin->test_requested)
			free_irq(pin->line->virq, pin);
		pin->test_requested = false;
	}
}

/*
 * The model's own stand-in for a driver: a oneshot threaded handler that
 * only counts, so scenarios can watch the line emulation without a driver.
 * On a shared line it asks to share, so each part of the line may have one.
 * @trigger 0 releases the lines.
 */
int sim_irq_test_set(struct sim_part *part, unsigned int trigger)
{
	unsigned int i;
	int ret = 0;

	mutex_lock(&sim_irq_test_lock);
	sim_irq_test_free(part);
	part->test_trigger = 0;
	for (i = 0; trigger && i < SIM_PINS; i++) {
		struct sim_pin *pin = &part->pins[i];
		unsigned long flags = IRQF_ONESHOT | trigger;

		if (!pin->line)
			continue;
		if (pin->line->num_pins > 1)
			flags |= IRQF_SHARED;
		ret = request_threaded_irq(pin->line->virq, NULL,
					   sim_irq_test_thread, flags,
					   "mma845x-sim-test", pin);
		if (ret)
			break;
		pin->test_requested = true;
	}
	if (ret)
		sim_irq_test_free(part);
	else
		part->test_trigger = trigger;
	mutex_unlock(&sim_irq_test_lock);
	return ret;
}
