# The seed paper's stability study (issue 3; docs/seed_study.md): the classic updated-Lagrangian
# SPH solid (ul_solid) with its stabilisations side by side with TLSPH. Reduced resolutions; the
# full runs and their numbers are in docs/seed_study.md.
set(_bar_coarse bodies.0.spacing=0.02 "bodies.0.regions.roller.box.max=[0.02,1,1]"
    "bodies.0.regions.end.box.min=[0.98,-1,-1]" output.snapshot_interval=0)
set(_bar_coarser bodies.0.spacing=0.025 "bodies.0.regions.roller.box.max=[0.025,1,1]"
    "bodies.0.regions.end.box.min=[0.975,-1,-1]" output.snapshot_interval=0)

# Fig. 3/4: plain UL departs from the analytical end displacement (TLSPH: bar_traction, 2 %):
# A = 1.64 at dp = 0.025 (1.50 at 0.02, 3.25 at 0.01).
fsi_add_case_test(seed_fig3_bar_traction_ul DECK cases/seed_study/bar_traction_ul.yml
  CHECK check_seed_bar.py SET ${_bar_coarser} ARGS --expect depart)
# Corrected-gradient UL meets the analytical value like TLSPH (0.984 at dp = 0.02; 0.976 at
# 0.025 misses 2 % as TLSPH does there). Label slow: Release only (several minutes under ASan).
fsi_add_case_test(seed_fig3_bar_traction_ul_corrected DECK cases/seed_study/bar_traction_ul.yml
  CHECK check_seed_bar.py SET ${_bar_coarse} bodies.0.stabilisation.type=corrected_gradient
  ARGS --expect within --tol 0.02 LABELS slow)

# Fig. 3, "10x at the end": the plane-strain strip at 20 across (dp = 0.005), plain UL ends at
# u(tr) = 15.0 u_s (5.4 at 10 across; the 3D bar 4.0 at 10 across). Release only (66 s).
fsi_add_case_test(seed_fig3_bar_traction_ul_strip DECK cases/seed_study/bar_traction_ul_2d.yml
  CHECK check_seed_bar.py
  SET bodies.0.spacing=0.005 "bodies.0.regions.roller.box.max=[0.005,1]"
      "bodies.0.regions.end.box.min=[0.995,-1]"
  ARGS --expect depart --min-end 10 TIMEOUT 600 LABELS slow)

# Fig. 7, reduced to the plane-strain strip at 10 across (cases/seed_study/bar_traction_ul_2d.yml;
# the 3D bar at dp = 0.01 takes 7-8 minutes a run, docs/seed_study.md): the corrected gradient
# alone departs once the tensile instability sets in (A = 2.56, 1.68 for the 3D bar), conservative
# smoothing joined to it stays on the analytical line (A = 1.0008; 3D bar 0.9994). Release only.
fsi_add_case_test(seed_fig7_bar_traction_ul_corrected_depart
  DECK cases/seed_study/bar_traction_ul_2d.yml CHECK check_seed_bar.py
  SET bodies.0.stabilisation.type=corrected_gradient ARGS --expect depart LABELS slow)
fsi_add_case_test(seed_fig7_bar_traction_ul_cs DECK cases/seed_study/bar_traction_ul_2d.yml
  CHECK check_seed_bar.py
  SET bodies.0.stabilisation.type=conservative_smoothing bodies.0.stabilisation.alpha=0.1
      bodies.0.stabilisation.corrected_gradient=true
  ARGS --expect within --tol 0.05 LABELS slow)

# Fig. 5 vs 11: one perturbed particle, UL grows in tension and stays bounded in compression;
# TLSPH decays in both (tension: perturbed_bar_tension).
fsi_add_case_test(seed_fig11_perturbed_ul_tension DECK cases/seed_study/perturbed_ul.yml
  CHECK check_seed_perturbed.py SET output.snapshot_interval=0 ARGS --expect grow)
fsi_add_case_test(seed_fig5_perturbed_ul_compression DECK cases/seed_study/perturbed_ul.yml
  CHECK check_seed_perturbed.py
  SET output.snapshot_interval=0 "bodies.0.initial.stress=[-3.0e9,0,0,0,0,0]"
  ARGS --expect bounded)
fsi_add_case_test(seed_fig5_perturbed_tlsph_compression DECK cases/perturbed_bar/perturbed_bar.yml
  CHECK check_seed_perturbed.py
  SET output.snapshot_interval=0 "bodies.0.initial.stress=[-3.0e9,0,0,0,0,0]"
  ARGS --expect decay)

# _plate_vf005 (tests/CMakeLists.txt): the plate's first-mode velocity at V_f = 0.05.

# Fig. 8: conservative smoothing (alpha 0.1) damps the free small-amplitude bending: the 2nd
# positive tip peak is below 0.8 of the 1st (measured 0.69 here, 0.47 at the 3rd peak; TLSPH
# keeps >= 0.95, asserted by oscillating_plate_period; plain UL 0.986 at dp = 0.002).
fsi_add_case_test(seed_fig8_plate_ul_cs_damping DECK cases/seed_study/plate_ul.yml
  CHECK check_seed_plate.py
  SET output.snapshot_interval=0 solver.end_time=0.45 bodies.0.spacing=0.0025
      bodies.0.stabilisation.type=conservative_smoothing bodies.0.stabilisation.alpha=0.1
  ARGS --expect damped --max-ratio 0.8)
# Fig. 10: large bending, plain UL fractures numerically at the clamp (first pair beyond a 50 %
# stretch at t = 0.017 s); TLSPH does not (oscillating_plate_stability_vf005).
fsi_add_case_test(seed_fig10_plate_large_ul DECK cases/seed_study/plate_ul.yml
  CHECK check_seed_plate.py
  SET output.snapshot_interval=0 solver.end_time=0.05 bodies.0.spacing=0.0025
      "bodies.0.initial.velocity.1=${_plate_vf005}"
  ARGS --expect fracture)
# Section 3.3: artificial stress (eta 0.3, n 4, with Gray et al.'s viscosity alpha = beta = 1)
# removes the fracture at the fine resolution dp = H/10 (plain UL: first pair torn at 0.013 s).
fsi_add_case_test(seed_sec33_plate_large_ul_as DECK cases/seed_study/plate_ul.yml
  CHECK check_seed_plate.py
  SET output.snapshot_interval=0 solver.end_time=0.1
      bodies.0.stabilisation.type=artificial_stress bodies.0.stabilisation.eta=0.3
      bodies.0.viscosity.alpha=1 bodies.0.viscosity.beta=1
      "bodies.0.initial.velocity.1=${_plate_vf005}"
  ARGS --expect intact)
