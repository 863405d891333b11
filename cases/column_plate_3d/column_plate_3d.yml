# A 3D water column collapsing onto a flexible plate in a tank (issue 5's 3D case). The tank is
# 0.4 m long, 0.2 m wide and 0.3 m high; the water column, 0.1 m long over the tank's width and
# 0.15 m high, stands at the left wall. A rubber-like plate (rho 2500, E 0.25 MPa, nu 0.3, neo-
# Hookean), 0.024 m thick, 0.1 m wide and 0.08 m high, stands on the floor across the middle of
# the tank (x = 0.25 .. 0.274, y = 0.05 .. 0.15), clamped in the floor over 3 spacings (the
# floor's wall particles are cut away there): the surge wraps round and over it and bends it.
# No published reference: the case checks the coupling's invariants in 3D (no fluid inside the
# plate, constant fluid mass, the fluid's momentum balance) and reports the top's deflection.
title: water column collapsing onto a flexible plate, 3D
dimension: 3
gravity: [0, 0, -9.81]
solver:
  end_time: 0.4
  cfl: 0.3
output:
  snapshot_interval: 0.02
  probe_interval: 0.001
coupling:
  method: wall
bodies:
  - name: water
    kind: fluid
    spacing: 0.008
    material: {density: 1000, sound_speed: 24.3}     # 20 sqrt(g H)
    geometry:
      - box: {min: [0, 0, 0], max: [0.104, 0.2, 0.152]}
  - name: tank
    kind: wall
    spacing: 0.008
    geometry:
      - box: {min: [-0.024, -0.024, -0.024], max: [0.424, 0.224, 0.3]}
      - box: {min: [0, 0, 0], max: [0.4, 0.2, 0.4]}
        subtract: true
      - box: {min: [0.248, 0.048, -0.1], max: [0.276, 0.152, 0]}
        subtract: true
  - name: plate
    # 3 particles through the thickness, below the 10 at which TLSPH bending is validated
    # (`sphfsi check` warns): the case has no reference and checks the coupling's invariants in
    # 3D; 10 would need 2.4 mm spacing, 37x the plate's particles (not run). The solids' default
    # h (1.3 dp) since 2026-12-22 (h = 1.0 dp before: the top peaked at 0.0147 m at 0.294 s).
    spacing: 0.008
    material: {model: neo_hookean, density: 2500, young: 2.5e5, poisson: 0.3}
    geometry:
      - box: {min: [0.25, 0.054, -0.024], max: [0.274, 0.15, 0.08]}
    regions:
      base: {box: {min: [0, 0, -1], max: [1, 1, 0]}}
    constraints:
      - {region: base, fixed: true}
probes:
  - {name: top, type: point, body: plate, point: [0.262, 0.102, 0.08], quantity: displacement}
  - {name: coupling, type: coupling}
  - {name: mass, type: mass, body: water}
  - {name: momentum, type: momentum, body: water}
