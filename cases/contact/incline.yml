# A block on an incline with Coulomb friction (issue 4): the rigid plane y = 0 is the incline and
# gravity is tilted by theta = 30 deg, g = 9.81 (sin theta, -cos theta). With mu = 0.3 the block
# slides with a = g (sin theta - mu cos theta) = 2.3564 m/s^2; with tan theta < mu it sticks
# (--set contact.friction=0.7: tan 30 deg = 0.577). The block is elastic (E = 1e8 Pa), 0.1 x 0.02 m,
# resting on the plane (pinball radius dp/2: bottom layer at y = dp/2 touches it).
title: block on an incline with friction (pinball contact, Coulomb)
dimension: 2
gravity: [4.905, -8.49571]
solver:
  end_time: 0.2
  cfl: 0.3
output:
  snapshot_interval: 0
  probe_interval: 1.0e-3
bodies:
  - name: block
    spacing: 0.005
    h_factor: 1.3
    material: {model: svk, density: 1000, young: 1.0e8, poisson: 0.3}
    viscosity: {alpha: 1.0}
    geometry:
      - box: {min: [0, 0], max: [0.1, 0.02]}
contact:
  method: lagrange
  friction: 0.3
  planes:
    - {point: [0, 0], normal: [0, 1]}
probes:
  - {name: momentum, type: momentum, body: block}
  - {name: contact, type: contact}
