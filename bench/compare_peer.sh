#!/usr/bin/env bash
# grit against a peer code on the same settled sphere bed, time step (2.07e-5 s) and step count:
# PEER lammps (pair_style granular: hertz/material, damping tsuji, tangential mindlin; input
# bench/lammps_bed.in) or liggghts (LIGGGHTS 3.8, pair_style gran model hertz tangential history;
# bench/liggghts_bed.in), each with a fix wall/gran floor. Runs alternate between the two codes so
# that machine noise hits both alike; prints every run, the medians and their ratio.
# Usage: bench/compare_peer.sh PEER [N] [STEPS] [RUNS]   (default 50000 1000 5). Needs the peer's
# Debian package (`lammps`, or `liggghts` and `openmpi-bin`).
set -euo pipefail
cd "$(dirname "$0")/.."
PEER=${1:?usage: bench/compare_peer.sh lammps|liggghts [N] [STEPS] [RUNS]}
case "$PEER" in
  lammps) exe=lmp; name=LAMMPS; GRIT_WITH_LAMMPS=1 tools/build >/dev/null
          version=$(lmp -h | grep -m1 'Large-scale') ;;
  liggghts) exe=liggghts; name=LIGGGHTS; GRIT_WITH_LIGGGHTS=1 tools/build >/dev/null
            version="LIGGGHTS $(dpkg-query -W -f '${Version}' liggghts)" ;;
  *) echo "compare_peer.sh: PEER is lammps or liggghts, got '$PEER'" >&2; exit 2 ;;
esac
N=${2:-50000}; STEPS=${3:-1000}; RUNS=${4:-5}
B=$PWD/build/bench/grit_bench
beds=$PWD/build/bench-beds
mkdir -p "$beds"
bed=$beds/bed_${N}_1.bin
[ -f "$bed" ] || "$B" make --n "$N" --spheres 1 --out "$bed" 2>/dev/null
data=bed_${N}_1.$PEER.data
"$B" lammps --n "$N" --bed "$bed" --out "$beds/$data"
# In LIGGGHTS the floor is atom type 2 (its pair coefficients are the geometry's).
[ "$PEER" = liggghts ] && sed -i 's/^1 atom types$/2 atom types/' "$beds/$data"
skin=0.0016625 # grit's default: 0.25 x smallest radius (0.7 x 9.5 mm)
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
peer_once() { # ranks -> particle-steps/s
  (cd "$beds" && mpirun --allow-run-as-root --oversubscribe -np "$1" "$exe" -in "$OLDPWD/bench/${PEER}_bed.in" \
     -var data "$data" -var steps "$STEPS" -var skin "$skin" -log none 2>&1) |
    grep "Loop time" | tail -1 | awk -v n="$N" -v s="$STEPS" '{printf "%.4e\n", n * s / $4}'
}
grit_once() { # threads -> particle-steps/s
  "$B" run --n "$N" --bed "$bed" --steps "$STEPS" --threads "$1" | grep -o 'particle_steps_per_s=[^ ]*' | cut -d= -f2
}
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $version"
echo "N=$N spheres, $STEPS steps, $RUNS alternating runs each, particle-steps/s"
for p in 1 2; do
  g=(); l=()
  for r in $(seq "$RUNS"); do
    g+=("$(grit_once "$p")"); l+=("$(peer_once "$p")")
    echo "  run $r, $p thread(s)/rank(s): grit ${g[-1]}  $name ${l[-1]}"
  done
  gm=$(printf '%s\n' "${g[@]}" | median); lm=$(printf '%s\n' "${l[@]}" | median)
  awk -v p="$p" -v g="$gm" -v l="$lm" -v n="$name" 'BEGIN {printf "MEDIAN %d thread(s)/rank(s): grit %.3e  %s %.3e  ratio grit/%s %.2f\n", p, g, n, l, n, g / l}'
done
