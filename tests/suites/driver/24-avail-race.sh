# The lists that depend on the rate and mode (oversampling ratios, high-pass
# cut-offs) read whole and consistent while another process changes rate and mode.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

drv_up mma8451 parts=8451 || exit 1
R=$(attr in_accel_sampling_frequency_available)
# every list each attribute may legally show, one per line
legal_os=/tmp/legal_os legal_hpf=/tmp/legal_hpf
: >$legal_os
: >$legal_hpf
for f in $R; do
	put in_accel_sampling_frequency "$f"
	for os in $(attr in_accel_oversampling_ratio_available); do
		put in_accel_oversampling_ratio "$os"
		attr in_accel_filter_high_pass_3db_frequency_available >>$legal_hpf
	done
	attr in_accel_oversampling_ratio_available >>$legal_os
done
log "$(sort -u $legal_os | wc -l) ratio lists, $(sort -u $legal_hpf | wc -l) cut-off lists"

slowest=$(echo $R | awk '{ print $NF }')
(
	i=0
	while [ $i -lt 600 ]; do
		for f in 800 "$slowest" 50; do
			put in_accel_sampling_frequency $f
		done
		i=$((i + 1))
	done
) &
writer=$!
bad=0 reads=0
while kill -0 $writer 2>/dev/null; do
	grep -qxF "$(attr in_accel_oversampling_ratio_available)" $legal_os || bad=$((bad + 1))
	grep -qxF "$(attr in_accel_filter_high_pass_3db_frequency_available)" $legal_hpf ||
		bad=$((bad + 1))
	reads=$((reads + 2))
done
wait
log "$reads lists read while the rate changed"
check_range "lists read during the changes" 20 1000000 "$reads"
check_eq "every list read was one the part can have" 0 "$bad"
drv_down
dmesg_clean "dmesg clean"
bench_end
