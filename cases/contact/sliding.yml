# Long sliding contact between particle bodies (issue 4, failure mode "slow progressive
# penetration"): a block 0.1 x 0.02 m slides, frictionless, along a held strip 1.0 x 0.02 m under
# gravity tilted by 30 deg (a = g sin 30 = 4.905 m/s^2 along the strip) for 0.3 s, some 40
# particle spacings. Both surfaces are pinball envelopes (radius dp/2), so the block rides over
# the strip's bumps. A velocity-only constraint lets the gap drift down a little every step; the
# constraint on the predicted end-of-step gap closes whatever penetration is left, so it must
# stay at round-off over the whole slide.
title: long sliding contact, block on a held strip (pinball contact)
dimension: 2
gravity: [4.905, -8.49571]
solver:
  end_time: 0.3
  cfl: 0.3
output:
  snapshot_interval: 0
  probe_interval: 1.0e-3
bodies:
  - name: base
    spacing: 0.005
    h_factor: 1.3
    material: {model: svk, density: 1000, young: 1.0e8, poisson: 0.3}
    geometry:
      - box: {min: [0, -0.02], max: [1.0, 0]}
    regions:
      all: {all: true}
    constraints:
      - {region: all, fixed: true}
  - name: block
    spacing: 0.005
    h_factor: 1.3
    material: {model: svk, density: 1000, young: 1.0e8, poisson: 0.3}
    viscosity: {alpha: 1.0}
    geometry:
      - box: {min: [0.0025, 0.00001], max: [0.1025, 0.02001]}
contact:
  method: lagrange
probes:
  - {name: momentum, type: momentum, body: block}
  - {name: contact, type: contact}
  - {name: tip, type: point, body: block, point: [0.0025, 0.00001], quantity: displacement}
