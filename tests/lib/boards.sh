# Seeded realistic boards, shared by bench/helper and the helper suite (sourced after
# bench.sh, whose BENCH_AWK_ROOT it uses). Figures from mma845x-facts.md: 0 g offset
# +/-17 mg typical after board mount, sensitivity +/-2.6 %, cross-axis +/-1 %; the
# register reaches -250..+248 mg and the helper's own offset limit is 200 mg.
#
# The generator is its own Park-Miller sequence rather than awk's rand(): busybox awk,
# gawk and mawk each have another rand(), and a board must be the same board in the
# guest, on the host (to pick a suite's seeds) and on every kernel's userland.
BOARDS_AWK_RNG='
function rng_seed(s,   i) {
	rng_x = s % 2147483647
	if (rng_x <= 0) rng_x += 2147483646
	# Park-Miller alone maps neighbouring seeds to sequences that differ by a fixed
	# shift per draw; folding the high half into the low half breaks that.
	for (i = 0; i < 4; i++) {
		rng_x = (rng_x * 16807) % 2147483647
		rng_x = (rng_x + int(rng_x / 65536) * (rng_x % 65536)) % 2147483647
		if (rng_x == 0) rng_x = 1
	}
}
function rng() {
	rng_x = (rng_x * 16807) % 2147483647
	return rng_x / 2147483647
}
function sym() { return 2 * rng() - 1 }
'

# realistic_board SEED: one board as parts come off a line. Per axis a 0 g offset in ug:
# nine in ten from the typical +/-17 mg taken as 2 sigma of a normal (busybox awk has no
# log() or cos(): twelve uniforms less 6, Irwin-Hall, variance 1), one in ten from a
# tail uniform out to +/-200 mg. A gain error in ppm uniform in +/-2.6 %, six cross-axis
# terms in ppm uniform in +/-1 %. Prints "BX BY BZ | EX EY EZ | XY XZ YX YZ ZX ZY".
realistic_board() {
	awk -v s="$1" "$BOARDS_AWK_RNG"'BEGIN {
		rng_seed(s)
		for (i = 0; i < 3; i++) {
			if (rng() < 0.9) {
				v = -6
				for (k = 0; k < 12; k++) v += rng()
				v *= 8500
			} else {
				v = sym() * 200000
			}
			printf "%d ", v
		}
		printf "|"
		for (i = 0; i < 3; i++) printf " %d", sym() * 26000
		printf " |"
		for (i = 0; i < 6; i++) printf " %d", sym() * 10000
		printf "\n"
	}'
}

# board_params PARAMS bias|gain|cross: one of realistic_board's three groups.
board_params() {
	local _b=${1%%|*} _g=${1#*|} _c
	_c=${_g#*|}
	_g=${_g%%|*}
	case $2 in
	bias) echo $_b ;;
	gain) echo $_g ;;
	cross) echo $_c ;;
	esac
}

# board_set IDX PARAMS: the board's errors into part IDX of the model.
board_set() {
	sim_set "$1" bias_ug $(board_params "$2" bias) &&
		sim_set "$1" gain_ppm $(board_params "$2" gain) &&
		sim_set "$1" cross_ppm $(board_params "$2" cross)
}

# level_reading PARAMS TX TY TZ: what the board reads lying exactly level with +Z up,
# less (0, 0, 1 g), given its true 0 g offset TX TY TZ (the model's truth_offset_ug):
# the offset plus Z's gain error on Z and the cross-axis terms of Z's gravity on X (xz)
# and Y (yz), one ppm of 1 g being one ug. A one-pose method aims at this; only six
# positions reach the true offset.
level_reading() {
	local _g _c
	_g=$(board_params "$1" gain)
	_c=$(board_params "$1" cross)
	set -- "$2" "$3" "$4" $_g $_c
	echo "$(($1 + $8)) $(($2 + ${10})) $(($3 + $6))"
}

# table_tilt SEED: gravity in ug for a board lying +Z up on a table tilted 0.3 degrees
# in a seeded direction, "GX GY GZ"; turned 180 degrees about the vertical, the board
# sees -GX -GY GZ.
table_tilt() {
	awk -v s="$1" "$BOARDS_AWK_RNG$BENCH_AWK_ROOT"'BEGIN {
		rng_seed(s * 7 + 3)
		do { u = sym(); v = sym(); r = u * u + v * v } while (r < 0.01 || r > 1)
		r = root(r)
		# sin and cos of 0.3 degrees
		printf "%d %d %d\n", 5235.9638 * u / r, 5235.9638 * v / r, 999986.29
	}'
}

# face_tilts SEED: for each face of a six-position run, the gravity in ug the board sees
# on a fixture whose faces are off by up to 0.5 degrees about each horizontal axis,
# seeded: six lines "FACE GX GY GZ" in the order +X -X +Y -Y +Z -Z.
face_tilts() {
	awk -v s="$1" "$BOARDS_AWK_RNG$BENCH_AWK_ROOT"'
	function small_sin(t) { return t - t * t * t / 6 }
	BEGIN {
		rng_seed(s * 11 + 5)
		split("X Y Z", axis, " ")
		for (f = 0; f < 6; f++) {
			a = (f - f % 2) / 2 + 1
			# 0.5 degrees in radians
			h1 = 1e6 * small_sin(sym() * 0.0087266463)
			h2 = 1e6 * small_sin(sym() * 0.0087266463)
			up = root(1e12 - h1 * h1 - h2 * h2) * (f % 2 ? -1 : 1)
			if (a == 1) { x = up; y = h1; z = h2 }
			else if (a == 2) { x = h1; y = up; z = h2 }
			else { x = h1; y = h2; z = up }
			printf "%s%s %d %d %d\n", f % 2 ? "-" : "+", axis[a], x, y, z
		}
	}'
}

# face_gravity TILTS FACE: FACE's "GX GY GZ" from face_tilts's output.
face_gravity() {
	printf '%s\n' "$1" | while read -r _f _x _y _z; do
		[ "$_f" = "$2" ] && echo "$_x $_y $_z"
	done
}

# between_faces PARAMS: the gravity "GX GY GZ" of a pose that is no face, for a simulated
# operator to hold between two faces: a diagonal, 0.577 g on each axis, in the octant the
# board's offsets pull towards 0. On the other side a board's offset adds to it: a tail
# board's -157 mg on Y read -0.734 g there, a face to the helper (at least 0.69 g vertical,
# at most 0.59 g on the others, which a face 20 degrees off with offsets at the register's
# reach needs), and the turn to the next face then showed as motion on it.
between_faces() {
	set -- $(board_params "$1" bias)
	echo "$(($1 > 0 ? -577350 : 577350)) $(($2 > 0 ? -577350 : 577350)) $(($3 > 0 ? -577350 : 577350))"
}
