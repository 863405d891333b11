# Hydrostatic water column in a 3D tank: 0.5 x 0.5 m base, H = 0.5 m deep, three layers of
# fixed wall particles. Same checks as the 2D tank: bottom pressure against the column's weight,
# mass constant, no particle through a wall.
title: hydrostatic tank 3D
dimension: 3
gravity: [0, -9.81, 0]
solver:
  end_time: 1.0
output:
  snapshot_interval: 0.25
  probe_interval: 0.005
bodies:
  - name: water
    kind: fluid
    spacing: 0.025
    material: {density: 1000, sound_speed: 22.1}     # 10 sqrt(g H)
    geometry:
      - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}
  - name: tank
    kind: wall
    spacing: 0.025
    geometry:
      - box: {min: [-0.075, -0.075, -0.075], max: [0.575, 0.6, 0.575]}
      - box: {min: [0, 0, 0], max: [0.5, 0.7, 0.5]}
        subtract: true
probes:
  - {name: bottom, type: pressure, body: water, point: [0.25, 0.025, 0.25]}
  - {name: mass, type: mass, body: water}
  - {name: energy, type: energy, body: water}
