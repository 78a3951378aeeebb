#!/usr/bin/env bash
# SIGTERM makes a run write a checkpoint and exit 143; `grit run --resume` then finishes it, and the
# result equals an uninterrupted run's to the last bit. usage: signal_resume.sh GRIT SCENE_DIR WORK_DIR
# The signal comes one second after the start. A machine fast enough to finish the run before that
# (exit 0) gets a run twice as long, up to five times, so the test does not depend on its speed.
set -euo pipefail
grit="$1"; scenes="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
end=0.4
for try in 1 2 3 4 5; do
  args=("$scenes/chung_ooi_2_al_plane.yaml" --quiet --set solver.end_time=$end --set solver.time_step=1e-6
        --set output.timeseries_every=100 --set 'expect=[]')
  rm -rf "$work/split"
  "$grit" run "${args[@]}" -o "$work/split" > /dev/null &
  pid=$!
  sleep 1
  kill -TERM "$pid" 2>/dev/null || true
  set +e
  wait "$pid"
  rc=$?
  set -e
  [ "$rc" -eq 0 ] || break
  echo "the run of ${end} s finished within a second; trying one twice as long"
  end=$(/usr/bin/python3 -c "print(2 * $end)")
done
[ "$rc" -eq 143 ] || { echo "expected exit code 143 after SIGTERM, got $rc"; exit 1; }
[ -f "$work/split/checkpoint.h5" ] || { echo "no checkpoint after SIGTERM"; exit 1; }
"$grit" run "${args[@]}" --resume "$work/split/checkpoint.h5" > /dev/null
"$grit" run "${args[@]}" -o "$work/whole" > /dev/null
/usr/bin/python3 - "$work/whole/result.h5" "$work/split/result.h5" <<'PY'
import sys, h5py
str_attr = lambda v: v.decode() if isinstance(v, bytes) else v  # VL str, or bytes from older files
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
assert str_attr(b.attrs["status"]) == "finished", b.attrs["status"]
for c in a["timeseries"]:
    x, y = a["timeseries"][c][:], b["timeseries"][c][:]
    assert len(x) == len(y) and (x == y).all(), "column %s differs after SIGTERM and resume" % c
print("SIGTERM, checkpoint and resume: %d records equal bitwise" % len(a["timeseries"]["time"]))
PY
