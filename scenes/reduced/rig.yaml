# A reduced version of the paper's rig for 2-core machines: the same wheel (D = 53.49 cm,
# 980.33 N, free to sink), the same box width (48 cm), particles, materials and time step, but a
# 1.2 m long bin with about 27 cm of soil (5 layers), and the wheel's travel from x = -0.4 m averaged over
# -0.25 ... +0.25 m. The run stops at the window's end: nothing after it enters a result (a run on to
# +0.4 m gave bitwise the same window means and took 18 % more steps). Whether its means match the full rig's within 5 % is what the convergence study
# in docs/validation.md has to show; until it does, treat its numbers as the reduced rig's only.
#
#   tools/sweep scenes/reduced/rig.yaml --materials 1311,1706 -j 2 -o out/convergence/base
# The variables below the first three are the rig's size; tools/convergence enlarges them one at a
# time (each size gets its own bed file).
grit: 1
include: ../materials/gemm.yaml
variables:
  material: "1311"
  slip: "0.2"
  omega: "0.36493"          # rad/s: omega r = 97.6 mm/s as in the paper
  lo_x: "-0.6"              # m: bin ends
  hi_x: "0.6"
  blocks: "2"               # settled blocks tiled along x (one per 0.6 m)
  layers: "5"               # soil layers, about 5.5 cm each when settled
  top: "0.4"                # m: height of the bin's walls
  start_x: "-0.4"           # m: wheel travel
  end_x: "0.25"             # m: the window's end (see the top)
  window_lo: "-0.25"        # m: averaging window of the wheel's x
  window_hi: "0.25"
  time_step: "2.07e-5"      # s: the paper's (5 % of the Rayleigh step)
  bed_seed: "1"             # random seed of the bed's packing: repeats on other seeds measure scatter
  bed_step: "0.2"           # bed building's step, of the Rayleigh step: 0.1 for e^p = 0.15 (1301, 1105),
                            # whose strongly damped contacts are unstable at 0.2 (docs/granular.md); tools/sweep
                            # sets it from the material's restitution (tools/study_materials.py)
templates:
  gemm_pair: {chain: {count: 2, radius: 0.0095, overlap: 0.3747}}
distributions:
  gemm_sizes: {type: normal, sigma: 0.1, min: 0.7, max: 1.3}
contact_model: {name: auto}
bed:
  file: ../beds/reduced_gemm${material}_x${hi_x}_l${layers}_s${bed_seed}.h5
  box: {lo: ["${lo_x}", -0.24, 0.0], hi: ["${hi_x}", 0.24, "${top}"]}
  wall_material: gemm${material}_geometry
  template: gemm_pair
  distribution: gemm_sizes
  material: gemm${material}
  blocks: "${blocks}"
  layers: "${layers}"
  fill_height: 0.6
  block_settle_time: 0.5
  max_settle_time: 2.0
  kinetic_energy: 0.1       # J over about 13 000 clumps
  time_step_fraction: "${bed_step}"
  seed: "${bed_seed}"
wheel:
  mesh: ../../meshes/wheel_smooth.obj
  material: gemm${material}_geometry
  radius: 0.26745
  width: 0.1699
  mass: 99.93
  start_x: "${start_x}"
  clearance: 0.005
  driver:
    name: constant_slip
    settings: {omega: "${omega}", slip: "${slip}", ramp_time: 0.5}
solver:
  time_step: "${time_step}"
  end_wheel_x: "${end_x}"
  max_time: 30
  # Bullet (single precision) measures from the axle: the wheel's height resolved to nanometres, not
  # the 6e-8 m that loses its slow sinking (the default with a wheel; written out so checkpoints and
  # results from before, made at the world origin, do not pass for this scene's).
  rigid_origin: axle
output:
  timeseries_every: 500
  snapshot_every: 250000
  checkpoint_every: 100000
  summary: {wheel_x: ["${window_lo}", "${window_hi}"]}
