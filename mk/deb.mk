# make deb: Debian packages of the driver (mma845x-dkms, through DKMS) and the helper
# (iio-accel-cal), from debian/. See Documentation/production-line.md ("Installing from
# the packages").
#
#   make deb              the host's release into build/deb/<codename>/, and Debian 13
#                         (trixie) into build/deb/trixie/ in its packaging root
#   make deb ARCH=arm64   iio-accel-cal cross-built for arm64, into build/deb/<codename>/;
#                         scripts/deb-cross-deps.sh installs its arm64 -dev packages
#
# The builds run on exports of the tree under build/deb/; lintian must be clean on each.

DEB_HOST_DIST := $(shell . /etc/os-release && echo $$VERSION_CODENAME)
DEB_DISTS := $(sort $(DEB_HOST_DIST) trixie)
deb_run = bash -c '. scripts/kernels.sh && . scripts/buildroot.sh && . scripts/deb-root.sh && "$$@"' deb

.PHONY: deb deb-version-check

# The packages of one release as a file target, for what installs them (tests/system/run
# makes build/deb/<release>/.built-<version>): rebuilt when a file they are built from
# changes, not on every run. Built without the unit tests (DEB_NOCHECK): make check runs
# them with the host's toolchain and, on a Debian 12 host, in the Debian 13 build root;
# make deb still runs them in its builds.
DEB_VERSION := $(shell cat VERSION)
DEB_SOURCES := $(shell git ls-files --cached --others --exclude-standard -- VERSION debian kernel userspace dist 2>/dev/null)
build/deb/%/.built-$(DEB_VERSION): $(DEB_SOURCES) | need-deps deb-version-check
	DEB_NOCHECK=1 $(deb_run) deb_build $(CACHE) $* build/deb/$*
	touch $@

# The one version: VERSION, which debian/changelog and kernel/dkms.conf must repeat.
deb-version-check:
	@v=$$(cat VERSION); \
	c=$$(dpkg-parsechangelog -S Version); \
	d=$$(sed -n 's/^PACKAGE_VERSION="\(.*\)"/\1/p' kernel/dkms.conf); \
	[ "$${c%-*}" = "$$v" ] || { echo "make deb: debian/changelog is at $$c, VERSION at $$v" >&2; exit 2; }; \
	[ "$$d" = "$$v" ] || { echo "make deb: kernel/dkms.conf is at $$d, VERSION at $$v" >&2; exit 2; }

deb: need-deps deb-version-check
ifneq ($(ARCH),)
	scripts/deb-cross-deps.sh $(ARCH)
	$(deb_run) deb_build $(CACHE) $(DEB_HOST_DIST) build/deb/$(DEB_HOST_DIST) $(ARCH)
else
	@set -e; for d in $(DEB_DISTS); do \
		$(deb_run) deb_build $(CACHE) $$d build/deb/$$d; \
	done
endif
