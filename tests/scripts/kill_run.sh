#!/usr/bin/env bash
# A run killed with SIGKILL mid-way leaves a result file that opens and holds the records flushed
# before the kill. usage: kill_run.sh GRIT SCENE_DIR WORK_DIR
set -euo pipefail
grit="$1"; scenes="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
# A long drop test: one record per step, flushed every 5000 records.
"$grit" run "$scenes/chung_ooi_2_al_plane.yaml" -o "$work" --quiet \
  --set solver.end_time=100 --set solver.time_step=1e-6 --set output.flush_every=5000 &
pid=$!
# Let it write several flushes (one record per step, tens of thousands of steps a second), then
# kill it without warning, at whatever it is doing.
sleep 1.5
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
/usr/bin/python3 - "$work/result.h5" <<'PY'
import sys, h5py
str_attr = lambda v: v.decode() if isinstance(v, bytes) else v  # VL str, or bytes from older files
with h5py.File(sys.argv[1], "r") as f:
    ts = f["timeseries"]
    n = len(ts["time"])
    lengths = {len(ts[c]) for c in ts}
    status = str_attr(f.attrs["status"])
    assert n > 1, "no flushed records survived the kill"
    assert (n - 1) % 5000 == 0, "records are not whole flushes: %d" % n
    assert lengths == {n}, "columns differ in length after the kill: %s" % lengths
    assert status == "running", status
    print("killed run: %d records readable, status %r" % (n, status))
PY
