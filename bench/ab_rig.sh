#!/usr/bin/env bash
# A/B of grit binaries on the reduced wheel rig: each binary runs the rig's first STEPS steps
# (default 3000) from its saved bed, RUNS times (default 3), alternating binaries so that this
# machine's drift hits all alike. Prints each run's phase seconds (from the result's attributes) and
# the median of each binary. Results of the binaries are not compared here: a change meant to be
# bitwise neutral is checked by comparing the result files (h5diff), one meant to change round-off
# by a unit test.
#   bench/ab_rig.sh MATERIAL BINARY_A BINARY_B [BINARY_C ...]
#   STEPS=3000 RUNS=3 SLIP=0.2 bench/ab_rig.sh 1308 /tmp/grit_before build/src/app/grit
# The bed must exist (tools/sweep or `grit bed scenes/reduced/rig.yaml --set variables.material=M`).
set -euo pipefail
[ $# -ge 3 ] || { sed -n 2,10p "$0"; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
material=$1
shift
steps=${STEPS:-3000}
runs=${RUNS:-3}
slip=${SLIP:-0.2}
out=$(mktemp -d /tmp/grit-ab-XXXXXX)
end=$(/usr/bin/python3 -c "print($steps * 2.07e-5)")
for r in $(seq 1 "$runs"); do
    i=0
    for bin in "$@"; do
        i=$((i + 1))
        dir=$out/bin${i}_run$r
        "$bin" run "$root/scenes/reduced/rig.yaml" --set variables.material="$material" \
            --set variables.slip="$slip" --set solver.max_time="$end" \
            --set output.checkpoint_every=100000000 -o "$dir" --threads 1 --quiet >/dev/null
    done
done
/usr/bin/python3 - "$out" "$runs" "$@" <<'EOF'
import statistics, sys
import h5py
out, runs, bins = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
keys = ["phase_integrate_s", "phase_pairs_s", "phase_walls_s", "phase_rebuild_s", "phase_reduce_s", "wall_time_s"]
print("binary run " + " ".join(k.replace("phase_", "").replace("_s", "") for k in keys) + "  (s)")
for i, b in enumerate(bins, 1):
    rows = []
    for r in range(1, runs + 1):
        with h5py.File("%s/bin%d_run%d/result.h5" % (out, i, r), "r") as f:
            rows.append([float(f.attrs[k]) for k in keys])
        print("%d %d " % (i, r) + " ".join("%.2f" % v for v in rows[-1]))
    print("%d median " % i + " ".join("%.2f" % statistics.median(c) for c in zip(*rows)) + "  " + b)
EOF
rm -rf "$out"
