#!/usr/bin/env bash
# grit against LAMMPS (pair_style granular: hertz/material, damping tsuji, tangential mindlin) on the
# same settled sphere bed, time step (2.07e-5 s) and step count. Prints both throughputs and the ratio.
# Usage: bench/compare_lammps.sh [N] [STEPS] [RUNS]   (default 50000 1000 3). Needs `lammps` (apt).
set -euo pipefail
cd "$(dirname "$0")/.."
GRIT_WITH_LAMMPS=1 tools/build >/dev/null
N=${1:-50000}; STEPS=${2:-1000}; RUNS=${3:-3}
B=build/bench/grit_bench
mkdir -p build/bench-beds
bed=build/bench-beds/bed_${N}_1.bin
[ -f "$bed" ] || $B make --n "$N" --spheres 1 --out "$bed" 2>/dev/null
data=build/bench-beds/bed_${N}_1.data
$B lammps --n "$N" --bed "$bed" --out "$data"
skin=0.0016625 # grit's default: 0.25 x smallest radius (0.7 x 9.5 mm)
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
lmp_rate() { # ranks
  for r in $(seq "$RUNS"); do
    t=$(cd build/bench-beds && mpirun --allow-run-as-root --oversubscribe -np "$1" lmp -in ../../bench/lammps_bed.in \
        -var data "$(basename "$data")" -var steps "$STEPS" -var skin "$skin" -log none 2>&1 |
        grep "Loop time" | tail -1 | awk '{print $4}')
    awk -v n="$N" -v s="$STEPS" -v t="$t" 'BEGIN {printf "%.4e\n", n * s / t}'
  done | median
}
grit_rate() { # threads
  for r in $(seq "$RUNS"); do
    $B run --n "$N" --bed "$bed" --steps "$STEPS" --threads "$1" | sed 's/.*particle_steps_per_s=\([^ ]*\).*/\1/'
  done | median
}
echo "N=$N spheres, $STEPS steps, median of $RUNS runs, particle-steps/s"
for p in 1 2; do
  g=$(grit_rate "$p"); l=$(lmp_rate "$p")
  awk -v p="$p" -v g="$g" -v l="$l" 'BEGIN {printf "%d thread(s)/rank(s): grit %.3e  LAMMPS %.3e  ratio grit/LAMMPS %.2f\n", p, g, l, g / l}'
done
