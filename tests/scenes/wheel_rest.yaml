# The wheel resting on a bed with its slider free carries its weight: the mean vertical soil force
# over 0.8 ... 1.4 s equals m g = 99.93 kg x 9.81 m/s^2 = 980.33 N within 1 %, and the net traction
# is near zero. The window spans several periods of the wheel's bounce on the soil and starts late
# enough for the bounce to have decayed: a window mean is off by m dv / T (dv the change of vertical
# speed across the window, T its length). A small bed of single GEMM 1311 spheres, built by the bed
# factory (ctest sets variables.bed_dir to a folder in the build tree).
grit: 1
variables:
  bed_dir: beds
include: ../../scenes/materials/gemm.yaml
templates:
  sphere: {spheres: [[0, 0, 0, 0.0095]]}
distributions:
  sand: {type: normal, sigma: 0.05, min: 0.9, max: 1.1}
contact_model: {name: hertz_mindlin}
bed:
  file: ${bed_dir}/wheel_rest_gemm1311.h5
  box: {lo: [-0.25, -0.13, 0.0], hi: [0.25, 0.13, 0.2]}
  wall_material: gemm1311_geometry
  template: sphere
  distribution: sand
  material: gemm1311
  fill_height: 0.12
  max_settle_time: 0.8
  kinetic_energy: 0.001
wheel:
  mesh: ../../meshes/wheel_smooth.obj
  material: gemm1311_geometry
  radius: 0.26745
  width: 0.1699
  mass: 99.93
  start_x: 0.0
  clearance: 0.002
  driver: {name: constant_slip, settings: {omega: 0, slip: 0}}
solver:
  time_step: 2.07e-5
  end_time: 1.4
output:
  timeseries_every: 1
expect:
  - {name: wheel weight carried, quantity: vertical_force, stat: mean, time: [0.8, 1.4], value: 980.33, tolerance: 0.01}
  - {name: no net traction at rest, quantity: net_traction, stat: mean, time: [0.8, 1.4], value: 0, absolute_tolerance: 49}
