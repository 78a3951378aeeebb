# The rover (scenes/vehicle/rover.yaml) dropped onto a soil patch in a pit of the rigid ground, all
# four wheels on the soil, brakes on (wheel speed 0). At rest the wheels' vertical soil forces carry
# the whole weight, (20 + 4 x 1.5 + 4 x 0.3) kg x 9.81 m/s^2 = 266.83 N, within 1 %, and each axle's
# share is the statics of the chassis' centre of mass (front axle 0.25 m ahead of it, rear 0.15 m
# behind): front 20 g 0.15/0.4 + 2 (1.5 + 0.3) g = 108.89 N, rear 20 g 0.25/0.4 + 2 (1.5 + 0.3) g
# = 157.94 N, within 5 %. How an axle's load splits between its left and right wheel is not fixed by
# statics (four supports): the springs and the soil's unevenness set it (the surface varies by a few
# mm, and 1 mm at 2000 N/m moves 2 N), so it is checked more loosely, within 15 % of half the axle.
# The chassis rocks on its springs while the soil settles under it; from 0.9 s on it moves at
# under 2 mm/s.
grit: 1
include: [../../scenes/materials/gemm.yaml, ../../scenes/vehicle/rover.yaml]
variables:
  bed_dir: beds
  x0: 0.0
  x_front: 0.25
  x_rear: -0.15
  z0: 0.11
  wheel_speed: 0
  wheel_material: gemm1311_geometry
templates:
  sphere: {spheres: [[0, 0, 0, 0.008]]}
distributions:
  sand: {type: normal, sigma: 0.05, min: 0.9, max: 1.1}
contact_model: {name: hertz_mindlin}
ground: {mesh: ../../meshes/ground_pit_short.obj, friction: 0.8}
bed:
  file: ${bed_dir}/rover_patch_short_gemm1311.h5
  box: {lo: [-0.45, -0.4, -0.10], hi: [0.45, 0.4, 0.3]}
  wall_material: gemm1311_geometry
  template: sphere
  distribution: sand
  material: gemm1311
  fill_height: 0.11
  max_settle_time: 0.4
  kinetic_energy: 0.01
solver:
  rayleigh_fraction: 0.2
  end_time: 1.2
output:
  timeseries_every: 5
expect:
  - {name: weight carried by the soil, quantity: soil_fz_total, stat: mean, time: [0.8, 1.2], value: 266.83, tolerance: 0.01}
  - {name: front axle share, quantity: body_wheel_fl_soil_fz + body_wheel_fr_soil_fz, stat: mean, time: [0.8, 1.2], value: 108.89, tolerance: 0.05}
  - {name: rear axle share, quantity: body_wheel_rl_soil_fz + body_wheel_rr_soil_fz, stat: mean, time: [0.8, 1.2], value: 157.94, tolerance: 0.05}
  - {name: front left, quantity: body_wheel_fl_soil_fz, stat: mean, time: [0.8, 1.2], value: 54.45, tolerance: 0.15}
  - {name: front right, quantity: body_wheel_fr_soil_fz, stat: mean, time: [0.8, 1.2], value: 54.45, tolerance: 0.15}
  - {name: rear left, quantity: body_wheel_rl_soil_fz, stat: mean, time: [0.8, 1.2], value: 78.97, tolerance: 0.15}
  - {name: rear right, quantity: body_wheel_rr_soil_fz, stat: mean, time: [0.8, 1.2], value: 78.97, tolerance: 0.15}
  - {name: at rest, quantity: body_chassis_vx, stat: max, time: [0.9, 1.2], value: 0, absolute_tolerance: 0.002}
