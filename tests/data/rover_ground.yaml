# The rover on rigid ground only (no particles): Bullet's contacts carry it. For checkpoint tests.
grit: 1
include: [../../scenes/materials/gemm.yaml, ../../scenes/vehicle/rover.yaml]
variables:
  x0: -1.2
  x_front: -0.95
  x_rear: -1.35
  z0: 0.1002
  wheel_speed: 2.0
  wheel_material: gemm1311_geometry
contact_model: {name: hertz_mindlin}
ground: {mesh: ../../meshes/ground_pit_short.obj, friction: 0.8}
solver: {time_step: 1.0e-4, end_time: 0.4}
output: {timeseries_every: 10}
