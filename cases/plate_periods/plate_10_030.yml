# Cantilever plate period at L/H = 10, nu = 0.3 (plane strain; cases/README.md "plate_periods").
# H = 0.02 m at 10 particles through the thickness (dp = 0.002). The particles at x <= 0 are held,
# with a particle column on x = 0, so the free length runs from that column to the plate's end at
# x = 0.201 m (the last column at x = 0.2 m plus half a spacing). The free part starts in the
# first Euler-Bernoulli mode of that length (k = 1.875 / 0.201) with the tip at 0.04683 m/s: a small
# amplitude (about 2 mm = H / 10). Reference: the first period of the 2D
# plane-strain continuum of the same strip clamped on x = 0 (tools/plate_modes.py, Q9 elements),
# 0.268354 s here, which includes shear and rotary inertia; the check computes it from this deck.
title: cantilever plate period, L/H = 10, nu = 0.3
dimension: 2
solver:
  end_time: 0.577             # two periods and a little
  integrator: leapfrog
output:
  snapshot_interval: 0
  probe_interval: 0.000134
bodies:
  - name: plate
    spacing: 0.002
    material: {model: svk, density: 1000, young: 2e+06, poisson: 0.3}
    geometry:
      - box: {min: [-0.051, -0.01], max: [0.201, 0.01]}
    regions:
      clamp: {box: {min: [-1, -1], max: [0, 1]}}   # the column on x = 0 and the clamp zone
    constraints:
      - {region: clamp, fixed: [1, 1]}
    initial:
      velocity:
        - 0
        - "0.04683 * ((sin(1.875) + sinh(1.875)) * (cos(9.328358209 * x) - cosh(9.328358209 * x)) - (cos(1.875) + cosh(1.875)) * (sin(9.328358209 * x) - sinh(9.328358209 * x))) / (2 * (cos(1.875) * sinh(1.875) - sin(1.875) * cosh(1.875))) * step(x)"
probes:
  - {name: tip, type: point, body: plate, point: [0.2, 0], quantity: displacement}
  - {name: energy, type: energy, body: plate}
