# mma845x: driver, calibration helper and their test bench.
# `make deps` once on a fresh Debian 12 or 13 machine, then `make demo` or `make check`.

KERNELS := amd64-6.1 amd64-6.12 amd64-7.3 arm64-6.1 arm64-6.12
KERNEL ?= amd64-6.1
SUITE ?= mainline
# MMA845X_CACHE lets several checkouts share one cache of kernels and roots.
CACHE := $(or $(MMA845X_CACHE),$(CURDIR)/.cache)
DEPS_STAMP := $(CACHE)/deps.stamp

.PHONY: all deps need-deps modules userspace vm-test check demo lint bench check-debian13-host clean

all: modules userspace

deps:
	scripts/deps.sh

need-deps:
	@test -e $(DEPS_STAMP) || { echo "missing dependencies: run 'make deps' first (as root)" >&2; exit 1; }

modules: need-deps
	scripts/build-modules.sh $(KERNEL)

userspace: need-deps
	@if [ -e userspace/CMakeLists.txt ]; then \
		cmake -S userspace -B build/userspace -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null && \
		cmake --build build/userspace -j2; \
	fi

vm-test: need-deps
	tests/vm/run --kernel $(KERNEL) --suite $(SUITE)

check: need-deps
	tests/check $(KERNELS)

demo: need-deps
	tests/demo/run

lint: need-deps
	scripts/lint.sh

bench: need-deps
	bench/run

# make deps, make demo and the unit tests on a fresh Debian 13 root, as a user there.
check-debian13-host:
	tests/debian13-host/run

include $(wildcard mk/*.mk)

clean:
	rm -rf build
