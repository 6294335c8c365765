#!/bin/sh
# Guest side of the full-system bench, started by bench-stage.service once the system
# is up. Runs the stages listed in bench.stage= (comma-separated, from stages/<name>.sh)
# in order, each in its own subshell, with their TAP lines on /dev/ttyS1 (the host's
# control pipe), then powers the board off. A stage that exits non-zero stops the rest.
stages=$(tr ' ' '\n' </proc/cmdline | sed -n 's/^bench\.stage=//p')
BENCH_TTY=/dev/ttyS1
export BENCH_TTY
# Raw: no echo of what the host sends, no CR added to what the guest prints.
stty -F "$BENCH_TTY" raw -echo 115200
exec >"$BENCH_TTY" 2>&1
here=/bench/tests/system
failed_stage=
for stage in $(echo "$stages" | tr ',' ' '); do
	echo "# bench-stage-begin $stage"
	if [ ! -f "$here/stages/$stage.sh" ]; then
		echo "not ok - stage $stage exists # no $here/stages/$stage.sh"
		failed_stage=$stage
		break
	fi
	sh "$here/stages/$stage.sh" </dev/null
	rc=$?
	echo "# bench-stage-end $stage rc=$rc"
	if [ "$rc" -ne 0 ]; then
		failed_stage=$stage
		break
	fi
done
sync
echo "# bench-boot-done stages=$stages failed=${failed_stage:-none}"
# Let the serial line drain before the power goes.
sleep 1
systemctl poweroff
