# grit quickstart: the paper's wheel (D = 53.49 cm, 980.33 N, omega = 0.36493 rad/s) at 20 % slip on
# a small bin of GEMM 1311 sand made of two-sphere clumps. `tools/demo` runs it and plots it; on
# its own: grit run scenes/quickstart.yaml -o out/quickstart
# The bed is built once (a block filled in two layers with periodic x boundaries, tiled twice, settled) and saved beside this file
# in beds/; later runs reuse it. SI units throughout (docs/scenes.md lists every key).
grit: 1
include: materials/gemm.yaml
variables:
  material: "1311"
templates:
  # The paper's particle: spheres of r = 9.5 mm overlapping by 37.47 % of r, two per clump.
  gemm_pair: {chain: {count: 2, radius: 0.0095, overlap: 0.3747}}
distributions:
  sand: {type: normal, sigma: 0.05, min: 0.9, max: 1.1}
contact_model: {name: auto}
bed:
  file: beds/quickstart_gemm${material}.h5
  box: {lo: [-0.5, -0.15, 0.0], hi: [0.5, 0.15, 0.4]}
  wall_material: gemm${material}_geometry
  template: gemm_pair
  distribution: sand
  material: gemm${material}
  layers: 2                 # each layer is rained in above the settled last one
  fill_height: 0.28         # m of loose lattice per layer (about 10 % solid: ~4.5 cm settled)
  blocks: 2                 # settled periodically, then tiled along x
  block_settle_time: 0.4    # s per layer
  max_settle_time: 1.5      # s
  kinetic_energy: 0.05      # J: settled below this
  seed: 7
wheel:
  mesh: ../meshes/wheel_smooth.obj
  material: gemm${material}_geometry
  radius: 0.26745           # m
  width: 0.1699             # m
  mass: 99.93               # kg: 980.33 N
  start_x: -0.25            # m
  clearance: 0.002          # m above the bed surface at t = 0
  driver:
    name: constant_slip
    settings: {omega: 0.36493, slip: 0.2, ramp_time: 0.2}
solver:
  time_step: 2.07e-5        # s: the paper's step
  end_time: 2.5             # s
output:
  timeseries_every: 100
  snapshot_every: 24000     # about every 0.5 s
  checkpoint_every: 50000
  summary: {wheel_x: [-0.2, -0.07]}
