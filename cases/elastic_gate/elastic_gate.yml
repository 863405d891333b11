# Dam break through an elastic gate (Antoci, Gallati & Sibilla 2007, Comput. Struct. 85). Plane
# strain. A water column 0.1 m wide x 0.14 m high stands at the left wall of a tank 0.5 m long,
# held by a rubber gate 0.005 m thick (x = 0.1 .. 0.105) whose upper part (y > 0.079 m) is
# clamped and whose lower end is free at the floor: the water pushes the free end aside and runs
# out underneath. The gate enters the fluid as moving wall particles (coupling method wall) and
# takes its substeps inside each fluid step. Reference: the experiment's free-end displacement,
# u_x max 0.0464 m at t = 0.16 s, u_y max 0.0171 m (reference/, digitised by Ng et al. 2020).
# Material as in Antoci et al. / fsi_etvf: rho_s 1100, E 12 MPa, nu 0.4 (neo-Hookean here: the
# free end turns through about 35 degrees). Fluid c0 = 20 sqrt(g H) as in SPHinXsys.
title: dam break through an elastic gate (Antoci et al. 2007)
dimension: 2
gravity: [0, -9.81]
solver:
  end_time: 0.4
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
    spacing: 0.00125
    material: {density: 1000, sound_speed: 23.4}
    geometry:
      - box: {min: [0, 0], max: [0.1, 0.14]}
  - name: tank
    kind: wall
    spacing: 0.00125
    geometry:
      - box: {min: [-0.00375, -0.00375], max: [0.50375, 0.2]}
      - box: {min: [0, 0], max: [0.5, 0.3]}
        subtract: true
  - name: gate
    # 4 particles through the thickness, below the 10 at which TLSPH bending is validated
    # (cases/README.md plate_periods: +6 % in period at 4; `sphfsi check` warns): the gate shares
    # the fluid's spacing, and 10 would need 0.5 mm, 6x the solid particles and 2.5x the substeps
    # (not run). h = 1.0 dp, not the solids' default 1.3: at 1.3 and 4 particles through, fluid
    # reaches 0.13 solid spacings of an interior gate particle in the reduced ctest's run (1.56 at
    # 1.0; the band is 0.75) and the peak moves from 0.0395 m at 0.116 s to 0.0373 m at 0.108 s
    # (measured 2026-12-22, tests/cases/check_coupled.py --case gate --ref numerical).
    spacing: 0.00125
    h_factor: 1.0
    material: {model: neo_hookean, density: 1100, young: 12.0e6, poisson: 0.4}
    geometry:
      - box: {min: [0.1, 0], max: [0.105, 0.15]}
    regions:
      clamp: {box: {min: [0, 0.079], max: [1, 1]}}
    constraints:
      - {region: clamp, fixed: true}
probes:
  - {name: tip, type: point, body: gate, point: [0.1025, 0], quantity: displacement}
  - {name: coupling, type: coupling}
  - {name: gate_energy, type: energy, body: gate}
  - {name: mass, type: mass, body: water}
