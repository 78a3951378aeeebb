#!/usr/bin/env bash
# grit against LAMMPS (pair_style granular: hertz/material, damping tsuji, tangential mindlin) on the
# same settled sphere bed, time step (2.07e-5 s) and step count. Runs alternate between the two codes
# so that machine noise hits both alike; prints every run, the medians and their ratio.
# Usage: bench/compare_lammps.sh [N] [STEPS] [RUNS]   (default 50000 1000 5). Needs `lammps` (apt).
set -euo pipefail
cd "$(dirname "$0")/.."
GRIT_WITH_LAMMPS=1 tools/build >/dev/null
N=${1:-50000}; STEPS=${2:-1000}; RUNS=${3:-5}
B=$PWD/build/bench/grit_bench
beds=$PWD/build/bench-beds
mkdir -p "$beds"
bed=$beds/bed_${N}_1.bin
[ -f "$bed" ] || "$B" make --n "$N" --spheres 1 --out "$bed" 2>/dev/null
data=bed_${N}_1.data
"$B" lammps --n "$N" --bed "$bed" --out "$beds/$data"
skin=0.0016625 # grit's default: 0.25 x smallest radius (0.7 x 9.5 mm)
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
lmp_once() { # ranks -> particle-steps/s
  (cd "$beds" && mpirun --allow-run-as-root --oversubscribe -np "$1" lmp -in "$OLDPWD/bench/lammps_bed.in" \
     -var data "$data" -var steps "$STEPS" -var skin "$skin" -log none 2>&1) |
    grep "Loop time" | tail -1 | awk -v n="$N" -v s="$STEPS" '{printf "%.4e\n", n * s / $4}'
}
grit_once() { # threads -> particle-steps/s
  "$B" run --n "$N" --bed "$bed" --steps "$STEPS" --threads "$1" | grep -o 'particle_steps_per_s=[^ ]*' | cut -d= -f2
}
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $(lmp -h | grep -m1 'Large-scale')"
echo "N=$N spheres, $STEPS steps, $RUNS alternating runs each, particle-steps/s"
for p in 1 2; do
  g=(); l=()
  for r in $(seq "$RUNS"); do
    g+=("$(grit_once "$p")"); l+=("$(lmp_once "$p")")
    echo "  run $r, $p thread(s)/rank(s): grit ${g[-1]}  LAMMPS ${l[-1]}"
  done
  gm=$(printf '%s\n' "${g[@]}" | median); lm=$(printf '%s\n' "${l[@]}" | median)
  awk -v p="$p" -v g="$gm" -v l="$lm" 'BEGIN {printf "MEDIAN %d thread(s)/rank(s): grit %.3e  LAMMPS %.3e  ratio grit/LAMMPS %.2f\n", p, g, l, g / l}'
done
