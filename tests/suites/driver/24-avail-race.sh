# The lists that depend on the rate and mode (oversampling ratios, high-pass
# cut-offs) read whole and consistent while another process changes rate and mode.
. /bench/tests/lib/bench.sh
. /bench/tests/suites/driver/common.inc

plan 3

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
# Two readers, because the lists are rebuilt on each read: a reader that rebuilds
# them for a new rate while another formats them for the old one tears the other's
# list. Shell builtins only, no process per read, so the reads come fast enough to
# meet each other between preemptions.
nl='
'
os_lists="$nl$(sort -u $legal_os)$nl"
hpf_lists="$nl$(sort -u $legal_hpf)$nl"
reader() { # OUT: "reads bad" when the writer ends
	bad=0 reads=0
	while kill -0 $writer 2>/dev/null; do
		read -r _os <"$DEV/in_accel_oversampling_ratio_available"
		read -r _hpf <"$DEV/in_accel_filter_high_pass_3db_frequency_available"
		case $os_lists in *"$nl$_os$nl"*) ;; *) bad=$((bad + 1)); [ $bad -gt 3 ] || log "torn: '$_os'" ;; esac
		case $hpf_lists in *"$nl$_hpf$nl"*) ;; *) bad=$((bad + 1)); [ $bad -gt 3 ] || log "torn: '$_hpf'" ;; esac
		reads=$((reads + 2))
	done
	echo "$reads $bad" >"$1"
}
reader /tmp/reader1 &
r1=$!
reader /tmp/reader2
wait $r1
wait $writer
read -r reads1 bad1 </tmp/reader1
read -r reads2 bad2 </tmp/reader2
reads=$((reads1 + reads2)) bad=$((bad1 + bad2))
log "$reads lists read while the rate changed"
check_range "lists read during the changes" 200 100000000 "$reads"
check_eq "every list read was one the part can have" 0 "$bad"
drv_down
dmesg_clean "dmesg clean"
bench_end
