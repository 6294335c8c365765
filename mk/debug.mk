# The debug kernel lane (tests/debug-kernel/): Debian's 6.1 source with lockdep, KASAN,
# kmemleak, UBSAN and failslab, built once into the cache (tinyconfig and a fragment: about
# 17 minutes at nice 19 on a 2-core machine with one core busy, Documentation/testing.md),
# then the suites on it.
# Not part of make check or make deps for that build time.
.PHONY: debug-kernel check-debug

debug-kernel: need-deps
	scripts/debug-kernel.sh

check-debug: need-deps
	tests/debug-kernel/run
