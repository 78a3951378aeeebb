# rover_patch.yaml on a 10 degree uphill slope, made by tilting gravity (the usual terramechanics
# trick): g = 9.81 m/s^2 x (-sin 10, 0, -cos 10). The patch's bed is settled under the tilted gravity
# (gravity is part of a bed's identity, so it gets its own file).
grit: 1
include: rover_patch.yaml
gravity: [-1.70348, 0, -9.66096]
bed:
  file: ${bed_dir}/rover_patch_slope10_gemm1311.h5
