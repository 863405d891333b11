/* SPDX-License-Identifier: MIT
 * solid_ulsph/ulsph.h - the classic updated-Lagrangian (Eulerian-kernel) SPH solid whose
 * instabilities the seed paper dissects, with each stabilisation it reviews.
 *
 * Kernels live in the current configuration: the neighbours are those within 2h of the current
 * positions x (Verlet lists: the pairs within (2 + skin) h, built again once a particle has moved
 * skin h / 2, each row in gid order so that the sums do not depend on the build), and with
 * V_j = m_j / rho_j and g_ij = grad_i W(x_i - x_j):
 *   velocity gradient  L_i = sum_j V_j (v_j - v_i) (x) B_i g_ij        (B_i = I uncorrected)
 *   continuity         drho_i/dt = sum_j m_j (v_i - v_j) . g_ij        (seed eq. 8)
 *                      (corrected gradient: -rho_i tr L_i)
 *   hypoelastic law    dS/dt = 2 G dev(D) + W S - S W  (Jaumann rate, D = sym L, W = skew L)
 *   pressure (EOS)     p = p0 + K (rho / rho0 - 1),  sigma = S - p I
 *   momentum           m_i a_i = sum_j m_i m_j (sigma_i B_i / rho_i^2 + sigma_j B_j / rho_j^2) g_ij
 *                                - Monaghan viscosity + artificial stress + f_ext
 * which conserves linear momentum exactly in every variant. Stabilisations (one per body, and
 * the corrected gradient may join conservative smoothing or artificial stress):
 *   none;
 *   conservative smoothing (Wen, Hicks & Swegle; seed eq. 16): before the velocity gradient,
 *     v_i += alpha sum_j 2 m_j / (rho_i + rho_j) (v_j - v_i) W_ij   (Jacobi sweep, momentum-exact);
 *   artificial stress (Monaghan 2000; Gray, Monaghan & Swift 2001; seed eq. 17): the force gains
 *     sum_j m_i m_j f_ij^n (R_i + R_j) g_ij, f_ij = W(r_ij) / W(dp), with R_i = -eta sigma'_k / rho^2
 *     on each tensile principal stress sigma'_k > 0 (zero otherwise), rotated back;
 *   corrected gradient (Randles & Libersky; seed eq. 7): B_i = (sum_j V_j (x_j - x_i) (x) g_ij)^-T,
 *     recomputed every step, so the gradient of linear fields is exact;
 *   stress points (Dyka; seed section 3.4): a second set of moving quadrature points with their
 *     own density and stress, sharing the quadrature with the particles (ulsph_spoints.c).
 * Pairs of particles that were neighbours at the start are watched as "bonds" (they carry no
 * force): their largest stretch |x_ij| / |X_ij| - 1 and the count beyond a threshold detect the
 * numerical fracture the seed reports. The state (rho, S) is advanced by the caller's step dt
 * inside fsi_ulsph_compute_stress, with the velocity and positions it finds (leapfrog: v at the
 * half step, x at the new step). The particle fields use the TLSPH names (acceleration, fext,
 * reference, displacement, stress, von_mises, density) so that loads, constraints, probes and
 * snapshots treat both solids alike. Units SI; 2D is plane strain per unit thickness. */
#ifndef FSI_ULSPH_H
#define FSI_ULSPH_H
#include "core/err.h"
#include "core/types.h"
#include "core/state.h"
#include "materials/material.h"

#include <mpi.h>

struct fsi_particles;

enum fsi_ulsph_stab {
    FSI_UL_NONE = 0,
    FSI_UL_CONSERVATIVE_SMOOTHING,
    FSI_UL_ARTIFICIAL_STRESS,
    FSI_UL_CORRECTED_GRADIENT,
    FSI_UL_STRESS_POINTS,
    FSI_UL_STAB_COUNT
};

struct fsi_ulsph_params {
    int kernel;              /* enum fsi_kernel_kind */
    fsi_real dp;             /* lattice spacing [m] */
    fsi_real h;              /* smoothing length [m] (support 2h) */
    struct fsi_material mat; /* initialised material: uses rho0, mu (G), bulk (K), c0 */
    fsi_real av_alpha;       /* Monaghan artificial viscosity, linear term (0 = off) */
    fsi_real av_beta;        /* quadratic term */
    int stab;                /* enum fsi_ulsph_stab */
    bool corrected;          /* corrected gradient with stab (none, conservative smoothing or
                              * artificial stress); implied by FSI_UL_CORRECTED_GRADIENT */
    fsi_real cs_alpha;       /* conservative smoothing coefficient, (0, 1] */
    fsi_real as_eta;         /* artificial stress coefficient (eta, Monaghan's epsilon) */
    fsi_real as_n;           /* artificial stress exponent n */
    fsi_real crit_stretch;   /* bonds beyond this stretch count as numerically fractured */
    bool track_stretch;      /* measure the largest bond stretch every step */
    fsi_real S0[9];          /* initial Cauchy stress, 3x3 [Pa] */
    fsi_real skin;           /* Verlet skin in units of h, >= 0: the lists hold the pairs within
                              * (2 + skin) h and are rebuilt once a particle has moved more than
                              * skin h / 2 since their build (0: at every step) */
};

/** The decks' Verlet skin [h] (bench/RESULTS.md, "UL neighbour lists"). */
#define FSI_ULSPH_SKIN 0.2

/** Whether the body's gradients are corrected (seed eq. 7): on its own or joined to another. */
static inline bool fsi_ulsph_corrected(const struct fsi_ulsph_params *p)
{
    return p->stab == FSI_UL_CORRECTED_GRADIENT || p->corrected;
}

/* Same meaning as the TLSPH statistics, so probes read both alike. */
struct fsi_ulsph_stats {
    fsi_idx n_bad;          /* particles with non-positive or non-finite density or stress */
    fsi_idx first_bad;      /* index of the first (-1 if none) */
    int64_t n_broken_total; /* watched pairs now beyond the critical stretch (each once) */
    fsi_real max_stretch;   /* largest stretch of the watched pairs */
    fsi_real mean_neighbours; /* within 2h, at the last build */
    int64_t n_builds;         /* neighbour-list builds so far */
};

struct fsi_ulsph_energy {
    fsi_real kinetic, strain;
};

typedef struct fsi_ulsph fsi_ulsph;

/** Build on @p ps (borrowed; x and m set): registers fields, stores the reference positions,
 *  sets rho = rho0 and the initial stress, and records the initial neighbour pairs. */
fsi_err fsi_ulsph_create(const struct fsi_ulsph_params *prm, struct fsi_particles *ps,
                         fsi_ulsph **out);
void fsi_ulsph_destroy(fsi_ulsph **u); /**< NULL-safe; sets *u = NULL. */

/** The next compute_stress rebuilds the lists (after the caller replaced the particles' state,
 *  e.g. from a checkpoint). */
void fsi_ulsph_invalidate_lists(fsi_ulsph *u);
/** Neighbour search at the current x (when due); conservative smoothing of v (if selected); velocity
 *  gradient; advance rho and S by @p dt (0: just evaluate); pressure and stress. */
fsi_err fsi_ulsph_compute_stress(fsi_ulsph *u, fsi_real dt);
/** Accelerations into "acceleration" from the stress of the last compute_stress, including the
 *  external force field "fext" [N] filled by the caller. */
fsi_err fsi_ulsph_compute_accel(fsi_ulsph *u);
/** Output-only fields: displacement, Cauchy stress, von Mises. */
fsi_err fsi_ulsph_compute_output(fsi_ulsph *u);

/** cfl * h / (c0 + max |v|), and the force criterion 0.25 sqrt(h / max |a|). */
fsi_real fsi_ulsph_stable_dt(const fsi_ulsph *u, fsi_real cfl);
/** The same step, and what sets it in *lim (NULL: not wanted). */
fsi_real fsi_ulsph_stable_dt_limit(const fsi_ulsph *u, fsi_real cfl, struct fsi_dt_limit *lim);
const struct fsi_ulsph_stats *fsi_ulsph_get_stats(const fsi_ulsph *u);
/** Kinetic and stored elastic energy sum_i V_i (S:S / 4G + (p - p0)^2 / 2K). */
void fsi_ulsph_compute_energy(const fsi_ulsph *u, struct fsi_ulsph_energy *e);
void fsi_ulsph_set_track_stretch(fsi_ulsph *u, bool on);
/** Split over the ranks of @p comm (borrowed): each rank holds its own particles of a body split
 *  once (their owners fixed, as for TLSPH) and, at every neighbour search, copies of the other
 *  ranks' particles within the kernel support of its own (core/decomp.h
 *  fsi_decomp_ghosts_boxes); the smoothed velocities, and rho, sigma B / rho^2 and the artificial
 *  stress after the stress pass, are refreshed in them; the watched pairs are taken again across
 *  ranks, each by the owner of its lower gid. Stress points run on one rank only. Collective;
 *  compute_stress becomes collective. */
fsi_err fsi_ulsph_decompose(fsi_ulsph *u, MPI_Comm comm);
size_t fsi_ulsph_bytes(const fsi_ulsph *u);
/** List the state a checkpoint must hold beyond the particle fields: the stress points'
 *  positions, densities and stresses. Names start with @p prefix. */
fsi_err fsi_ulsph_state(fsi_ulsph *u, const char *prefix, struct fsi_state *s);
/** Deck name of a stabilisation ("none", "conservative_smoothing", "artificial_stress",
 *  "corrected_gradient", "stress_points"). */
/** Number of stress points (0 without). */
fsi_idx fsi_ulsph_stress_point_count(const fsi_ulsph *u);
const char *fsi_ulsph_stab_name(int stab);

#define FSI_ULSPH_F_DEV "deviatoric_stress" /* S, 3x3, state */
#define FSI_ULSPH_F_PRESSURE "pressure"      /* output */

#endif /* FSI_ULSPH_H */
