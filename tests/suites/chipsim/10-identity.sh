# Every register's reset default and WHO_AM_I, for each part, read over I2C
# and through the side-effect-free regs dump.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/chipsim/common.inc
plan 27

# Reset default of REG (decimal) on PART: all zero except WHO_AM_I and the
# portrait/landscape configuration (PL_CFG, PL_BF_ZCOMP, P_L_THS_REG).
default_of() { # PART REG
	case $2 in
	13) case $1 in 8451) echo 26 ;; 8452) echo 42 ;; 8453) echo 58 ;; esac ;;
	17) echo 128 ;;
	19) echo 68 ;;
	20) echo 132 ;;
	*) echo 0 ;;
	esac
}

check_part() { # IDX PART ADDR
	check_eq "$2: info names the part" "$2" "$(sim_info "$1" part)"
	check_eq "$2: info gives the address" "$3" "$(sim_info "$1" addr)"
	bad_i2c=
	bad_dump=
	r=0
	while [ $r -le 49 ]; do
		want=$(default_of "$2" $r)
		got=$(rd "$3" "$(printf 0x%02x $r)") || got=NAK
		[ "$got" = "$want" ] || bad_i2c="$bad_i2c $(printf '0x%02x=%s/%s' $r "$got" "$want")"
		got=$(sim_reg "$1" $r)
		[ "$got" = "$want" ] || bad_dump="$bad_dump $(printf '0x%02x=%s/%s' $r "$got" "$want")"
		r=$((r + 1))
	done
	check_eq "$2: all 50 registers read their defaults over I2C" "" "$bad_i2c"
	check_eq "$2: the regs dump shows the same defaults" "" "$bad_dump"
	check_eq "$2: reading over I2C wrote nothing" "" \
		"$(grep writes_ "$(sim_path "$1" counters)")"
}

chip_load parts=8451,8452 addrs=0x1c,0x1d || exit 1
check_part 0 8451 0x1c
check_part 1 8452 0x1d
check_eq "WHO_AM_I of 8451 is 0x1a" 0x1a "$(i2cget -y "$BUS" 0x1c 0x0d)"
check_eq "WHO_AM_I of 8452 is 0x2a" 0x2a "$(i2cget -y "$BUS" 0x1d 0x0d)"
check_fail "nobody answers at 0x1e" i2cget -y "$BUS" 0x1e 0x0d
sim_unload

chip_load parts=8453 addrs=0x1d || exit 1
check_part 0 8453 0x1d
check_eq "WHO_AM_I of 8453 is 0x3a" 0x3a "$(i2cget -y "$BUS" 0x1d 0x0d)"
check_fail "8453 alone: nothing at 0x1c" i2cget -y "$BUS" 0x1c 0x0d
sim_unload

check_fail "an unknown part is refused" modprobe mma845x_sim parts=8450
check_fail "two parts need two addresses" modprobe mma845x_sim parts=8451,8452
check_fail "an address outside 0x1c/0x1d is refused" modprobe mma845x_sim addrs=0x1e
check_fail "the same address twice is refused" modprobe mma845x_sim parts=8451,8452 addrs=0x1c,0x1c
check_fail "a mount matrix needs nine values" modprobe mma845x_sim mount_matrix=1,0,0
check "nothing stays loaded after the refusals" sh -c '! grep -q "^mma845x_sim " /proc/modules'
dmesg_clean "no kernel warnings"
bench_end
