# Turek & Hron's CSM3 (cases/README.md csm3; reference in reference/): an elastic flag hanging
# off a rigid cylinder under gravity, released from rest, swings in large deflection (its tip
# falls 0.13 m, 0.37 of its length). Plane strain, St. Venant-Kirchhoff. The cylinder (radius
# 0.05 m at (0.2, 0.2)) is the same body's particles, held fixed: the flag's root follows the
# cylinder's arc as in the benchmark. Point A, the midpoint of the free end, starts at (0.6, 0.2);
# tests/cases/check_csm3.py compares its displacement with FeatFlow's finite elements.
title: Turek-Hron CSM3, an elastic flag on a cylinder under gravity
dimension: 2
gravity: [0, -2.0]
solver:
  end_time: 2.0                # 2.2 periods (the reference: 0.915 s)
  cfl: 0.3
output:
  snapshot_interval: 0.05
  probe_interval: 0.001
bodies:
  - name: flag
    # The defaults of solids (h = 1.3 dp, quadratic gradient weights, hourglass 0.05).
    spacing: 0.002             # 10 particles through the flag's 0.02 m
    material: {model: svk, density: 1000, young: 1.4e6, poisson: 0.4}
    geometry:
      - disc: {center: [0.2, 0.2], radius: 0.05}
      - box: {min: [0.2, 0.19], max: [0.6, 0.21]}
    regions:
      cylinder: {disc: {center: [0.2, 0.2], radius: 0.0500001}}
    constraints:
      - {region: cylinder, fixed: true}
probes:
  - {name: tip, type: point, body: flag, point: [0.6, 0.2], quantity: displacement}
  - {name: energy, type: energy, body: flag}
