#!/usr/bin/env bash
# grit on a shared machine: the dense-bed benchmark at 1 and 2 threads while LOAD other
# single-threaded busy processes run beside it (a load generator: a shell busy loop), with the
# OpenMP wait policies given in POLICIES ("default" leaves OMP_WAIT_POLICY unset). Runs alternate
# (run r of every policy and thread count before run r + 1), so drift hits all alike.
# Usage: bench/shared_load.sh [N] [KIND]   (default 50000 spheres, KIND 1; 2: two-sphere clumps)
# Env: STEPS (300), RUNS (3), LOAD (1), POLICIES ("default passive"), BIN (build/bench/grit_bench)
set -euo pipefail
cd "$(dirname "$0")/.."
N=${1:-50000}
KIND=${2:-1}
STEPS=${STEPS:-300}
RUNS=${RUNS:-3}
LOAD=${LOAD:-1}
POLICIES=${POLICIES:-default passive}
B=${BIN:-build/bench/grit_bench}
[ -x "$B" ] || tools/build >/dev/null
mkdir -p build/bench-beds
bed=build/bench-beds/bed_${N}_${KIND}.bin
[ -f "$bed" ] || $B make --n "$N" --spheres "$KIND" --out "$bed" 2>/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); load: $LOAD busy process(es)"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
for l in $(seq "$LOAD"); do
  sh -c 'while :; do :; done' &
  pids+=($!)
done
declare -A rates
for r in $(seq "$RUNS"); do
  for pol in $POLICIES; do
    for t in 1 2; do
      if [ "$pol" = default ]; then
        out=$(env -u OMP_WAIT_POLICY $B run --n "$N" --spheres "$KIND" --bed "$bed" --steps "$STEPS" --threads "$t")
      else
        out=$(OMP_WAIT_POLICY=$pol $B run --n "$N" --spheres "$KIND" --bed "$bed" --steps "$STEPS" --threads "$t")
      fi
      rate=$(echo "$out" | grep '^grit ' | sed 's/.*particle_steps_per_s=\([^ ]*\).*/\1/')
      echo "run $r policy=$pol threads=$t particle_steps_per_s=$rate"
      rates[$pol,$t]="${rates[$pol,$t]:-} $rate"
    done
  done
done
for pol in $POLICIES; do
  for t in 1 2; do
    med=$(printf '%s\n' ${rates[$pol,$t]} | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
    echo "MEDIAN n=$N spheres_per_clump=$KIND load=$LOAD policy=$pol threads=$t particle_steps_per_s=$med"
  done
done
