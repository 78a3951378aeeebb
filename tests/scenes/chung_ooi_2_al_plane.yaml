# Chung & Ooi (2011) test 2: an aluminium-alloy sphere hits a rigid plane head-on, no damping.
# Closed form (Hertz, shared/reference/verification-benchmarks.md), with E* = E / (1 - nu^2) for a
# rigid plane, R* = R, m* = m = rho 4/3 pi R^3:
#   delta_max = (15 m v^2 / (16 E* sqrt(R)))^(2/5) = 4.9717e-5 m
#   F_max = 4/3 E* sqrt(R) delta_max^(3/2) = 11370 N,   t_c = 2.9432 delta_max / v = 7.3166e-4 s
# and an elastic rebound at the approach speed.
grit: 1
gravity: [0, 0, 0]
materials:
  al_alloy: {youngs_modulus: 7.0e10, poisson_ratio: 0.30, density: 2699}
  rigid_plane: {rigid: true}
pairs:
  - {materials: [al_alloy, rigid_plane], restitution: 1.0, static_friction: 0.0, rolling_friction: 0.0}
  - {materials: [al_alloy, al_alloy], restitution: 1.0, static_friction: 0.0, rolling_friction: 0.0}
templates:
  ball: {spheres: [[0, 0, 0, 0.10]]}
contact_model: {name: hertz_mindlin, settings: {normal_tension: allow}}
particles:
  - {template: ball, material: al_alloy, position: [0, 0, 0.10001], velocity: [0, 0, -0.2], record: true}
walls:
  - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: rigid_plane, record: true}
solver:
  time_step: 1.8e-6        # s: t_c / 400, so the sampled contact time is good to 0.25 %
  end_time: 1.0e-3         # s
output:
  timeseries_every: 1
expect:
  # wall_floor_fz is the force the particles exert on the plane (N): downwards, so negative.
  - {name: peak force, quantity: wall_floor_fz, stat: min, value: -11370, tolerance: 0.01}
  - {name: contact time, quantity: wall_floor_fz, stat: duration, value: 7.3166e-4, tolerance: 0.01}
  - {name: peak overlap, quantity: particle0_z, stat: min, value: 0.099950283, absolute_tolerance: 5.0e-7}
  - {name: elastic rebound, quantity: particle0_vz, stat: final, value: 0.2, tolerance: 0.01}
