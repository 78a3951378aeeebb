#!/usr/bin/env bash
# SIGINT or SIGTERM while a bed is being built stops it: grit bed exits 130, grit run 143, and no bed
# (or result) is saved. usage: signal_bed.sh GRIT SOURCE_DIR WORK_DIR
set -euo pipefail
grit="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
scene="$src/scenes/quickstart.yaml"
"$grit" bed "$scene" --set bed.file="$work/bed.h5" --threads 1 > "$work/bed.log" 2>&1 &
pid=$!
sleep 2
kill -INT "$pid"
set +e; wait "$pid"; rc=$?; set -e
[ "$rc" -eq 130 ] || { echo "grit bed after SIGINT: exit $rc, expected 130"; cat "$work/bed.log"; exit 1; }
grep -q "stopped by SIGINT while settling" "$work/bed.log" || { echo "no stop message:"; cat "$work/bed.log"; exit 1; }
[ ! -e "$work/bed.h5" ] || { echo "a bed was saved after SIGINT"; exit 1; }
"$grit" run "$scene" --set bed.file="$work/bed.h5" -o "$work/run" --threads 1 --quiet > "$work/run.log" 2>&1 &
pid=$!
sleep 2
kill -TERM "$pid"
set +e; wait "$pid"; rc=$?; set -e
[ "$rc" -eq 143 ] || { echo "grit run after SIGTERM: exit $rc, expected 143"; cat "$work/run.log"; exit 1; }
[ ! -e "$work/bed.h5" ] || { echo "a bed was saved after SIGTERM"; exit 1; }
[ ! -e "$work/run/result.h5" ] || { echo "a result was written for a run stopped before it began"; exit 1; }
[ ! -e "$work/run/grit.lock" ] || { echo "the run's lock outlived it"; exit 1; }
echo "bed build stopped by SIGINT (exit 130) and SIGTERM (exit 143), nothing saved"
