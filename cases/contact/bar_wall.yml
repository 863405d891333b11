# Elastic strip on a rigid wall (1D wave theory): a steel strip L = 0.5 m long, H = 0.05 m thick
# (plane strain, free lateral edges: strip wave speed c = sqrt(E' / rho), E' = E / (1 - nu^2),
# 5308.2 m/s) moves at v0 = 1 m/s onto a rigid plane 10 um ahead of its end face. 1D theory:
# contact lasts exactly 2L/c = 1.8839e-4 s with the force rho c v0 H, then the strip leaves at -v0,
# unstressed. Contact by pinballs (radius dp/2, so the contact surface is the strip's end face)
# with Lagrange multipliers; --set contact.method=penalty for the comparison.
title: elastic strip on a rigid wall (pinball contact)
dimension: 2
solver:
  end_time: 4.0e-4
  cfl: 0.3
output:
  snapshot_interval: 0
  probe_interval: 5.0e-7
bodies:
  - name: strip
    spacing: 0.005
    h_factor: 1.3
    material: {model: svk, density: 7800, young: 2.0e11, poisson: 0.3}
    geometry:
      - box: {min: [0, 0], max: [0.5, 0.05]}
    initial:
      velocity: ["1.0", "0"]
contact:
  method: lagrange
  planes:
    - {point: [0.50001, 0], normal: [-1, 0]}
probes:
  - {name: contact, type: contact}
  - {name: momentum, type: momentum, body: strip}
  - {name: energy, type: energy, body: strip}
