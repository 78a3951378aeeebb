# JKR pull-off (paper Eqs. 12-13): a sphere bonded to a rigid plane is pulled away by a constant
# force of 1.2 x the pull-off force. The contact can pull at most F_po = 3 pi gamma R* (force
# control, R* = R for a plane); the sphere passes through that point on its way out, so the
# largest pull on the plane is F_po = 3 pi x 9 J/m^2 x 0.0095 m = 0.80582 N. No damping (e = 1),
# so only the JKR law acts; gravity is off.
grit: 1
gravity: [0, 0, 0]
materials:
  sand: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  rigid_plane: {rigid: true}
pairs:
  - {materials: [sand, rigid_plane], restitution: 1.0, static_friction: 0.5, rolling_friction: 0.0, surface_energy: 9.0}
  - {materials: [sand, sand], restitution: 1.0, static_friction: 0.5, rolling_friction: 0.0, surface_energy: 9.0}
templates:
  ball: {spheres: [[0, 0, 0, 0.0095]]}
contact_model: {name: hertz_mindlin_jkr}
particles:
  - {template: ball, material: sand, position: [0, 0, 0.009499], external_force: [0, 0, 0.96698], record: true}
walls:
  - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: rigid_plane, record: true}
solver:
  time_step: 1.0e-6   # s
  end_time: 6.0e-3    # s
output:
  timeseries_every: 1
expect:
  # wall_floor_fz: the force the sphere exerts on the plane (N), positive when it pulls it up.
  - {name: pull-off force, quantity: wall_floor_fz, stat: max, value: 0.80582, tolerance: 0.01}
  - {name: sphere has let go, quantity: contacts, stat: final, value: 0, absolute_tolerance: 0}
