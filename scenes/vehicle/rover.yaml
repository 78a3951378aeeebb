# The rover of the vehicle scenes: a 20 kg chassis on four sprung uprights (vertical sliders,
# 2000 N/m), each carrying a 0.2 m wheel (meshes/rover_wheel.obj, 1.5 kg) on a driven axle. Axles at
# x = +0.25 m (front) and -0.15 m (rear) of the chassis' centre of mass, track 0.5 m. The wheels touch
# the rigid ground through Bullet (cylinder shapes) and the soil through their meshes. Included by
# the scenes beside it, which give the ground, the soil patch, the drivers and the solver; they set
# variables.x0 and variables.z0 (the chassis' start) and variables.wheel_speed (rad/s), and may swap
# the wheel (variables below; rover_patch.yaml uses the grousered one).
grit: 1
variables:
  wheel_mesh: ../../meshes/rover_wheel.obj   # what the soil touches
  wheel_shape_radius: 0.1                    # m: Bullet cylinder that touches the rigid ground
  wheel_half_width: 0.04                     # m
  wheel_radius: 0.1                          # m: radius of the slip (v = omega r (1 - slip)) and sinkage
bodies:
  - {name: chassis, mass: 20, inertia: [0.3, 1.0, 1.2], position: ["${x0}", 0, "${z0}"]}
  - {name: upright_fl, mass: 0.3, inertia: [1.0e-3, 1.0e-3, 1.0e-3], position: ["${x_front}", 0.25, "${z0}"]}
  - {name: upright_fr, mass: 0.3, inertia: [1.0e-3, 1.0e-3, 1.0e-3], position: ["${x_front}", -0.25, "${z0}"]}
  - {name: upright_rl, mass: 0.3, inertia: [1.0e-3, 1.0e-3, 1.0e-3], position: ["${x_rear}", 0.25, "${z0}"]}
  - {name: upright_rr, mass: 0.3, inertia: [1.0e-3, 1.0e-3, 1.0e-3], position: ["${x_rear}", -0.25, "${z0}"]}
  - {name: wheel_fl, mesh: "${wheel_mesh}", mass: 1.5, position: ["${x_front}", 0.25, "${z0}"], soil_material: "${wheel_material}", wheel_radius: "${wheel_radius}", shape: {type: cylinder, radius: "${wheel_shape_radius}", half_width: "${wheel_half_width}", friction: 0.8}}
  - {name: wheel_fr, mesh: "${wheel_mesh}", mass: 1.5, position: ["${x_front}", -0.25, "${z0}"], soil_material: "${wheel_material}", wheel_radius: "${wheel_radius}", shape: {type: cylinder, radius: "${wheel_shape_radius}", half_width: "${wheel_half_width}", friction: 0.8}}
  - {name: wheel_rl, mesh: "${wheel_mesh}", mass: 1.5, position: ["${x_rear}", 0.25, "${z0}"], soil_material: "${wheel_material}", wheel_radius: "${wheel_radius}", shape: {type: cylinder, radius: "${wheel_shape_radius}", half_width: "${wheel_half_width}", friction: 0.8}}
  - {name: wheel_rr, mesh: "${wheel_mesh}", mass: 1.5, position: ["${x_rear}", -0.25, "${z0}"], soil_material: "${wheel_material}", wheel_radius: "${wheel_radius}", shape: {type: cylinder, radius: "${wheel_shape_radius}", half_width: "${wheel_half_width}", friction: 0.8}}
joints:
  - {name: susp_fl, type: prismatic, a: chassis, b: upright_fl, anchor: ["${x_front}", 0.25, "${z0}"], axis: [0, 0, 1], stiffness: 2000, damping: 100}
  - {name: susp_fr, type: prismatic, a: chassis, b: upright_fr, anchor: ["${x_front}", -0.25, "${z0}"], axis: [0, 0, 1], stiffness: 2000, damping: 100}
  - {name: susp_rl, type: prismatic, a: chassis, b: upright_rl, anchor: ["${x_rear}", 0.25, "${z0}"], axis: [0, 0, 1], stiffness: 2000, damping: 100}
  - {name: susp_rr, type: prismatic, a: chassis, b: upright_rr, anchor: ["${x_rear}", -0.25, "${z0}"], axis: [0, 0, 1], stiffness: 2000, damping: 100}
  - {name: axle_fl, type: revolute, a: upright_fl, b: wheel_fl, anchor: ["${x_front}", 0.25, "${z0}"], axis: [0, 1, 0], driver: {name: constant_speed, settings: {speed: "${wheel_speed}", max_torque: 50, ramp_time: 0.3}}}
  - {name: axle_fr, type: revolute, a: upright_fr, b: wheel_fr, anchor: ["${x_front}", -0.25, "${z0}"], axis: [0, 1, 0], driver: {name: constant_speed, settings: {speed: "${wheel_speed}", max_torque: 50, ramp_time: 0.3}}}
  - {name: axle_rl, type: revolute, a: upright_rl, b: wheel_rl, anchor: ["${x_rear}", 0.25, "${z0}"], axis: [0, 1, 0], driver: {name: constant_speed, settings: {speed: "${wheel_speed}", max_torque: 50, ramp_time: 0.3}}}
  - {name: axle_rr, type: revolute, a: upright_rr, b: wheel_rr, anchor: ["${x_rear}", -0.25, "${z0}"], axis: [0, 1, 0], driver: {name: constant_speed, settings: {speed: "${wheel_speed}", max_torque: 50, ramp_time: 0.3}}}
