# The paper's full single-wheel rig (Table 1): a smooth rigid wheel, D = 53.49 cm, W = 16.99 cm,
# 980.33 N, free to sink, driven at omega r = 97.6 mm/s and slip i (forward speed omega r (1 - i),
# Eq. 14), in a 301.5 x 48 x 60.5 cm box of 60 cm of GEMM sand built from five blocks. The wheel
# travels from x = -1.3 m to +1.3 m; net traction, gross traction, sinkage and slip are averaged over
# -1 m ... +1 m.
#
#   grit bed scenes/paper/rig.yaml --set variables.material=1706          # once per material
#   grit run scenes/paper/rig.yaml --set variables.material=1706 --set variables.slip=0.2 -o out/1706_20
#
# One bed per material (beds/paper_gemm<material>.h5 beside this file) serves every slip. Materials:
# 1507 1301 1311 1615 1706 1111 1501 1308 1105 1636 (contact_model auto picks Hertz-Mindlin + JKR
# for the five with gamma > 0). Particles: two spheres of r = 9.5 mm overlapping by 37.47 % of r
# (the paper does not say how many spheres; see shared/reference/gemm-materials.md), sizes scaled by
# a normal distribution of mean 1. The time step is the paper's, 2.07e-5 s.
grit: 1
include: ../materials/gemm.yaml
variables:
  material: "1311"
  slip: "0.2"
  bed_step: "0.2"           # bed building's step, of the Rayleigh step: 0.1 for e^p = 0.15 (1301, 1105),
                            # whose strongly damped contacts are unstable at 0.2 (docs/granular.md); tools/sweep
                            # sets it from the material's restitution (tools/study_materials.py)
templates:
  gemm_pair: {chain: {count: 2, radius: 0.0095, overlap: 0.3747}}
distributions:
  # sigma 0.1 truncated to [0.7, 1.3]: the smallest spheres (6.7 mm) make the paper's 2.07e-5 s
  # about 5 % of the Rayleigh step, as the paper states.
  gemm_sizes: {type: normal, sigma: 0.1, min: 0.7, max: 1.3}
contact_model: {name: auto}
bed:
  file: ../beds/paper_gemm${material}.h5
  box: {lo: [-1.5075, -0.24, 0.0], hi: [1.5075, 0.24, 0.605]}
  wall_material: gemm${material}_geometry
  template: gemm_pair
  distribution: gemm_sizes
  material: gemm${material}
  blocks: 5                 # the paper: five identical blocks along x
  layers: 11                # each rained in as 0.6 m of loose lattice, about 5.4 cm settled
  fill_height: 0.6          # m per layer: 11 x 1296 clumps per block, about 0.6 m of soil
  block_settle_time: 0.5    # s per layer
  max_settle_time: 3.0      # s for the tiled bed
  kinetic_energy: 0.5       # J over about 1e5 clumps
  time_step_fraction: "${bed_step}"
  seed: 1
wheel:
  mesh: ../../meshes/wheel_smooth.obj
  material: gemm${material}_geometry
  radius: 0.26745           # m
  width: 0.1699             # m
  mass: 99.93               # kg
  start_x: -1.3             # m
  clearance: 0.005          # m above the bed surface at t = 0
  driver:
    name: constant_slip
    settings: {omega: 0.36493, slip: "${slip}", ramp_time: 0.5}
solver:
  time_step: 2.07e-5        # s
  end_wheel_x: 1.3          # m
  max_time: 80              # s: at the slowest slip (54.8 %) the wheel needs about 59 s
  rigid_origin: axle        # Bullet measures from the axle's height (see scenes/reduced/rig.yaml)
output:
  timeseries_every: 500     # about every 10 ms
  snapshot_every: 250000    # about every 5 s
  checkpoint_every: 100000
  summary: {wheel_x: [-1.0, 1.0]}
