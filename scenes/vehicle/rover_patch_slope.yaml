# rover_patch.yaml on a 5 degree uphill slope, made by tilting gravity (the usual terramechanics
# trick): g = 9.81 m/s^2 x (-sin 5, 0, -cos 5). The patch's bed is settled under the tilted gravity
# (gravity is part of a bed's identity, so it gets its own file). The rover climbs the patch at
# about 25 % slip and gets out; at 10 degrees (gravity [-1.70348, 0, -9.66096]) it reaches the far
# end but its rear axle, sunk 5 cm, cannot climb the pit's edge.
grit: 1
include: rover_patch.yaml
gravity: [-0.85499, 0, -9.77267]
bed:
  file: ${bed_dir}/rover_patch_slope5_gemm1311.h5
