# Chung & Ooi (2011) test 1: two glass spheres meet head-on at +-10 m/s, no damping.
# Closed form (verification-benchmarks.md): E* = E / (2 (1 - nu^2)), R* = R / 2, m* = m / 2,
# relative speed 20 m/s: delta_max = 2.7411e-4 m, F_max = 10697 N, t_c = 4.0339e-5 s.
grit: 1
gravity: [0, 0, 0]
materials:
  glass: {youngs_modulus: 4.8e10, poisson_ratio: 0.20, density: 2800}
pairs:
  - {materials: [glass, glass], restitution: 1.0, static_friction: 0.0, rolling_friction: 0.0}
templates:
  ball: {spheres: [[0, 0, 0, 0.010]]}
contact_model: {name: hertz_mindlin}
particles:
  - {template: ball, material: glass, position: [-0.010001, 0, 0], velocity: [10, 0, 0], record: true}
  - {template: ball, material: glass, position: [0.010001, 0, 0], velocity: [-10, 0, 0], record: true}
solver:
  time_step: 1.0e-7   # s: t_c / 400
  end_time: 5.0e-5    # s
output:
  timeseries_every: 1
expect:
  # particle1_fx is the contact force on the right sphere (N): it pushes it towards +x.
  - {name: peak force, quantity: particle1_fx, stat: max, value: 10697, tolerance: 0.01}
  - {name: contact time, quantity: particle1_fx, stat: duration, value: 4.0339e-5, tolerance: 0.01}
  # The right sphere's centre gets closest to x = 0 at R - delta_max / 2.
  - {name: peak overlap, quantity: particle1_x, stat: min, value: 0.0098629, absolute_tolerance: 1.4e-6}
  - {name: elastic rebound, quantity: particle1_vx, stat: final, value: 10, tolerance: 0.01}
