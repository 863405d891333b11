# resolved deck: cases/elastic_gate/elastic_gate.yml with --set overrides and defaults applied
title: dam break through an elastic gate (Antoci et al. 2007)
dimension: 2
gravity: [0, -9.81]
solver:
  end_time: 0.05
  cfl: 0.3
  integrator: leapfrog
  dt: 0
  max_steps: 100000000
  rebalance_every: 10
output:
  snapshot_interval: 0
  probe_interval: 0.0005
  base: snapshot
  checkpoint_steps: 0
  checkpoint_wall: 0
  checkpoint_keep: 2
coupling:
  method: wall
  substeps: 0
  max_substeps: 1000
  impedance: 0
  wall_acceleration: false
  predict: true
bodies:
- name: water
  kind: fluid
  spacing: 0.0025
  material:
    density: 1000
    sound_speed: 23.4
    gamma: 7
    background_pressure: 0
    viscosity: 0
  geometry:
  - box:
      min: [0, 0]
      max: [0.1, 0.14]
    subtract: false
  h_factor: 1.3
  kernel: wendland_c2
  artificial_viscosity: 0.02
  wall_artificial_viscosity: no_slip
  delta_sph: 0.1
  cfl: 0.25
  initial:
    hydrostatic: true
- name: tank
  kind: wall
  spacing: 0.0025
  geometry:
  - box:
      min: [-0.0075, -0.0075]
      max: [0.5075, 0.2]
    subtract: false
  - box:
      min: [0, 0]
      max: [0.5, 0.3]
    subtract: true
- name: gate
  spacing: 0.00125
  h_factor: 1.0
  material:
    model: neo_hookean
    density: 1100
    young: 12.0e6
    poisson: 0.4
  geometry:
  - box:
      min: [0.1, 0]
      max: [0.105, 0.15]
    subtract: false
  regions:
    clamp:
      box:
        min: [0, 0.079]
        max: [1, 1]
  constraints:
  - region: clamp
    fixed: true
  kind: tlsph_solid
  kernel: wendland_c2
  hourglass_form: central
  hourglass: 0.05
  viscosity:
    alpha: 0
    beta: 0
  fracture:
    critical_stretch: 0
  stress_points: false
  gradient: quadratic
  loads: []
  initial:
    stress: [0, 0, 0, 0, 0, 0]
probes:
- name: tip
  type: point
  body: gate
  point: [0.1025, 0]
  quantity: displacement
- name: coupling
  type: coupling
- name: gate_energy
  type: energy
  body: gate
- name: mass
  type: mass
  body: water
