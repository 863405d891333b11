# Fragments of a fractured body collide (issue 4): the notched strip of cases/notched_strip
# starts with its halves flying apart at 10 m/s (strain v/c ~ 0.6 %, doubled at the notch, beyond
# the 1 % critical stretch), tears at the notch, the fragments bounce off two
# rigid walls 5 mm beyond the strip's ends and meet again at the notch. Only
# self-contact (pinballs of one body that share no intact bond, refreshed as bonds break) keeps
# the fragments from passing through each other: with it the closest two particles ever come is
# 0.987 dp, with --set contact.self_contact=false 0.003 dp.
title: fragments of a fractured strip collide (pinball self-contact)
dimension: 2
solver:
  end_time: 2.5e-3
output:
  snapshot_interval: 1.0e-4
  probe_interval: 1.0e-5
bodies:
  - name: strip
    spacing: 0.002
    material: {model: svk, density: 1200, young: 3.0e9, poisson: 0.35}
    viscosity: {alpha: 2.0, beta: 0.0}   # damps the release wave at the crack tip (0.5 fragments the strip)
    fracture: {critical_stretch: 0.01}
    geometry:
      - box: {min: [0, 0], max: [0.2, 0.04]}
      - box: {min: [0.0985, 0.0295], max: [0.1015, 0.05]}
        subtract: true
    initial:
      velocity: ["10 * (2 * step(x - 0.1) - 1)", "0"]   # halves fly apart at 10 m/s
contact:
  method: lagrange
  planes:
    - {point: [-0.005, 0], normal: [1, 0]}
    - {point: [0.205, 0], normal: [-1, 0]}
probes:
  - {name: bonds, type: bonds, body: strip}
  - {name: contact, type: contact}
  - {name: momentum, type: momentum, body: strip}
  - {name: energy, type: energy, body: strip}
