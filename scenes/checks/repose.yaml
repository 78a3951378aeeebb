# Material check: angle of repose by a collapsing column, and bulk density. A bin 25 cm long,
# 15 cm wide of GEMM sand (the paper's two-sphere clumps) is built by the bed factory (its report
# gives the bulk density); in the run its +x side is taken away and the sand slumps onto the floor
# (the bin's floor plane continues beyond it). tools/angle_of_repose.py fits the slope of the
# settled heap. The paper chose its ten materials for 1500-2000 kg/m^3 and about 34 degrees
# (Glover, 1997). tools/material_checks runs it for all ten.
grit: 1
include: ../materials/gemm.yaml
variables:
  material: "1311"
  # The column's size (tools/material_checks --size 2 doubles every one; each size has its own bed).
  length: "0.25"            # m along x
  half_width: "0.075"       # m
  layers: "3"
  fill_height: "0.5"        # m of loose lattice per layer
  top: "0.6"                # m: the bin's wall height
  end_time: "2.5"           # s
  size_tag: ""              # part of the bed file name: "" or "_x2"
templates:
  gemm_pair: {chain: {count: 2, radius: 0.0095, overlap: 0.3747}}
distributions:
  gemm_sizes: {type: normal, sigma: 0.1, min: 0.7, max: 1.3}
contact_model: {name: auto}
bed:
  file: ../beds/repose${size_tag}_gemm${material}.h5
  box: {lo: [0.0, "-${half_width}", 0.0], hi: ["${length}", "${half_width}", "${top}"]}
  wall_material: gemm${material}_geometry
  template: gemm_pair
  distribution: gemm_sizes
  material: gemm${material}
  layers: "${layers}"
  fill_height: "${fill_height}"
  block_settle_time: 0.4
  max_settle_time: 1.0
  kinetic_energy: 0.005
bin_release: {side: x_hi, time: 0.0}
solver:
  rayleigh_fraction: 0.2
  end_time: "${end_time}"
output:
  timeseries_every: 200
  snapshot_every: 5000
