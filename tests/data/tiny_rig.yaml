# A tiny wheel rig for testing tools/sweep (not physics): takes variables.material and
# variables.slip (and variables.bed_seed) like the real rigs, on a 0.5 m bin of single spheres,
# 4 cm of wheel travel.
grit: 1
include: ../../scenes/materials/gemm.yaml
variables:
  material: "1311"
  slip: "0.2"
  bed_dir: beds
  bed_seed: "1"
templates:
  sphere: {spheres: [[0, 0, 0, 0.0095]]}
contact_model: {name: auto}
bed:
  file: ${bed_dir}/tiny_gemm${material}_s${bed_seed}.h5
  seed: "${bed_seed}"
  box: {lo: [-0.25, -0.12, 0.0], hi: [0.25, 0.12, 0.3]}
  wall_material: gemm${material}_geometry
  template: sphere
  material: gemm${material}
  fill_height: 0.12
  max_settle_time: 0.2
  kinetic_energy: 0.01
wheel:
  mesh: ../../meshes/wheel_smooth.obj
  material: gemm${material}_geometry
  radius: 0.26745
  width: 0.1699
  mass: 99.93
  start_x: -0.05
  clearance: 0.0
  driver: {name: constant_slip, settings: {omega: 3.0, slip: "${slip}"}}
solver:
  time_step: 2.07e-5
  end_wheel_x: -0.01
  max_time: 0.5
output:
  timeseries_every: 50
  summary: {wheel_x: [-0.04, -0.01]}
