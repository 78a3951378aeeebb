# A four-wheel rover (scenes/vehicle/rover.yaml) drives at constant wheel speed from rigid ground
# across a 1.2 m patch of GEMM sand set in a pit (meshes/ground_pit.obj: the pit spans x = 0 ... 1.2 m,
# y = -0.4 ... 0.4 m, 0.12 m deep) and out onto the ground again. On the ground the wheels roll on
# Bullet contacts; over the patch only the soil carries them (the pit's floor is below the soil).
# The wheels are grousered (meshes/rover_wheel_grousered.obj: rim r = 0.1 m, 12 lugs 15 mm high,
# 0.12 m wide); with the smooth 0.08 m wheels of rover.yaml the rover bogs down on this soil (slip
# about 0.8). Slip and sinkage use the lug tips' radius, 0.115 m.
#   grit run scenes/vehicle/rover_patch.yaml -o out/rover && tools/plot_vehicle.py out/rover/result.h5
# The slope variant is rover_patch_slope.yaml. About 3.5 minutes on 2 cores (plus 1 for the bed).
grit: 1
include: [../materials/gemm.yaml, rover.yaml]
variables:
  bed_dir: ../beds
  x0: -0.6                  # m: chassis start (front wheels at -0.35, rear at -0.75)
  x_front: -0.35
  x_rear: -0.75
  z0: 0.1175                # m: wheel centres 2.5 mm above the ground (lug tips at 0.115 m)
  wheel_mesh: ../../meshes/rover_wheel_grousered.obj
  wheel_shape_radius: 0.115 # m: the lug tips roll on the rigid ground
  wheel_half_width: 0.06
  wheel_radius: 0.115       # m: slip and sinkage from the lug tips (no slip on rigid ground)
  wheel_speed: 3.0          # rad/s: 0.3 m/s without slip
  wheel_material: gemm1311_geometry
templates:
  grain: {spheres: [[0, 0, 0, 0.010]]}
distributions:
  sand: {type: normal, sigma: 0.05, min: 0.9, max: 1.1}
contact_model: {name: hertz_mindlin}
ground: {mesh: ../../meshes/ground_pit.obj, friction: 0.8}
bed:
  file: ${bed_dir}/rover_patch_gemm1311.h5
  box: {lo: [0.0, -0.4, -0.12], hi: [1.2, 0.4, 0.3]}
  wall_material: gemm1311_geometry
  template: grain
  distribution: sand
  material: gemm1311
  fill_height: 0.24         # m of loose lattice: about 0.11 m settled, level with the ground
  max_settle_time: 0.5
  kinetic_energy: 0.02
solver:
  rayleigh_fraction: 0.2
  end_time: 8.0
output:
  timeseries_every: 20
  snapshot_every: 5000
  checkpoint_every: 20000
