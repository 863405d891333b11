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
