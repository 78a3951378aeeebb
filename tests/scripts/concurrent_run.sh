#!/usr/bin/env bash
# Two runs into one output folder at once: the second is refused (exit 3, naming the writer and the
# lock) without touching the first, whose result stays readable and resumable.
# usage: concurrent_run.sh GRIT SCENE_DIR WORK_DIR
set -euo pipefail
grit="$1"; scenes="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
args=("$scenes/chung_ooi_2_al_plane.yaml" --quiet --set solver.end_time=100 --set solver.time_step=1e-6
      --set output.flush_every=5000)
"$grit" run "${args[@]}" -o "$work/out" &
first=$!
for _ in $(seq 100); do [ -f "$work/out/result.h5" ] && break; sleep 0.05; done
sleep 0.5
set +e
msg=$("$grit" run "${args[@]}" -o "$work/out" 2>&1); rc=$?
forced=$("$grit" run "${args[@]}" -o "$work/out" --force 2>&1); rc_forced=$?
set -e
kill -INT "$first"
set +e; wait "$first"; rc_first=$?; set -e
[ "$rc" -eq 3 ] || { echo "second writer: exit $rc, expected 3: $msg"; exit 1; }
[ "$rc_forced" -eq 3 ] || { echo "second writer with --force: exit $rc_forced, expected 3: $forced"; exit 1; }
grep -q "is being written by process $first" <<<"$msg" || { echo "message does not name the writer: $msg"; exit 1; }
grep -q "grit.lock" <<<"$msg" || { echo "message does not name the lock: $msg"; exit 1; }
[ "$rc_first" -eq 130 ] || { echo "first run: exit $rc_first, expected 130 (SIGINT)"; exit 1; }
[ ! -e "$work/out/grit.lock" ] || { echo "the lock outlived its run"; exit 1; }
/usr/bin/python3 - "$work/out/result.h5" <<'PY'
import sys, h5py
str_attr = lambda v: v.decode() if isinstance(v, bytes) else v  # VL str, or bytes from older files
with h5py.File(sys.argv[1], "r") as f:
    n = len(f["timeseries"]["time"])
    status = str_attr(f.attrs["status"])
    assert n > 1, "no records"
    assert status.startswith("interrupted"), status
    print("first run: %d records readable, status %r" % (n, status))
PY
# It resumes (and is stopped again at once by its end time being far: SIGINT after a moment).
"$grit" run "${args[@]}" --resume "$work/out/checkpoint.h5" &
again=$!
sleep 1
kill -INT "$again"
set +e; wait "$again"; rc_again=$?; set -e
[ "$rc_again" -eq 130 ] || { echo "resume: exit $rc_again, expected 130"; exit 1; }
echo "concurrent writers: second refused (exit 3), first kept and resumed"
