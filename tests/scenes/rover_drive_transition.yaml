# The rover of scenes/vehicle/rover_patch.yaml, started closer to the patch, drives at 3 rad/s from
# rigid ground onto the soil: its front wheels reach the patch edge (x = 0) after about 0.4 s, its
# rear wheels after about 1.7 s. Crossing from Bullet's ground contacts to the soil must not give a vertical soil force spike
# above 3 x the weight (3 x 266.83 N = 800 N; checked as 400 +- 400 N); once all four wheels are on
# the soil it carries the whole weight, and the rover keeps going forward with positive slip.
grit: 1
include: ../../scenes/vehicle/rover_patch.yaml
variables:
  bed_dir: beds
  x0: -0.35
  x_front: -0.1
  x_rear: -0.5
solver:
  end_time: 2.7
output:
  timeseries_every: 10
  snapshot_every: 0
  checkpoint_every: 0
expect:
  - {name: no spike at the transition, quantity: soil_fz_total, stat: max, value: 400, absolute_tolerance: 400}
  # Front axle on the soil, rear on the ground: its static share 108.89 N (rover_rest_patch.yaml); the
  # drive moves some load rearwards, hence 10 %.
  - {name: soil carries the front axle, quantity: body_wheel_fl_soil_fz + body_wheel_fr_soil_fz, stat: mean, time: [0.9, 1.5], value: 108.89, tolerance: 0.1}
  - {name: soil carries it all, quantity: soil_fz_total, stat: mean, time: [2.3, 2.7], value: 266.83, tolerance: 0.1}
  # Forward speed between 0.05 m/s and the no-slip 0.345 m/s (3 rad/s on the 0.115 m lug tips).
  - {name: forward progress on the patch, quantity: body_chassis_vx, stat: mean, time: [2.3, 2.7], value: 0.2, absolute_tolerance: 0.145}
  - {name: positive slip on the patch, quantity: body_wheel_fl_slip, stat: mean, time: [2.3, 2.7], value: 0.5, absolute_tolerance: 0.49}
