#!/usr/bin/env bash
# A run whose disk fills (a file-size limit, `ulimit -f`, with SIGXFSZ ignored so writes fail as on
# a full disk; and, where this user may mount one, a small tmpfs): it stops with exit 4 naming the
# file and what is short, its result stays readable with the rows flushed before (status "failed:
# ..."), no process crashes at exit, and once there is room `--resume` finishes the run with the same
# timeseries, bit for bit, as a run that never failed.
# usage: disk_full.sh GRIT SCENE_DIR WORK_DIR
set -euo pipefail
grit="$1"; scenes="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
args=("$scenes/chung_ooi_2_al_plane.yaml" --quiet --set solver.end_time=0.03 --set solver.time_step=1e-6
      --set output.flush_every=100 --set output.checkpoint_every=2000)
"$grit" run "${args[@]}" -o "$work/ref" > /dev/null

check_failed() { # folder, message, exit code
    local dir="$1" msg="$2" rc="$3"
    [ "$rc" -eq 4 ] || { echo "exit $rc, expected 4: $msg"; exit 1; }
    grep -q "result.h5" <<<"$msg" || { echo "message does not name the file: $msg"; exit 1; }
    grep -q "keeps its first" <<<"$msg" || { echo "message does not say what is kept: $msg"; exit 1; }
    /usr/bin/python3 - "$dir/result.h5" "$work/ref/result.h5" <<'PY'
import sys, h5py, numpy as np
str_attr = lambda v: v.decode() if isinstance(v, bytes) else v  # VL str, or bytes from older files
with h5py.File(sys.argv[1], "r") as f, h5py.File(sys.argv[2], "r") as r:
    n = len(f["timeseries"]["time"])
    status = str_attr(f.attrs["status"])
    assert 100 <= n < len(r["timeseries"]["time"]), n
    assert status.startswith("failed: cannot write"), status
    for c in r["timeseries"]:
        assert np.array_equal(f["timeseries"][c][:], r["timeseries"][c][:n]), c
    print("kept %d records, readable and equal to the reference's; status %r" % (n, status))
PY
}

resume_and_compare() { # folder
    local dir="$1"
    "$grit" run "${args[@]}" --resume "$dir/checkpoint.h5" > /dev/null
    /usr/bin/python3 - "$dir/result.h5" "$work/ref/result.h5" <<'PY'
import sys, h5py, numpy as np
str_attr = lambda v: v.decode() if isinstance(v, bytes) else v  # VL str, or bytes from older files
with h5py.File(sys.argv[1], "r") as f, h5py.File(sys.argv[2], "r") as r:
    assert str_attr(f.attrs["status"]) == "finished", f.attrs["status"]
    for c in r["timeseries"]:
        assert np.array_equal(f["timeseries"][c][:], r["timeseries"][c][:]), c
    print("resumed to the end: %d records, equal to the reference bit for bit" % len(f["timeseries"]["time"]))
PY
}

# 1. A file-size limit of 1 MiB: the result outgrows it part way.
set +e
msg=$( (trap '' XFSZ; ulimit -f 1024; "$grit" run "${args[@]}" -o "$work/limit") 2>&1); rc=$?
set -e
grep -q "file-size limit" <<<"$msg" || { echo "message does not name the limit: $msg"; exit 1; }
check_failed "$work/limit" "$msg" "$rc"
[ ! -e "$work/limit/grit.lock" ] || { echo "the lock outlived its run"; exit 1; }
resume_and_compare "$work/limit"

# 2. A full tmpfs, where this user may mount one (root in a container usually may).
mnt="$work/tmpfs"; mkdir -p "$mnt"
if mount -t tmpfs -o size=1200k tmpfs "$mnt" 2>/dev/null; then
    trap 'umount "$mnt" 2>/dev/null || true' EXIT
    set +e
    msg=$("$grit" run "${args[@]}" -o "$mnt/out" 2>&1); rc=$?
    set -e
    grep -q "the disk is full" <<<"$msg" || { echo "message does not say the disk is full: $msg"; exit 1; }
    check_failed "$mnt/out" "$msg" "$rc"
    mount -o remount,size=20m "$mnt"
    resume_and_compare "$mnt/out"
else
    echo "no tmpfs could be mounted here: the full-disk case ran as a file-size limit only"
fi
echo "disk full: the run stops with exit 4, keeps what it flushed, and resumes"
