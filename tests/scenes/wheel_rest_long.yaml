# The resting wheel of wheel_rest.yaml on a bin twice as long, with the active region on (the default
# with a wheel): the soil beyond the wheel's bounding sphere plus 0.1 m freezes (about half the clumps
# over the window), and the wheel still carries its weight, m g = 99.93 kg x 9.81 m/s^2 = 980.33 N,
# within 0.5 % over 0.8 ... 1.4 s. With the region off the same bed gives 977.6 N (-0.27 %), with it
# 979.8 N (-0.05 %). The frozen fraction is checked too, so the test cannot pass with nothing frozen.
grit: 1
include: wheel_rest.yaml
bed:
  file: ${bed_dir}/wheel_rest_long_gemm1311.h5
  box: {lo: [-0.5, -0.13, 0.0], hi: [0.5, 0.13, 0.2]}
expect:
  - {name: wheel weight carried, quantity: vertical_force, stat: mean, time: [0.8, 1.4], value: 980.33, tolerance: 0.005}
  - {name: far soil frozen, quantity: frozen_fraction, stat: mean, time: [0.8, 1.4], value: 0.45, absolute_tolerance: 0.25}
  - {name: no net traction at rest, quantity: net_traction, stat: mean, time: [0.8, 1.4], value: 0, absolute_tolerance: 49}
