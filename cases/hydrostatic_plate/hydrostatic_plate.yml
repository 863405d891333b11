# Hydrostatic water column on an elastic plate (cases/README.md; Fourey et al. 2017, O'Connor &
# Rogers 2021, the SPHinXsys/TrixiParticles case). Plane strain. Water 1.0 m wide x 2.0 m deep
# stands on an aluminium plate of span L = 1.0 m (x = 0 .. 1) and thickness t = 0.05 m
# (y = -0.05 .. 0), clamped at both ends: the plate runs on 8 spacings beyond each end, where its
# particles are held fixed under the tank's side walls; its lattice puts a particle column on
# each clamp line x = 0 and x = L (the box starts dp/2 short of a whole number of spacings), so
# the free span is L. The plate is the tank's floor and enters
# the fluid as moving wall particles (coupling method wall); the water starts from its
# hydrostatic density, so the plate is loaded from t = 0 and oscillates about its static
# deflection, which the mean of the mid-span displacement over the second half of the run, per
# mean fluid load and times the static load, estimates (tests/cases/check_coupled.py).
# Static solution (clamped-clamped strip, cylindrical bending, self-weight included):
#   w = q L^4 / (384 D),  q = g (rho_f H + rho_s t) = 20944.35 Pa,
#   D = E t^3 / (12 (1 - nu^2)) = 795030.5 N m  ->  w = 6.8604e-5 m  (nu = 0.34).
title: hydrostatic water column on an elastic plate
dimension: 2
gravity: [0, -9.81]
solver:
  end_time: 0.25               # about 20 minutes on one core (16 layers: 1000 plate substeps per fluid step)
  cfl: 0.3
output:
  snapshot_interval: 0.05
  probe_interval: 0.0005
coupling:
  method: wall
  substeps: 0                  # automatic: ceil(dt_fluid / dt_solid)
bodies:
  - name: water
    kind: fluid
    spacing: 0.02
    material: {density: 1000, sound_speed: 44.3}    # 10 sqrt(g H)
    geometry:
      - box: {min: [0, 0], max: [1.0, 2.0]}
  - name: tank
    kind: wall
    spacing: 0.02
    geometry:
      - box: {min: [-0.06, 0], max: [1.06, 2.2]}
      - box: {min: [0, 0], max: [1.0, 2.3]}
        subtract: true
  - name: plate
    spacing: 0.003125          # t / 16
    # h = 0.8 dp as in the oscillating plate: alone under rho g H this TLSPH plate deflects
    # 1.046x the thin-plate value (the continuum, by finite elements: 1.030; TLSPH at t / 8:
    # 1.073): nodal quadrature and shear deflection (cases/README.md)
    h_factor: 0.8
    material: {model: linear_elastic, density: 2700, young: 67.5e9, poisson: 0.34}
    geometry:
      - box: {min: [-0.0265625, -0.05], max: [1.0265625, 0]}
    regions:
      left: {box: {min: [-1, -1], max: [1.0e-6, 1]}}      # the column on x = 0 and beyond
      right: {box: {min: [0.999999, -1], max: [2, 1]}}
    constraints:
      - {region: left, fixed: true}
      - {region: right, fixed: true}
probes:
  - {name: mid, type: point, body: plate, point: [0.5, -0.025], quantity: displacement}
  - {name: coupling, type: coupling}
  - {name: bottom, type: pressure, body: water, point: [0.5, 0.03]}
  - {name: mass, type: mass, body: water}
  - {name: momentum, type: momentum, body: water}
