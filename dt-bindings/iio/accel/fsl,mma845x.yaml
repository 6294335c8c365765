# SPDX-License-Identifier: (GPL-2.0-only OR BSD-2-Clause)
%YAML 1.2
---
$id: http://devicetree.org/schemas/iio/accel/fsl,mma845x.yaml#
$schema: http://devicetree.org/meta-schemas/core.yaml#

title: NXP MMA8451Q, MMA8452Q and MMA8453Q 3-axis accelerometers

maintainers:
  - mma845x project <mma845x@example.invalid>

description: |
  Digital 3-axis accelerometers on I2C with 14-bit (MMA8451Q), 12-bit (MMA8452Q)
  or 10-bit (MMA8453Q) output, ranges of 2, 4 and 8 g, per-axis offset registers
  and two interrupt pins. The MMA8451Q adds a 32-sample FIFO.

properties:
  compatible:
    enum:
      - fsl,mma8451
      - fsl,mma8452
      - fsl,mma8453

  reg:
    description: I2C address, selected by the SA0 pin.
    enum: [0x1c, 0x1d]

  interrupts:
    description:
      The lines of the wired pins. The trigger type says how the board wires
      them and the driver sets the pins' polarity (CTRL_REG3 IPOL) to match -
      IRQ_TYPE_LEVEL_LOW or IRQ_TYPE_EDGE_FALLING for active low (the part's
      reset state), IRQ_TYPE_LEVEL_HIGH or IRQ_TYPE_EDGE_RISING for active
      high. With no type (0) the driver requests IRQ_TYPE_LEVEL_LOW. Both edges
      at once is refused. An edge line is handled until the part's interrupt
      source register reads clear.
    minItems: 1
    maxItems: 2

  interrupt-names:
    description:
      The pins that are wired to the host, in the order of the interrupts
      property. The driver uses one line only, the first one listed, and
      routes all its interrupts to that pin; without names the one line is
      taken as INT1.
    minItems: 1
    maxItems: 2
    items:
      enum: [INT1, INT2]

  drive-open-drain:
    type: boolean
    description:
      The interrupt pins are open drain (the board has a pull-up); without this
      property they are driven push-pull. Open-drain pins may share one
      wired-OR line with other devices; the driver then requests it shared.

  wakeup-source:
    type: boolean
    description:
      The motion, transient and freefall detectors may wake the system from
      sleep through the interrupt line; while one of them is enabled, the
      part stays powered during system sleep.

  vdd-supply:
    description: Core supply, 1.95 V to 3.6 V.

  vddio-supply:
    description: Interface supply, 1.6 V to 3.6 V.

  mount-matrix:
    $ref: /schemas/types.yaml#/definitions/non-unique-string-array
    description:
      Rotation of the part relative to the board, as nine strings, row by row
      (see the IIO mount-matrix ABI).
    minItems: 9
    maxItems: 9

  label:
    description: A name for the part that survives re-probing, such as its place on the board.

required:
  - compatible
  - reg

additionalProperties: false

examples:
  - |
    #include <dt-bindings/interrupt-controller/irq.h>
    i2c {
        #address-cells = <1>;
        #size-cells = <0>;

        accelerometer@1c {
            compatible = "fsl,mma8451";
            reg = <0x1c>;
            interrupt-parent = <&gpio1>;
            interrupts = <12 IRQ_TYPE_LEVEL_LOW>;
            interrupt-names = "INT1";
            vdd-supply = <&reg_3v3>;
            vddio-supply = <&reg_1v8>;
            mount-matrix = "0", "-1", "0",
                           "1", "0", "0",
                           "0", "0", "1";
            label = "accel-base";
        };
    };
  - |
    /*
     * The shape mainline's fsl,mma8452.yaml describes, unchanged: both pins
     * wired, INT2 listed first (so the driver routes its interrupts to INT2),
     * open-drain lines, no supplies, matrix or label.
     */
    i2c {
        #address-cells = <1>;
        #size-cells = <0>;

        accelerometer@1d {
            compatible = "fsl,mma8453";
            reg = <0x1d>;
            interrupt-parent = <&gpio2>;
            interrupts = <5 0>, <6 0>;
            interrupt-names = "INT2", "INT1";
            drive-open-drain;
        };
    };
