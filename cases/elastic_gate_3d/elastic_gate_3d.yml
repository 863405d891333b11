# The elastic gate of cases/elastic_gate (Antoci, Gallati & Sibilla 2007) across a 3D tank: the
# 2D deck's section (y up) extruded 0.02 m along z, with tank walls on both sides, at the 2D
# ctest's reduced spacings (fluid 2.5 mm, 8 particles across the width; the gate at the deck's
# 1.25 mm, 4 particles through its thickness). The gate
# spans the tank's width (its side faces against the side walls, which it does not touch as a
# body: no contact between them). No published 3D reference: the ctest compares the two coupling
# methods (label verification), and the 2D deck's references apply only loosely (the side walls'
# no-slip friction and the finite width).
title: dam break through an elastic gate across a 3D tank
dimension: 3
gravity: [0, -9.81, 0]
solver:
  end_time: 0.15               # past the free end's peak (0.11 s in the 2D ctest)
  cfl: 0.3
output:
  snapshot_interval: 0.01
  probe_interval: 0.0005
coupling:
  method: wall
  substeps: 0                  # automatic
bodies:
  - name: water
    kind: fluid
    spacing: 0.0025
    material: {density: 1000, sound_speed: 23.4}
    geometry:
      - box: {min: [0, 0, 0], max: [0.1, 0.14, 0.02]}
  - name: tank
    kind: wall
    spacing: 0.0025
    geometry:
      - box: {min: [-0.0075, -0.0075, -0.0075], max: [0.5075, 0.2, 0.0275]}
      - box: {min: [0, 0, 0], max: [0.5, 0.3, 0.02]}
        subtract: true
  - name: gate
    # as the 2D deck: 4 particles through the thickness, h = 1.0 dp (cases/elastic_gate)
    spacing: 0.00125
    h_factor: 1.0
    material: {model: neo_hookean, density: 1100, young: 12.0e6, poisson: 0.4}
    geometry:
      - box: {min: [0.1, 0, 0], max: [0.105, 0.15, 0.02]}
    regions:
      clamp: {box: {min: [0, 0.079, -1], max: [1, 1, 1]}}
    constraints:
      - {region: clamp, fixed: true}
probes:
  - {name: tip, type: point, body: gate, point: [0.1025, 0, 0.01], quantity: displacement}
  - {name: coupling, type: coupling}
  - {name: gate_energy, type: energy, body: gate}
  - {name: mass, type: mass, body: water}
