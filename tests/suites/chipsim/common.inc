# Helpers shared by the chip model's self-tests (sourced after bench.sh).
# Raw I2C through i2c-dev: no driver is involved anywhere in this suite.

. /bench/tests/lib/accel.sh

modprobe i2c-dev 2>/dev/null

# Loads the model with the given arguments, adapter only unless told otherwise,
# and sets BUS to its bus number.
chip_load() {
	sim_load instantiate=0 "$@" || return 1
	BUS=$(sim_info 0 bus) || return 1
	wait_for 5 test -e "/dev/i2c-$BUS"
}

# rd ADDR REG: one register (REG in hex: i2c-tools read it as hex) through a repeated-start read, as a decimal number.
rd() {
	_v=$(i2cget -y "$BUS" "$1" "$2") || return 1
	printf '%d\n' "$_v"
}

# wr ADDR REG VALUE
wr() {
	i2cset -y "$BUS" "$1" "$2" "$3"
}

# burst ADDR REG COUNT: COUNT bytes from REG in one transfer, decimal, one line.
burst() {
	_raw=$(i2ctransfer -y "$BUS" w1@"$1" "$2" r"$3"@"$1") || return 1
	_sep=
	for _b in $_raw; do
		printf '%s%d' "$_sep" "$_b"
		_sep=' '
	done
	echo
}

# Signed value of a left-justified MSB/LSB pair with BITS data bits.
s14() { # MSB LSB BITS
	_v=$(($1 * 256 + $2))
	[ $_v -ge 32768 ] && _v=$((_v - 65536))
	echo $((_v / (1 << (16 - $3))))
}

# Puts a part in standby, writes REG=VAL pairs, then restores CTRL_REG1=ctrl1.
standby_write() { # ADDR CTRL1 REG VAL [REG VAL...]
	_a=$1
	_c=$2
	shift 2
	wr "$_a" 0x2a 0 || return 1
	while [ $# -ge 2 ]; do
		wr "$_a" "$1" "$2" || return 1
		shift 2
	done
	wr "$_a" 0x2a "$_c"
}

# True once the part has a sample nobody read yet (STATUS.ZYXDR, FIFO off).
drdy() { # ADDR
	[ $(($(rd "$1" 0x00) & 8)) -ne 0 ]
}

# sample ADDR BITS: X Y Z counts of the data registers, one burst.
sample() {
	set -- "$1" "$2" $(burst "$1" 0x01 6)
	[ $# -eq 8 ] || return 1
	echo "$(s14 "$3" "$4" "$2") $(s14 "$5" "$6" "$2") $(s14 "$7" "$8" "$2")"
}

# fresh ADDR BITS: the first sample converted after this call (FIFO off).
fresh() {
	sample "$1" "$2" >/dev/null || return 1
	wait_for 5 drdy "$1" || return 1
	sample "$1" "$2"
}

# field N of the words that follow
field() {
	_n=$1
	shift
	eval "echo \${$_n}"
}

