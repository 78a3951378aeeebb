#!/usr/bin/env bash
# Dense-bed benchmark: settled beds of N spheres and N two-sphere clumps (GEMM 1311, dt = 2.07e-5 s),
# stepped STEPS steps at 1 and 2 threads, RUNS runs each; prints every run and the median.
# Usage: bench/run_bench.sh [N ...]   (default 10000 50000 200000). Beds are cached in build/bench-beds.
# KINDS="1 2" selects spheres per particle (1: spheres, 2: two-sphere clumps).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build >/dev/null
B=build/bench/grit_bench
mkdir -p build/bench-beds
STEPS=${STEPS:-1000}
RUNS=${RUNS:-3}
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(10000 50000 200000)
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
for n in "${sizes[@]}"; do
  for k in ${KINDS:-1 2}; do
    bed=build/bench-beds/bed_${n}_${k}.bin
    [ -f "$bed" ] || $B make --n "$n" --spheres "$k" --out "$bed" 2>/dev/null
    for t in 1 2; do
      rates=()
      for r in $(seq "$RUNS"); do
        out=$($B run --n "$n" --spheres "$k" --bed "$bed" --steps "$STEPS" --threads "$t")
        echo "$out"
        rates+=("$(echo "$out" | grep '^grit ' | sed 's/.*particle_steps_per_s=\([^ ]*\).*/\1/')")
      done
      med=$(printf '%s\n' "${rates[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
      echo "MEDIAN n=$n spheres_per_clump=$k threads=$t particle_steps_per_s=$med"
    done
  done
done
