# Benchmark: 3D steel cantilever 1.0 x 0.1 x 0.1 m on a cubic lattice of 150 x 15 x 15 =
# 33,750 particles, clamped at x < 0.02 m, initial v_z = 5 (x/L)^2 m/s, 1000 fixed steps.
# h = 1.05 dp gives 32 neighbours per particle (LAMMPS-SMD's anchor run: 29).
title: TLSPH beam benchmark
dimension: 3
solver:
  dt: 2.0e-7
  end_time: 2.0e-4             # 1000 steps
output:
  snapshot_interval: 0
  probe_interval: 2.0e-5
bodies:
  - name: beam
    spacing: 0.0066666666666667
    h_factor: 1.05
    material: {model: svk, density: 7800, young: 2.0e11, poisson: 0.3}
    geometry:
      - box: {min: [0, 0, 0], max: [1.0, 0.1, 0.1]}
    regions:
      clamp: {box: {min: [-1, -1, -1], max: [0.02, 1, 1]}}
    constraints:
      - {region: clamp, fixed: true}
    initial:
      velocity: ["0", "0", "5 * (x / 1.0)^2"]
probes:
  - {name: tip, type: point, body: beam, point: [1.0, 0.05, 0.05], quantity: displacement}
