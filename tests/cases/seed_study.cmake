# The seed paper's stability study (issue 3; docs/seed_study.md): the classic updated-Lagrangian
# SPH solid (ul_solid) with its stabilisations side by side with TLSPH. Reduced resolutions; the
# full runs and their numbers are in docs/seed_study.md.
set(_bar_coarse bodies.0.spacing=0.02 "bodies.0.regions.roller.box.max=[0.02,1,1]"
    "bodies.0.regions.end.box.min=[0.98,-1,-1]" output.snapshot_interval=0)

# Fig. 3/4: plain UL departs from the analytical end displacement (TLSPH: bar_traction, 2 %).
fsi_add_case_test(seed_fig3_bar_traction_ul DECK cases/seed_study/bar_traction_ul.yml
  CHECK check_seed_bar.py SET ${_bar_coarse} ARGS --expect depart)
# Corrected-gradient UL meets the analytical value like TLSPH.
fsi_add_case_test(seed_fig3_bar_traction_ul_corrected DECK cases/seed_study/bar_traction_ul.yml
  CHECK check_seed_bar.py SET ${_bar_coarse} bodies.0.stabilisation.type=corrected_gradient
  ARGS --expect within --tol 0.02)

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
