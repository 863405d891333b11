# A cantilever under a dead tip load in large deflection: the elastica (cases/README.md elastica).
# Plane strain, thickness H = 0.02 m (y = -0.01 .. 0.01), 10 particles through it; the particles
# at x <= 0 are held, with a particle column on x = 0 (the clamp line) and 0.05 m behind it; the
# load P acts on the particle column at x = a = 0.2 m (the free span; the plate ends half a
# spacing beyond it). P is raised by a half cosine over 0.8 s (about three small-deflection
# periods of 0.26 s) and held; the beam vibrates a little about its static shape.
#   D = E H^3 / (12 (1 - nu^2)) = 1.4652015 N m (per unit width), alpha = P a^2 / D = 2:
#   P = 73.260073 N/m; the elastica (tools/elastica.py, the elliptic-integral solution) puts the
#   loaded point 0.49346 a below the clamp line and 0.16064 a closer to it.
# Shear adds about 0.9 % at a / H = 10 in small deflection (Timoshenko); the elastica has none.
title: cantilever under a dead tip load, the elastica (alpha = 2)
dimension: 2
solver:
  end_time: 1.4
  cfl: 0.3
output:
  snapshot_interval: 0.05
  probe_interval: 0.0005
bodies:
  - name: beam
    # The defaults of solids (h = 1.3 dp, quadratic gradient weights, hourglass 0.05).
    spacing: 0.002
    material: {model: svk, density: 1000, young: 2.0e6, poisson: 0.3}
    geometry:
      - box: {min: [-0.051, -0.01], max: [0.201, 0.01]}
    regions:
      clamp: {box: {min: [-1, -1], max: [0, 1]}}     # the column on x = 0 and behind it
      tip: {box: {min: [0.1995, -1], max: [0.2005, 1]}}  # the loaded column, x = a
    constraints:
      - {region: clamp, fixed: true}
    loads:
      - {type: force, region: tip, value: [0, -73.260073],
         ramp: "step(0.8 - t) * (0.5 - 0.5 * cos(pi * t / 0.8)) + step(t - 0.8)"}
probes:
  - {name: tip, type: point, body: beam, point: [0.2, 0], quantity: displacement}
  - {name: energy, type: energy, body: beam}
