# Hertz impact (Johnson, Contact Mechanics, 1985): an elastic sphere R = 0.05 m (E = 1e6 Pa, nu = 0.3, rho = 1000)
# hits the rigid plane z = 0 at v = 0.2 m/s. Hertz: E* = E / (1 - nu^2), m = rho 4/3 pi R^3,
# delta_max = (15 m v^2 / (16 E* R^0.5))^0.4 = 1.45 mm (delta/R = 0.029), F_max = 4/3 E* R^0.5
# delta_max^1.5 = 18.07 N, t_c = 2.94328 delta_max / v = 21.3 ms. Hertz's formulas are the
# half-space, quasi-static limit: the finite-element solution of this very impact
# (cases/contact/hertz_fe, linear elasticity) lies 7.5 % above Hertz's F_max here and 14 % above
# at 0.8 m/s (delta/R = 0.088), so the speed is kept where Hertz is a 10 % reference for the
# continuum (cases/README.md). Linear elasticity, as in Hertz and the finite elements (no
# rotation here). The sphere is packed in shells (docs/deck.md): its surface particles lie dp/2
# inside R, so the pinballs (radius dp/2) reach R exactly and the mass is that of radius R;
# compare with Hertz at R. (On the lattice, `packing: lattice`, the lowest layer is a flat facet
# as wide as the Hertz contact.) Quadratic gradients: the contact loads the surface, where linear
# corrected gradients are least exact. ctest contact_hertz runs the deck as is (R/10);
# cases/README.md has R/20, R/40 and the finite elements.
title: Hertz impact of an elastic sphere on a rigid plane (pinball contact)
dimension: 3
solver:
  end_time: 0.026
  cfl: 0.3
output:
  snapshot_interval: 0
  probe_interval: 5.0e-5
bodies:
  - name: ball
    spacing: 0.005
    h_factor: 1.3
    gradient: quadratic
    material: {model: linear_elastic, density: 1000, young: 1.0e6, poisson: 0.3}
    geometry:
      - sphere: {center: [0, 0, 0.05], radius: 0.05, packing: shells}
    initial:
      velocity: ["0", "0", "-0.2"]
contact:
  method: lagrange
  planes:
    - {point: [0, 0, 0], normal: [0, 0, 1]}
probes:
  - {name: contact, type: contact}
  - {name: momentum, type: momentum, body: ball}
  - {name: energy, type: energy, body: ball}
