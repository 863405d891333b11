# SPHERIC Test 2 (Kleefsman et al. 2005; cases/README.md spheric_test2): 3D dam break against a box.
# PySPH's mirrored geometry (pysph/examples/_db_geometry.py, DamBreak3DGeometry), z up:
# closed tank 3.22 (x) x 1.0 (y, centred on y = 0) x 1.0 (z) m; water column 1.228 x 1.0 x 0.55 m
# against the wall x = 0; box obstacle 0.16 x 0.4 x 0.161 m on the floor, centred on x = 2.5,
# y = 0, so its upstream face is the plane x = 2.42. Pressure sensors on that face at y = 0:
# P1 z = 0.021, P3 z = 0.101 m. The sensor points sit dp/2 upstream of the face, on the first
# fluid layer (the fluid next to a wall keeps about dp/2 off the wall surface; the probe is a
# Shepard kernel sum over fluid particles, cases/README.md). Experiment (T = t sqrt(g/H),
# P = p/(rho g H), H = 0.55): P1 peak 2.022 at T = 1.711, P3 peak 1.217 at T = 1.934.
# One wall body: the tank walls (outer box minus the inside, 3 layers for h = 1.3 dp) and the box
# (an add entry after the subtract: ordered CSG, docs/deck.md).
# Resolution dp = 0.025 m (H/dp = 22; the lattice puts the box's particle face at x = 2.425, its
# first particle layer being x = 2.4375, so the sensors are at x = 2.4125). With another dp, move
# the wall's outer box (3 dp) and the sensor points (first box layer - dp).
title: SPHERIC Test 2, 3D dam break against a box
dimension: 3
gravity: [0, 0, -9.81]
solver:
  end_time: 4.2                # T = 17.7, the end of the experimental record
output:
  snapshot_interval: 0.35
  probe_interval: 0.001
bodies:
  - name: water
    kind: fluid
    spacing: 0.025
    h_factor: 1.3
    material: {density: 1000, sound_speed: 32.85}    # 10 sqrt(2 g H), as PySPH
    artificial_viscosity: 0.02
    delta_sph: 0.1
    geometry:
      - box: {min: [0, -0.5, 0], max: [1.228, 0.5, 0.55]}
  - name: tank
    kind: wall
    spacing: 0.025
    geometry:
      - box: {min: [-0.075, -0.575, -0.075], max: [3.295, 0.575, 1.075]}
      - box: {min: [0, -0.5, 0], max: [3.22, 0.5, 1.0]}
        subtract: true
      - box: {min: [2.42, -0.2, 0], max: [2.58, 0.2, 0.161]}
probes:
  - {name: p1, type: pressure, body: water, point: [2.4125, 0, 0.021]}
  - {name: p3, type: pressure, body: water, point: [2.4125, 0, 0.101]}
  - {name: front, type: front, body: water}
  - {name: mass, type: mass, body: water}
  - {name: energy, type: energy, body: water}
