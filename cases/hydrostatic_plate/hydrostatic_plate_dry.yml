# The hydrostatic plate's TLSPH plate alone under the water column's static load (cases/README.md,
# hydrostatic_plate): the deck's plate (aluminium, span L = 1.0 m between the particle columns
# on the clamp lines x = 0 and x = L, t = 0.05 m, 16 particles through the thickness), its top
# row loaded by the water's pressure rho_f g H = 1000 x 9.81 x 2.0 Pa and gravity giving its own
# weight, the load raised smoothly over 10 ms (a half cosine, about 2.7 of the plate's periods, so
# that it leaves a small vibration about the static deflection). Analytic (clamped-clamped strip,
# cylindrical bending, plane strain):
#   w = q L^4 / (384 D),  q = rho_f g H + rho_s g t = 20944.35 Pa,
#   D = E t^3 / (12 (1 - nu^2)) = 795030.5 N m  ->  w = 6.8604e-5 m  (nu = 0.34);
# the plane-strain continuum (shear and the clamps' local compliance included) deflects 1.030 of
# it (FreeFem++ P2, plate_fe.edp). tests/cases/check_plate_static.py compares the mean mid-span
# deflection over whole periods of the remaining vibration, after the ramp, with w.
title: the hydrostatic plate's plate under the water's static load, dry
dimension: 2
gravity: [0, -9.81]
solver:
  end_time: 0.03
  cfl: 0.3
output:
  snapshot_interval: 0
  probe_interval: 0.0001
bodies:
  - name: plate
    spacing: 0.003125          # t / 16
    material: {model: linear_elastic, density: 2700, young: 67.5e9, poisson: 0.34}
    geometry:
      - box: {min: [-0.0265625, -0.05], max: [1.0265625, 0]}
    regions:
      left: {box: {min: [-1, -1], max: [1.0e-6, 1]}}      # the column on x = 0 and beyond
      right: {box: {min: [0.999999, -1], max: [2, 1]}}
      wetted: {box: {min: [0, -0.003125], max: [1.0, 0.0003125]}}  # the top row under the water
    constraints:
      - {region: left, fixed: true}
      - {region: right, fixed: true}
    loads:
      - {type: traction, region: wetted, value: [0, -19620], ramp: "step(0.01 - t) * (0.5 - 0.5 * cos(pi * t / 0.01)) + step(t - 0.01)"}
probes:
  - {name: mid, type: point, body: plate, point: [0.5, -0.025], quantity: displacement}
