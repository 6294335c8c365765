# Device trees: `make dtbs` compiles every overlay in dt-bindings/overlays/ with
# dtc -@ into build/dtbs/NAME.dtbo; `make dt-board` builds the arm64 bench board
# (QEMU virt + the chip model's node) with the generic overlay merged.
.PHONY: dtbs dt-board dt-check

dtbs: need-deps
	tests/dt/dtbs overlays

dt-board: need-deps
	tests/dt/dtbs board mma8451-i2c1

dt-check: need-deps
	tests/dt/check
