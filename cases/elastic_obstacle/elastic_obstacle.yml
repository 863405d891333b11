# Dam break impacting an elastic obstacle (Walhorn et al. 2005, Idelsohn et al. 2008;
# reference/*.csv). Plane strain. A water column 0.146 m wide x 0.292 m high at the left wall of a
# tank 0.584 m long runs onto an elastic obstacle 0.012 m wide x 0.080 m high standing on the
# floor (left face at x = 0.292 m), clamped in the floor over 4 spacings (the floor's wall
# particles are cut away there). The surge bends the obstacle; reference: its tip's horizontal
# displacement, first peak 0.045-0.048 m at t = 0.22-0.26 s (PFEM, SPH, MPS-DEM, QN-LS in
# reference/). Material as in the references: rho_s 2500, E 1 MPa, nu 0 (neo-Hookean: the tip
# turns through about 35 degrees); fluid c0 = 20 sqrt(g H) as in TrixiParticles. The obstacle's
# sound speed (20 m/s) is below the fluid's, so the coupling runs single rate.
title: dam break on an elastic obstacle (Walhorn et al. 2005)
dimension: 2
gravity: [0, -9.81]
solver:
  end_time: 0.5
  cfl: 0.3
output:
  snapshot_interval: 0.01
  probe_interval: 0.0005
coupling:
  method: wall
bodies:
  - name: water
    kind: fluid
    spacing: 0.002
    material: {density: 1000, sound_speed: 33.85}
    geometry:
      - box: {min: [0, 0], max: [0.146, 0.292]}
  - name: tank
    kind: wall
    spacing: 0.002
    geometry:
      - box: {min: [-0.006, -0.006], max: [0.590, 0.4]}
      - box: {min: [0, 0], max: [0.584, 0.5]}
        subtract: true
      - box: {min: [0.292, -0.1], max: [0.304, 0]}
        subtract: true
  - name: obstacle
    spacing: 0.002             # 6 particles across
    h_factor: 1.0
    material: {model: neo_hookean, density: 2500, young: 1.0e6, poisson: 0.0}
    geometry:
      - box: {min: [0.292, -0.008], max: [0.304, 0.080]}
    regions:
      base: {box: {min: [0, -1], max: [1, 0]}}
    constraints:
      - {region: base, fixed: true}
probes:
  - {name: tip, type: point, body: obstacle, point: [0.298, 0.080], quantity: displacement}
  - {name: coupling, type: coupling}
  - {name: mass, type: mass, body: water}
  - {name: momentum, type: momentum, body: water}
