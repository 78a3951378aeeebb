# The ten EDEM GEMM sand materials of the paper (Table 2), as cleaned in
# shared/reference/gemm-materials.md. Include this file and use gemm<CODE> for the particles and
# gemm<CODE>_geometry for the wheel and the bin walls (the paper's particle-geometry columns).
# Common to all: nu = 0.25, rho = 3300 kg/m^3, G = 10 MPa, so E = 2 G (1 + nu) = 2.5e7 Pa. The paper
# gives no elastic constants for the geometry; it gets the particles' (AddGemm in src/granular does
# the same, and tests/unit/scene checks that this file equals that table).
# Materials with gamma > 0 (1507, 1615, 1501, 1308, 1105) need contact_model hertz_mindlin_jkr
# (or name: auto, which picks it when a pair has gamma > 0).
grit: 1
materials:
  gemm1507: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1507_geometry: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1301: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1301_geometry: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1311: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1311_geometry: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1615: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1615_geometry: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1706: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1706_geometry: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1111: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1111_geometry: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1501: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1501_geometry: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1308: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1308_geometry: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1105: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1105_geometry: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1636: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
  gemm1636_geometry: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 3300}
pairs:
  - {materials: [gemm1507, gemm1507], restitution: 0.35, static_friction: 0.92, rolling_friction: 0, surface_energy: 4.5}
  - {materials: [gemm1507, gemm1507_geometry], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15, surface_energy: 4.5}
  - {materials: [gemm1301, gemm1301], restitution: 0.15, static_friction: 0.68, rolling_friction: 0, surface_energy: 0}
  - {materials: [gemm1301, gemm1301_geometry], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15, surface_energy: 0}
  - {materials: [gemm1311, gemm1311], restitution: 0.55, static_friction: 0.68, rolling_friction: 0, surface_energy: 0}
  - {materials: [gemm1311, gemm1311_geometry], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15, surface_energy: 0}
  - {materials: [gemm1615, gemm1615], restitution: 0.55, static_friction: 1.04, rolling_friction: 0, surface_energy: 18}
  - {materials: [gemm1615, gemm1615_geometry], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15, surface_energy: 18}
  - {materials: [gemm1706, gemm1706], restitution: 0.35, static_friction: 1.16, rolling_friction: 0, surface_energy: 0}
  - {materials: [gemm1706, gemm1706_geometry], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15, surface_energy: 0}
  - {materials: [gemm1111, gemm1111], restitution: 0.55, static_friction: 0.44, rolling_friction: 0, surface_energy: 0}
  - {materials: [gemm1111, gemm1111_geometry], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15, surface_energy: 0}
  - {materials: [gemm1501, gemm1501], restitution: 0.35, static_friction: 0.92, rolling_friction: 0, surface_energy: 18}
  - {materials: [gemm1501, gemm1501_geometry], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15, surface_energy: 18}
  - {materials: [gemm1308, gemm1308], restitution: 0.35, static_friction: 0.68, rolling_friction: 0, surface_energy: 9}
  - {materials: [gemm1308, gemm1308_geometry], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15, surface_energy: 9}
  - {materials: [gemm1105, gemm1105], restitution: 0.15, static_friction: 0.44, rolling_friction: 0, surface_energy: 18}
  - {materials: [gemm1105, gemm1105_geometry], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15, surface_energy: 18}
  - {materials: [gemm1636, gemm1636], restitution: 0.75, static_friction: 1.04, rolling_friction: 0.05, surface_energy: 0}
  - {materials: [gemm1636, gemm1636_geometry], restitution: 0.5, static_friction: 0.45, rolling_friction: 0.15, surface_energy: 0}
