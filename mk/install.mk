# make install / make uninstall: the driver, the helper and the files that restore a
# calibration at boot. See Documentation/production-line.md ("What gets installed").
#
#   make install                      the running kernel, PREFIX=/usr/local, into /
#   make install DESTDIR=/mnt/rootfs KDIR=/path/to/linux-headers-6.1.0-58-amd64
#   make install DRIVER=no            the helper and its files only (e.g. with DKMS)
#   make install BLOCK_MAINLINE=no    leave Debian's mma8452 free to bind the parts
#   make install ARCH=arm64 CROSS_COMPILE=aarch64-linux-gnu- KDIR=... HELPER_BUILDDIR=...
#                                     a cross install needs a helper built for the target
#
# KDIR and KERNELRELEASE: without either, the running kernel's. With only KDIR, the
# release is the one those headers were built for (include/generated/utsrelease.h),
# which is also where kbuild installs; a KERNELRELEASE that disagrees with KDIR is refused.

PREFIX ?= /usr/local
BINDIR ?= $(PREFIX)/bin
MANDIR ?= $(PREFIX)/share/man
BASHCOMPDIR ?= $(PREFIX)/share/bash-completion/completions
UDEVRULESDIR ?= $(PREFIX)/lib/udev/rules.d
SYSTEMDUNITDIR ?= $(PREFIX)/lib/systemd/system
# kmod reads /lib/modprobe.d and /usr/local/lib/modprobe.d, not /usr/lib/modprobe.d on a
# system without merged /usr.
MODPROBEDIR ?= $(if $(filter /usr,$(PREFIX)),/lib/modprobe.d,$(PREFIX)/lib/modprobe.d)
STOREDIR ?= /var/lib/iio-accel-cal
MODDIR ?= extra
DRIVER ?= yes
BLOCK_MAINLINE ?= yes
INSTALL_BUILDDIR ?= $(CURDIR)/build/install
HELPER_BUILDDIR ?= $(CURDIR)/build/userspace

install_uts_release = $(shell sed -n 's/^\#define UTS_RELEASE "\(.*\)"/\1/p' \
	$(1)/include/generated/utsrelease.h 2>/dev/null)
ifeq ($(origin KDIR),undefined)
KERNELRELEASE ?= $(shell uname -r)
KDIR := /lib/modules/$(KERNELRELEASE)/build
else
KERNELRELEASE ?= $(call install_uts_release,$(KDIR))
endif

install_module_build := $(INSTALL_BUILDDIR)/$(KERNELRELEASE)/kernel
install_moddest := $(DESTDIR)/lib/modules/$(KERNELRELEASE)
install_unit := iio-accel-cal-restore@.service
install_modprobe_conf := mma845x.conf
# Debian's headers carry no signing key: kbuild would try to sign and print SSL errors.
install_sig_key := $(shell sed -n 's/^CONFIG_MODULE_SIG_KEY="\(.*\)"/\1/p' $(KDIR)/.config 2>/dev/null)
install_nosign := $(if $(install_sig_key),$(if $(wildcard $(install_sig_key) \
	$(KDIR)/$(install_sig_key)),,CONFIG_MODULE_SIG_ALL=))
install_depmod = depmod $(if $(DESTDIR),-b $(DESTDIR)) $(KERNELRELEASE)

# Every file install writes, relative to DESTDIR; uninstall removes exactly these.
install_files := $(BINDIR)/iio-accel-cal \
	$(MANDIR)/man1/iio-accel-cal.1 \
	$(BASHCOMPDIR)/iio-accel-cal \
	$(UDEVRULESDIR)/70-iio-accel-cal.rules \
	$(SYSTEMDUNITDIR)/$(install_unit) \
	$(MODPROBEDIR)/$(install_modprobe_conf)

.PHONY: install uninstall install-preflight install-build-driver install-build-helper

# Every argument is checked before anything is built or written.
install-preflight:
	@fail() { echo "make install: $$*" >&2; exit 2; }; \
	case "$(DESTDIR)" in ""|/*) ;; *) fail "DESTDIR must be an absolute path, not '$(DESTDIR)'";; esac; \
	for v in PREFIX=$(PREFIX) STOREDIR=$(STOREDIR) BINDIR=$(BINDIR) MANDIR=$(MANDIR) \
		BASHCOMPDIR=$(BASHCOMPDIR) UDEVRULESDIR=$(UDEVRULESDIR) \
		SYSTEMDUNITDIR=$(SYSTEMDUNITDIR) MODPROBEDIR=$(MODPROBEDIR); do \
		case "$${v#*=}" in /*) ;; *) fail "$${v%%=*} must be an absolute path, not '$${v#*=}'";; esac; \
	done; \
	case "$(DRIVER)" in yes|no) ;; *) fail "DRIVER is yes or no, not '$(DRIVER)'";; esac; \
	case "$(BLOCK_MAINLINE)" in yes|no) ;; *) fail "BLOCK_MAINLINE is yes or no, not '$(BLOCK_MAINLINE)'";; esac; \
	if [ -z "$(DESTDIR)" ] && [ "$$(id -u)" -ne 0 ]; then \
		fail "installing into / needs root (or set DESTDIR)"; \
	fi; \
	if [ "$(DRIVER)" = yes ] && [ "$(MAKECMDGOALS)" != uninstall ]; then \
		[ -f "$(KDIR)/Makefile" ] || fail "no kernel build tree in KDIR=$(KDIR):" \
			"install linux-headers-$(KERNELRELEASE), pass KDIR=..., or DRIVER=no"; \
		built_for=$$(sed -n 's/^#define UTS_RELEASE "\(.*\)"/\1/p' \
			"$(KDIR)/include/generated/utsrelease.h"); \
		[ "$$built_for" = "$(KERNELRELEASE)" ] || fail "KDIR=$(KDIR) is for kernel" \
			"'$$built_for', not KERNELRELEASE='$(KERNELRELEASE)'"; \
	fi; \
	[ -z "$(KERNELRELEASE)" ] && fail "no KERNELRELEASE (and none found in KDIR=$(KDIR))"; \
	exit 0

# kbuild writes objects beside the sources: build a copy, one per kernel release.
install-build-driver: install-preflight
ifeq ($(DRIVER),yes)
	@mkdir -p $(install_module_build)
	@cp -p kernel/*.c kernel/*.h kernel/Kbuild $(install_module_build)/
	$(MAKE) -C $(KDIR) M=$(install_module_build) modules
endif

install-build-helper: install-preflight
	cmake -S userspace -B $(HELPER_BUILDDIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	cmake --build $(HELPER_BUILDDIR) -j2 --target iio-accel-cal

# A cross install (ARCH=arm64 ...) builds the driver for the target, but the helper from
# HELPER_BUILDDIR must be built for it too: refuse a binary of another machine.
install_elf_machine = $(if $(filter arm64,$(1)),AArch64,$(if $(filter x86 x86_64,$(1)),X86-64,$(1)))

install: install-build-driver install-build-helper
	@want='$(call install_elf_machine,$(or $(ARCH),$(shell uname -m | sed 's/aarch64/arm64/')))'; \
	have=$$(readelf -h $(HELPER_BUILDDIR)/iio-accel-cal | sed -n 's/^ *Machine: *//p'); \
	case "$$have" in *"$$want"*) ;; *) \
		echo "make install: $(HELPER_BUILDDIR)/iio-accel-cal is for $$have, not $$want:" \
			"build the helper for the target and pass HELPER_BUILDDIR=" >&2; exit 2;; \
	esac
ifeq ($(DRIVER),yes)
	$(MAKE) -C $(KDIR) M=$(install_module_build) INSTALL_MOD_PATH=$(DESTDIR) \
		INSTALL_MOD_DIR=$(MODDIR) $(install_nosign) modules_install
	$(install_depmod)
endif
	install -D -m 0755 $(HELPER_BUILDDIR)/iio-accel-cal $(DESTDIR)$(BINDIR)/iio-accel-cal
	install -D -m 0644 userspace/doc/iio-accel-cal.1 $(DESTDIR)$(MANDIR)/man1/iio-accel-cal.1
	install -D -m 0644 dist/bash-completion/iio-accel-cal $(DESTDIR)$(BASHCOMPDIR)/iio-accel-cal
	install -D -m 0644 dist/udev/70-iio-accel-cal.rules \
		$(DESTDIR)$(UDEVRULESDIR)/70-iio-accel-cal.rules
	install -d -m 0755 $(DESTDIR)$(SYSTEMDUNITDIR)
	sed -e 's|@BINDIR@|$(BINDIR)|g' -e 's|@STOREDIR@|$(STOREDIR)|g' \
		dist/systemd/$(install_unit).in >'$(DESTDIR)$(SYSTEMDUNITDIR)/$(install_unit)'
	chmod 0644 '$(DESTDIR)$(SYSTEMDUNITDIR)/$(install_unit)'
ifeq ($(BLOCK_MAINLINE),yes)
	install -D -m 0644 dist/modprobe.d/$(install_modprobe_conf) \
		$(DESTDIR)$(MODPROBEDIR)/$(install_modprobe_conf)
endif
	install -d -m 0755 $(DESTDIR)$(STOREDIR)

# Saved calibrations are data, not part of the install: a store that holds any is kept.
uninstall: install-preflight
	rm -f $(foreach m,mma845x_core mma845x_i2c,$(foreach z,.ko .ko.gz .ko.xz .ko.zst, \
		$(install_moddest)/$(MODDIR)/$(m)$(z)))
	if [ -d $(install_moddest) ]; then $(install_depmod); fi
	rm -f $(foreach f,$(install_files),'$(DESTDIR)$(f)')
	@if [ -d $(DESTDIR)$(STOREDIR) ]; then \
		find $(DESTDIR)$(STOREDIR) -maxdepth 1 -name '*.lock' -type f -delete; \
		rmdir $(DESTDIR)$(STOREDIR) 2>/dev/null || \
			echo "make uninstall: kept $(DESTDIR)$(STOREDIR): it holds saved calibrations"; \
	fi
