# The full-system bench (tests/system/): Debian 12 and 13 systems under systemd, udev
# and iiod, each booted several times from one disk image, the project installed from
# its packages (tests/system/run has make build each release's, when they are older
# than their sources, beside that release's root filesystem). Slower than
# `make check`, so apart.
.PHONY: check-system system-figures

check-system: need-deps userspace deb-version-check
	tests/system/run

# Copies the figures of the last check-system run into Documentation/production-line.md.
system-figures:
	tests/system/record-figures build/system/figures.txt Documentation/production-line.md
