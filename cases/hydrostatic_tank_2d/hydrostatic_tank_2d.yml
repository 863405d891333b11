# Hydrostatic water column in a 2D tank (issue 3): 1.0 m wide, H = 1.0 m deep, three layers of
# fixed wall particles (Adami, Hu & Adams 2012). Started from the hydrostatic density profile; after
# settling the bottom pressure must be rho g H within 2%, no particle crosses a wall, and the
# mass stays constant.
title: hydrostatic tank 2D
dimension: 2
gravity: [0, -9.81]
solver:
  end_time: 2.0
output:
  snapshot_interval: 0.2
  probe_interval: 0.005
bodies:
  - name: water
    kind: fluid
    spacing: 0.02
    material: {density: 1000, sound_speed: 31.3}     # 10 sqrt(g H)
    geometry:
      - box: {min: [0, 0], max: [1.0, 1.0]}
  - name: tank
    kind: wall
    spacing: 0.02
    geometry:
      - box: {min: [-0.06, -0.06], max: [1.06, 1.2]}
      - box: {min: [0, 0], max: [1.0, 1.3]}
        subtract: true
probes:
  - {name: bottom, type: pressure, body: water, point: [0.5, 0.02]}
  - {name: mid, type: pressure, body: water, point: [0.5, 0.5]}
  - {name: mass, type: mass, body: water}
  - {name: energy, type: energy, body: water}
