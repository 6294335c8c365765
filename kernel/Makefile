# SPDX-License-Identifier: GPL-2.0
# Out-of-tree build: make -C kernel [KDIR=<kernel build dir>] [ARCH=... CROSS_COMPILE=...]
# Without KDIR it uses the running kernel's build dir, or the Debian 6.1 headers
# the bench unpacks under .cache/ when the running kernel has none.

SRC_DIR := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
BENCH_KDIR := $(SRC_DIR)/../.cache/kernels/amd64-6.1/root/usr/src/linux-headers-6.1.0-58-amd64
RUNNING_KDIR := /lib/modules/$(shell uname -r)/build
KDIR ?= $(if $(wildcard $(RUNNING_KDIR)/Makefile),$(RUNNING_KDIR),$(BENCH_KDIR))

.PHONY: modules clean

modules:
	$(MAKE) -C $(KDIR) M=$(SRC_DIR) modules

clean:
	$(MAKE) -C $(KDIR) M=$(SRC_DIR) clean
