# Chung & Ooi (2011) test 3 with damping, clipped variant: as chung_ooi_3_restitution.yaml (an
# aluminium-oxide sphere, R = 2.5 mm, hits a rigid plane at 3.9 m/s, damping set for e = 0.5), but
# with normal_tension: clip the total normal force is never allowed below zero, so the contact never
# pulls and the rebound is higher: 0.5503 x 3.9 = 2.1462 m/s (the derived row of
# shared/reference/verification-benchmarks.md).
grit: 1
gravity: [0, 0, 0]
materials:
  al_oxide: {youngs_modulus: 3.8e11, poisson_ratio: 0.23, density: 4000}
  rigid_plane: {rigid: true}
pairs:
  - {materials: [al_oxide, rigid_plane], restitution: 0.5, static_friction: 0.0, rolling_friction: 0.0}
  - {materials: [al_oxide, al_oxide], restitution: 0.5, static_friction: 0.0, rolling_friction: 0.0}
templates:
  ball: {spheres: [[0, 0, 0, 0.0025]]}
contact_model: {name: hertz_mindlin, settings: {normal_tension: clip}}
particles:
  - {template: ball, material: al_oxide, position: [0, 0, 0.0025001], velocity: [0, 0, -3.9], record: true}
walls:
  - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: rigid_plane, record: true}
solver:
  time_step: 2.0e-8   # s: about t_c / 300
  end_time: 1.2e-5    # s
output:
  timeseries_every: 10
expect:
  - {name: clipped rebound for e = 0.5, quantity: particle0_vz, stat: final, value: 2.1462, tolerance: 0.01}
