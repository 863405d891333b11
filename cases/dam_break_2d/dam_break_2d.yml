# 2D dam break (Martin & Moyce 1952, n^2 = 2; Koshizuka & Oka 1996): a water column a = 1 m
# wide and 2a high at the left wall of a 4a x 3a tank collapses. Surge front Z = z/a against
# T = n t sqrt(g/a) (data: reference/*.csv, cases/README.md dam_break_2d). Front from the fluid's largest x plus dp/2.
title: 2D dam break, surge front
dimension: 2
gravity: [0, -9.81]
solver:
  end_time: 0.75               # T = 3.36
output:
  snapshot_interval: 0.05
  probe_interval: 0.002
bodies:
  - name: water
    kind: fluid
    spacing: 0.025             # a / 40
    material: {density: 1000, sound_speed: 44.3}     # 10 sqrt(g 2a)
    geometry:
      - box: {min: [0, 0], max: [1.0, 2.0]}
  - name: tank
    kind: wall
    spacing: 0.025
    geometry:
      - box: {min: [-0.075, -0.075], max: [4.075, 3.0]}
      - box: {min: [0, 0], max: [4.0, 3.5]}
        subtract: true
probes:
  - {name: front, type: front, body: water}
  - {name: mass, type: mass, body: water}
  - {name: energy, type: energy, body: water}
