# The bending stress one thickness from the clamp of a cantilever under a small tip load
# (cases/README.md elastica, "The clamp"): the elastica deck's strip (H = 0.02 m, 10 particles
# through it, the clamp's particle column on x = 0, the load P on the column x = a = 0.2 m), with
# P a^2 / D = 0.01 (small deflection), raised by a half cosine over 0.8 s and held. At the section
# x = H = 0.02 m beam theory gives the moment M = P (a - H) and sigma_xx = -M y / I (plane strain
# carries M = integral of sigma_xx y dy as well), I = H^3 / 12; the stress probes s0 .. s9 sit on
# the section's particles, one per row (y = -0.009 .. 0.009). tests/cases/check_clamp_stress.py
# fits sigma_xx(y) over the rows and compares its moment with M.
title: cantilever under a small tip load, the bending stress near the clamp
dimension: 2
solver:
  end_time: 1.4
  cfl: 0.3
output:
  snapshot_interval: 0
  probe_interval: 0.0005
bodies:
  - name: beam
    spacing: 0.002
    material: {model: svk, density: 1000, young: 2.0e6, poisson: 0.3}
    geometry:
      - box: {min: [-0.051, -0.01], max: [0.201, 0.01]}
    regions:
      clamp: {box: {min: [-1, -1], max: [0, 1]}}
      tip: {box: {min: [0.1995, -1], max: [0.2005, 1]}}
    constraints:
      - {region: clamp, fixed: true}
    loads:
      - {type: force, region: tip, value: [0, -0.36630037],
         ramp: "step(0.8 - t) * (0.5 - 0.5 * cos(pi * t / 0.8)) + step(t - 0.8)"}
probes:
  - {name: tip, type: point, body: beam, point: [0.2, 0], quantity: displacement}
  - {name: s0, type: stress, body: beam, point: [0.02, -0.009]}
  - {name: s1, type: stress, body: beam, point: [0.02, -0.007]}
  - {name: s2, type: stress, body: beam, point: [0.02, -0.005]}
  - {name: s3, type: stress, body: beam, point: [0.02, -0.003]}
  - {name: s4, type: stress, body: beam, point: [0.02, -0.001]}
  - {name: s5, type: stress, body: beam, point: [0.02, 0.001]}
  - {name: s6, type: stress, body: beam, point: [0.02, 0.003]}
  - {name: s7, type: stress, body: beam, point: [0.02, 0.005]}
  - {name: s8, type: stress, body: beam, point: [0.02, 0.007]}
  - {name: s9, type: stress, body: beam, point: [0.02, 0.009]}
