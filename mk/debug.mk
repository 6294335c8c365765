# The debug kernel lane (tests/debug-kernel/): Debian's 6.1 source with lockdep, KASAN,
# kmemleak, UBSAN and failslab, built once into the cache (2307 s at nice 19 on a loaded
# 2-core machine, Documentation/testing.md), then the suites on it.
# Not part of make check or make deps for that build time.
.PHONY: debug-kernel check-debug

debug-kernel: need-deps
	scripts/debug-kernel.sh

check-debug: need-deps
	tests/debug-kernel/run
