# TLSPH solid cases (issue: foundation and TLSPH).
fsi_add_case_test(bar_traction DECK cases/bar_traction/bar_traction.yml CHECK check_bar_traction.py
  SET bodies.0.spacing=0.02 "bodies.0.regions.roller.box.max=[0.02,1,1]"
      "bodies.0.regions.end.box.min=[0.98,-1,-1]" output.snapshot_interval=0)
# the seed's TLSPH with stress points (first-order weights, which they need): the same band
fsi_add_case_test(bar_traction_stress_points DECK cases/bar_traction/bar_traction.yml
  CHECK check_bar_traction.py LABELS slow
  SET bodies.0.spacing=0.02 "bodies.0.regions.roller.box.max=[0.02,1,1]"
      "bodies.0.regions.end.box.min=[0.98,-1,-1]" output.snapshot_interval=0
      bodies.0.gradient=linear bodies.0.stress_points=true)
fsi_add_case_test(free_body DECK cases/free_body/free_body.yml CHECK check_free_body.py)
fsi_add_case_test(perturbed_bar_tension DECK cases/perturbed_bar/perturbed_bar.yml
  CHECK check_perturbed_bar.py SET output.snapshot_interval=0)
fsi_add_case_test(notched_strip DECK cases/notched_strip/notched_strip.yml CHECK check_notched_strip.py)
fsi_add_case_test(cantilever_3d DECK cases/cantilever_3d/cantilever_3d.yml CHECK check_cantilever_3d.py
  SET bodies.0.spacing=0.025 output.snapshot_interval=0 ARGS --refine 0.0166666667 0.0125
  LABELS slow)
fsi_add_case_test(free_body_arkode DECK cases/free_body/free_body.yml CHECK check_free_body.py
  SET solver.integrator=arkode_erk solver.dt=0 solver.rtol=1e-8 ARGS --angular-tol 1e-8 --compare-leapfrog)
fsi_add_case_test(plastic_bar DECK cases/plastic_bar/plastic_bar.yml CHECK check_plastic_bar.py)
fsi_add_case_test(free_body_gravity DECK cases/free_body/free_body.yml CHECK check_free_body.py
  SET "gravity=[0,0,-9.81]")

# Cantilever plate periods at the default settings (h 1.3 dp, quadratic weights, hourglass 0.05),
# 10 particles through the thickness, two periods: within 2 % of the 2D plane-strain continuum of
# the same strip (tools/plate_modes.py). (10, 0.3) also on two ranks; (30, 0.49) under long (its
# cost grows as (L/H)^3). (5, 0.45) misses 2 % at the defaults (+2.29 %) and runs with the energy
# form of hourglass control (alpha 10), which is not the default yet (cases/README.md
# "plate_periods").
fsi_add_case_test(plate_period_10_030 DECK cases/plate_periods/plate_10_030.yml
  CHECK check_plate_period.py)
fsi_add_case_test(plate_period_05_045 DECK cases/plate_periods/plate_05_045.yml
  CHECK check_plate_period.py SET bodies.0.hourglass_form=energy bodies.0.hourglass=10)
fsi_add_case_test(plate_period_20_030 DECK cases/plate_periods/plate_20_030.yml
  CHECK check_plate_period.py LABELS slow)
fsi_add_case_test(plate_period_10_030_np2 DECK cases/plate_periods/plate_10_030.yml
  CHECK check_plate_period.py NP 2 LABELS slow)
fsi_add_case_test(plate_period_30_049 DECK cases/plate_periods/plate_30_049.yml
  CHECK check_plate_period.py LABELS long TIMEOUT 3600)
# 6 particles through the thickness: within 5 %
fsi_add_case_test(plate_period_10_030_h6 DECK cases/plate_periods/plate_10_030.yml
  CHECK check_plate_period.py SET bodies.0.spacing=0.0033333333333333335
  "bodies.0.geometry.0.box.min=[-0.051666666666666666,-0.01]"
  "bodies.0.geometry.0.box.max=[0.2016666666666667,0.01]" ARGS --tol 0.05)

# The (10, 0.3) plate in 3D (cases/plate_periods/plate_10_030_3d.yml: a strip 4 particles across
# on z rollers, so plane strain holds): against the same plane-strain continuum, within 5 % at
# 6 particles through the thickness (CI, about 25 s) and 2 % at 10 (long, about 2 minutes).
fsi_add_case_test(plate_period_10_030_3d_h6 DECK cases/plate_periods/plate_10_030_3d.yml
  CHECK check_plate_period.py LABELS slow SET bodies.0.spacing=0.0033333333333333335
  "bodies.0.geometry.0.box.min=[-0.051666666666666666,-0.01,-0.006666666666666667]"
  "bodies.0.geometry.0.box.max=[0.2016666666666667,0.01,0.006666666666666667]" ARGS --tol 0.05)
fsi_add_case_test(plate_period_10_030_3d DECK cases/plate_periods/plate_10_030_3d.yml
  CHECK check_plate_period.py LABELS long TIMEOUT 1800)

# Turek & Hron's CSM3 (cases/csm3): a large-deflection flag swinging under gravity at the default
# settings, 10 particles through it; point A's first u_y minimum and half period within 3 % of
# FeatFlow's finite elements (tests/cases/check_csm3.py). To 0.8 s in the CI tier (about 60 s);
# csm3_full runs the deck's 2 s and also asserts the period between the first two minima.
fsi_add_case_test(csm3 DECK cases/csm3/csm3.yml CHECK check_csm3.py LABELS slow
  SET solver.end_time=0.8 output.snapshot_interval=0)
fsi_add_case_test(csm3_full DECK cases/csm3/csm3.yml CHECK check_csm3.py LABELS long TIMEOUT 1800
  SET output.snapshot_interval=0)

# A cantilever under a dead tip load in large deflection (cases/elastica, alpha = P a^2 / D = 2,
# a/H = 10, 10 particles through H, the defaults): the loaded point's vertical displacement within
# 3 % of the elastica (tools/elastica.py; tests/cases/check_elastica.py). About 35 s.
fsi_add_case_test(elastica DECK cases/elastica/elastica.yml CHECK check_elastica.py LABELS slow
  SET output.snapshot_interval=0)
# ... and at a/H = 20 (shear 0.2 %), the same band; under long (about 4.5 minutes).
fsi_add_case_test(elastica_20 DECK cases/elastica/elastica.yml CHECK check_elastica.py
  LABELS long TIMEOUT 1800
  SET "bodies.0.geometry.0.box.max=[0.401,0.01]" "bodies.0.regions.tip.box.min=[0.3995,-1]"
      "bodies.0.regions.tip.box.max=[0.4005,1]" "probes.0.point=[0.4,0]"
      "bodies.0.loads.0.value=[0,-18.315018]"
      "bodies.0.loads.0.ramp=step(3.2 - t) * (0.5 - 0.5 * cos(pi * t / 3.2)) + step(t - 3.2)"
      solver.end_time=5.6 output.snapshot_interval=0
  ARGS --window 2.2)
# The bending stress one thickness from the clamp (cases/elastica/clamp_stress.yml: the same strip
# under a small tip load, alpha 0.01): the section moment from the fitted sigma_xx within 5 % of
# P (a - x) (tests/cases/check_clamp_stress.py). About 20 s.
fsi_add_case_test(clamp_stress DECK cases/elastica/clamp_stress.yml CHECK check_clamp_stress.py
  LABELS slow)
