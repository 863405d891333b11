# TLSPH solid cases (issue: foundation and TLSPH).
fsi_add_case_test(bar_traction DECK cases/bar_traction/bar_traction.yml CHECK check_bar_traction.py
  SET bodies.0.spacing=0.02 "bodies.0.regions.roller.box.max=[0.02,1,1]"
      "bodies.0.regions.end.box.min=[0.98,-1,-1]" output.snapshot_interval=0)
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
