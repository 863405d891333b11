# Two identical steel strips (1D wave theory), plane strain, L = 0.25 m, H = 0.025 m: the
# striker moves at v0 = 1 m/s onto the target at rest, 10 um apart. 1D theory: contact lasts
# 2L/c (c = sqrt(E' / rho) = 5308.2 m/s: 9.4197e-5 s) with interface stress rho c v0 / 2, then
# the velocities are exchanged: the striker stops, the target leaves at v0. Momentum is exchanged
# by equal and opposite impulses: the total is conserved to round-off.
title: two identical strips, one at rest (pinball contact)
dimension: 2
solver:
  end_time: 2.0e-4
  cfl: 0.3
output:
  snapshot_interval: 0
  probe_interval: 5.0e-7
bodies:
  - name: striker
    spacing: 0.0025
    h_factor: 1.3
    material: {model: svk, density: 7800, young: 2.0e11, poisson: 0.3}
    geometry:
      - box: {min: [0, 0], max: [0.25, 0.025]}
    initial:
      velocity: ["1.0", "0"]
  - name: target
    spacing: 0.0025
    h_factor: 1.3
    material: {model: svk, density: 7800, young: 2.0e11, poisson: 0.3}
    geometry:
      - box: {min: [0.25001, 0], max: [0.50001, 0.025]}
contact:
  method: lagrange
probes:
  - {name: contact, type: contact}
  - {name: striker, type: momentum, body: striker}
  - {name: target, type: momentum, body: target}
  - {name: energy_striker, type: energy, body: striker}
  - {name: energy_target, type: energy, body: target}
