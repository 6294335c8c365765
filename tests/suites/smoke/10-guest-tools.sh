# The guest has what the contract promises: mounts, Debian modules, host tools.
. /bench/tests/lib/bench.sh
plan 14

check "debugfs is mounted" grep -q ' /sys/kernel/debug debugfs ' /proc/mounts
check "devtmpfs is mounted on /dev" grep -q ' /dev devtmpfs ' /proc/mounts
check "modprobe i2c-dev" modprobe i2c-dev
check "i2c-dev registered its class" test -d /sys/class/i2c-dev
check "modprobe mma8452 (Debian's driver) with its IIO dependencies" modprobe mma8452
check "industrialio is loaded" grep -q '^industrialio ' /proc/modules
check "the IIO bus exists" test -d /sys/bus/iio/devices
check "i2cdetect runs (i2c-tools and its libraries)" i2cdetect -l
check "iio_info starts (libiio and its libraries resolve)" iio_info -h
check "iio_readdev starts" iio_readdev -h
check "depmod indexed the project's modules dir" test -f "/lib/modules/$(uname -r)/modules.dep"
check "the tests tree is at /bench/tests" test -f /bench/tests/lib/bench.sh
check "modprobe -r mma8452" modprobe -r mma8452
dmesg_clean "no kernel warnings"
bench_end
