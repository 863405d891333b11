# Oscillating cantilever plate (Gray, Monaghan & Swift 2001, CMAME 190). Plane strain.
# Free length L = 0.2 m (x = 0 .. 0.2), thickness H = 0.02 m (y = -0.01 .. 0.01); the plate runs
# on into a clamp zone x = -0.05 .. 0 whose particles are held fixed (PySPH clamps L/4 = 0.05 m).
# The free part starts with the first Euler-Bernoulli cantilever mode as a vertical velocity,
#   v_y(x) = V_f c0 [M (cos kx - cosh kx) - N (sin kx - sinh kx)] / Q,   x > 0 (step(x)),
#   k = 1.875 / L = 9.375 1/m, M = sin kL + sinh kL, N = cos kL + cosh kL,
#   Q = 2 (cos kL sinh kL - sin kL cosh kL), c0 = sqrt(K / rho) = 57.0266 m/s,
# so the tip starts at V_f c0. V_f is the leading factor of the expression: the default
# V_f = 0.001 (tip velocity 0.057 m/s, amplitude ~ 2.3 mm = H / 9) is the small-amplitude period
# check; the paper's V_f = 0.05 (amplitude ~ 0.58 L linear estimate) is the stability run, e.g.
#   --set 'bodies.0.initial.velocity.1=0.05 * 57.0266 * (...same bracket...)'
# (tests/cases/oscillating_plate.cmake does this). Thin-plate (plane-strain Euler-Bernoulli)
# period: omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), T = 0.25403 s.
title: oscillating cantilever plate, plane strain (Gray, Monaghan & Swift 2001)
dimension: 2
solver:
  end_time: 1.0                # 3.9 thin-plate periods: 6 tip zero crossings even at dp = 0.005
  integrator: leapfrog
  cfl: 0.3
output:
  snapshot_interval: 0.02
  probe_interval: 1.0e-4
bodies:
  - name: plate
    # The spacing must divide the plate box (0.25 x 0.02) or the lattice overhangs the tip;
    # for dp = 0.004 also --set "bodies.0.geometry.0.box.min=[-0.048, -0.01]".
    spacing: 0.002             # H / 10 (SPHinXsys and PySPH resolution)
    # h = 0.8 dp (support 1.6 dp: the 8 nearest lattice neighbours). Bending of a plate only
    # 10 particles thick is dominated by the particles near the surfaces, where the first-order
    # corrected gradient sees a one-sided neighbourhood; the error grows with h: at dp = 0.002
    # the period error vs thin-plate theory is +2.7 % (h = 0.8 dp), +4.3 % (1.0), +6.0 % (1.3,
    # the SPHinXsys/PySPH value), +12 % (2.0). cases/README.md has the study.
    h_factor: 0.8
    kernel: wendland_c2
    material: {model: svk, density: 1000, young: 2.0e6, poisson: 0.3975}
    hourglass: 0.05            # period insensitive: 0 .. 0.2 change it by < 0.02 % at h = 0.8 dp
    # Bonds never break in an elastic plate: the threshold only makes the bonds probe report
    # the largest bond stretch (it is computed only when fracture is on). The healthy V_f = 0.05
    # run peaks at 0.114 (dp = 0.002; 0.137 with h = 1.3 dp), so 0.5 leaves a factor 4: only a
    # run that has torn or gone unstable stretches a bond by 50 % and breaks it, which the
    # stability check then reports as broken bonds. Stress points (stress_points: true) need
    # critical_stretch: 0 (the bonds probe then reads -1); they do not improve the period here.
    fracture: {critical_stretch: 0.5}
    geometry:
      - box: {min: [-0.05, -0.01], max: [0.2, 0.01]}
    regions:
      clamp: {box: {min: [-1, -1], max: [0, 1]}}
    constraints:
      - {region: clamp, fixed: [1, 1]}
    initial:
      velocity:
        - 0
        - "0.001 * 57.0266 * ((sin(1.875) + sinh(1.875)) * (cos(9.375 * x) - cosh(9.375 * x)) - (cos(1.875) + cosh(1.875)) * (sin(9.375 * x) - sinh(9.375 * x))) / (2 * (cos(1.875) * sinh(1.875) - sin(1.875) * cosh(1.875))) * step(x)"
probes:
  - {name: tip, type: point, body: plate, point: [0.2, 0], quantity: displacement}
  - {name: energy, type: energy, body: plate}
  - {name: bonds, type: bonds, body: plate}
