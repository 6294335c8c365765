# The full-system bench (tests/system/): a Debian bookworm system under systemd, udev
# and iiod, booted several times from one disk image. Slower than `make check`, so apart.
.PHONY: check-system system-figures

check-system: need-deps userspace
	tests/system/run

# Copies the figures of the last check-system run into Documentation/production-line.md.
system-figures:
	tests/system/record-figures build/system/figures.txt Documentation/production-line.md
