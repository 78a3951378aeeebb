# `clearance_from: grains` starts the wheel clear of every grain under it (the highest one's top
# 2 mm below its rim), so it falls freely: no soil force for the first 15 ms (a 1.1 mm fall), and
# its vertical speed at the last step (725 steps of 2.07e-5 s, t = 0.0150075 s) is
# g t = 0.147224 m/s downwards (Bullet's semi-implicit Euler is exact for the velocity). With the default
# (`surface`) the same wheel starts 2 mm above the bed's mean surface and is loaded at once by the
# grains standing above it.
grit: 1
include: wheel_rest.yaml
wheel:
  clearance_from: grains
solver:
  end_time: 0.015
expect:
  - {name: no grain touched, quantity: vertical_force, stat: max, time: [0, 0.015], value: 0, absolute_tolerance: 1e-9}
  - {name: free fall, quantity: wheel_vz, stat: final, value: -0.1472236, tolerance: 1e-5}
