# Colliding rubber rings (Gray, Monaghan & Swift 2001; PySPH's rings.py) with TLSPH and pinball
# contact by Lagrange multipliers. Rings of inner radius 0.03 m and outer radius 0.04 m, centres
# at x = +-0.041 m (gap 2 mm), E = 1e7 Pa, nu = 0.3975, rho = 1 kg/m^3 (the literature's scaled
# units), each moving at 0.059 c0 = 237.9 m/s toward the other (c0 = sqrt(K / rho) = 4032 m/s).
# No analytical reference: the rings must rebound without numerical fracture, total momentum
# stays zero, energy is reported. Hourglass control 0.2: with the default 0.05 the right ring's
# contact face inverts (det F <= 0, located failure) at t = 1.9e-4 s during the rebound; 0.2 keeps
# every bond below 15 % stretch and loses 2.2 % of the energy by 3e-4 s.
title: colliding rubber rings, TLSPH + pinball contact
dimension: 2
solver:
  end_time: 3.0e-4
  cfl: 0.3
output:
  snapshot_interval: 1.0e-5
  probe_interval: 2.0e-7
bodies:
  - name: left
    spacing: 0.001
    h_factor: 1.3
    material: {model: neo_hookean, density: 1.0, young: 1.0e7, poisson: 0.3975}
    hourglass: 0.2
    fracture: {critical_stretch: 0.5}    # only to watch the bond stretch: no bond may break
    geometry:
      - ring: {center: [-0.041, 0], inner: 0.03, outer: 0.04}
    initial:
      velocity: ["237.9", "0"]
  - name: right
    spacing: 0.001
    h_factor: 1.3
    material: {model: neo_hookean, density: 1.0, young: 1.0e7, poisson: 0.3975}
    hourglass: 0.2
    fracture: {critical_stretch: 0.5}
    geometry:
      - ring: {center: [0.041, 0], inner: 0.03, outer: 0.04}
    initial:
      velocity: ["-237.9", "0"]
contact:
  method: lagrange
probes:
  - {name: contact, type: contact}
  - {name: momentum_left, type: momentum, body: left}
  - {name: momentum_right, type: momentum, body: right}
  - {name: energy_left, type: energy, body: left}
  - {name: energy_right, type: energy, body: right}
  - {name: bonds_left, type: bonds, body: left}
  - {name: bonds_right, type: bonds, body: right}
