/* SPDX-License-Identifier: MIT
 * solid_tlsph/tlsph.h - total-Lagrangian SPH solid (the seed paper's recommended formulation).
 *
 * Kernels and neighbours live in the reference configuration X: bonds are found once, each with
 * its kernel gradient g_ij = grad W(X_j - X_i); the Randles-Libersky correction L_i makes the
 * gradient of linear fields exact. Per step: F_i = sum_j V0_j (x_j - x_i) (x) L_i g_ij, the
 * material gives P_i (first Piola-Kirchhoff), and the conservative momentum equation (seed eq. 19)
 *   m_i a_i = sum_j V0_i V0_j (P_i L_i + P_j L_j) g_ij + f_hg + f_av + f_ext
 * conserves linear and angular momentum exactly (F P^T is symmetric). Units SI; in 2D (plane
 * strain) forces and masses are per unit thickness. Pointers are borrowed unless noted. */
#ifndef FSI_TLSPH_H
#define FSI_TLSPH_H
#include "core/err.h"
#include "core/fields.h"
#include "core/types.h"
#include "core/halo.h"
#include "core/state.h"
#include "materials/material.h"

struct fsi_particles;

struct fsi_tlsph_params {
    int kernel;              /* enum fsi_kernel_kind */
    fsi_real dp;             /* lattice spacing [m] */
    fsi_real h;              /* smoothing length [m] (support 2h) */
    struct fsi_material mat; /* initialised material */
    fsi_real hourglass;      /* hourglass coefficient alpha (0 = off) */
    bool hourglass_energy;   /* the bond penalty's exact gradient (tlsph_hg_stress) instead of
                              * Ganzenmueller's central force */
    fsi_real av_alpha;       /* Monaghan artificial viscosity, linear term (0 = off) */
    fsi_real av_beta;        /* quadratic term */
    fsi_real crit_stretch;   /* bond breaks when |x_ij|/|X_ij| - 1 exceeds this (<= 0: never) */
    bool stress_points;      /* add stress points at the lattice cell centres (no fracture) */
    bool track_stretch;      /* measure the largest bond stretch even without fracture */
    bool quadratic;          /* quadratically complete gradient weights (tlsph_impl.h; not with
                              * stress points) instead of the first-order correction L g */
    fsi_real S0[9];          /* initial (pre-)stress, 2nd Piola-Kirchhoff, 3x3 [Pa] */
};

/* Statistics of the last stage calls; reduced by the caller. */
struct fsi_tlsph_stats {
    fsi_idx n_bad_det;      /* particles with det F <= 0 */
    fsi_idx first_bad;      /* index of the first of them (-1 if none) */
    fsi_idx n_broken_new;   /* bond ends broken in the last defgrad call: a pair counts once
                             * from each of its owned particles (twice on one rank; once on
                             * each rank when it spans two), so pairs = global sum / 2 */
    int64_t n_broken_total; /* bond ends broken since the start (the same counting) */
    fsi_real max_stretch;   /* largest bond stretch |x_ij|/|X_ij| - 1 of intact bonds */
};

/* Energies of the body [J, or J/m in 2D]. */
struct fsi_tlsph_energy {
    fsi_real kinetic, strain, hourglass;
};

typedef struct fsi_tlsph fsi_tlsph;

/** Build the model on @p ps (borrowed; positions x are the reference configuration and masses
 *  must be set). Registers the solid's fields, finds bonds, computes the correction. */
fsi_err fsi_tlsph_create(const struct fsi_tlsph_params *prm, struct fsi_particles *ps,
                         fsi_tlsph **out);
void fsi_tlsph_destroy(fsi_tlsph **t); /**< NULL-safe; sets *t = NULL. */

/** Stages 1+2: F from bonds (breaking overstretched bonds), then stress. */
fsi_err fsi_tlsph_compute_stress(fsi_tlsph *t);
/** Stage 3: accelerations a = f/m into the "acceleration" field, including the external force
 *  field "fext" [N] which the caller fills (it is not cleared here). */
fsi_err fsi_tlsph_compute_accel(fsi_tlsph *t);
/** Fill the output-only fields (displacement, Cauchy stress, von Mises, density, damage). */
fsi_err fsi_tlsph_compute_output(fsi_tlsph *t);

/** Largest stable time step estimate [s]: cfl * h / (c0 + max |v|), and the force criterion. */
fsi_real fsi_tlsph_stable_dt(const fsi_tlsph *t, fsi_real cfl);
/** The same step, and what sets it in *lim (NULL: not wanted). */
fsi_real fsi_tlsph_stable_dt_limit(const fsi_tlsph *t, fsi_real cfl, struct fsi_dt_limit *lim);
const struct fsi_tlsph_stats *fsi_tlsph_get_stats(const fsi_tlsph *t);
void fsi_tlsph_compute_energy(const fsi_tlsph *t, struct fsi_tlsph_energy *e);
/** Total number of bonds (each pair counted once) and mean bonds per particle. */
void fsi_tlsph_bond_counts(const fsi_tlsph *t, int64_t *n_pairs, fsi_real *mean_per_particle);
/** Measure the largest bond stretch every step (stats.max_stretch) even without fracture. */
void fsi_tlsph_set_track_stretch(fsi_tlsph *t, bool on);
/** True if particles i and j (owned indices) share an intact bond. */
bool fsi_tlsph_bonded(const fsi_tlsph *t, fsi_idx i, fsi_idx j);
/** The same for the partner of global id @p gid (a particle another rank owns). */
bool fsi_tlsph_bonded_gid(const fsi_tlsph *t, fsi_idx i, fsi_gid gid);
/** Intact bonds of particle i whose reference length is below @p r. */
fsi_idx fsi_tlsph_intact_within(const fsi_tlsph *t, fsi_idx i, fsi_real r);
/** Number of stress points (0 without). */
fsi_idx fsi_tlsph_stress_point_count(const fsi_tlsph *t);
/** Decomposed runs: @p h (borrowed) brings the ghosts' P L, F and failed flags before each force
 *  pass (and their quadratic fits, now and after bonds break); the caller keeps their x and v
 *  current. Bonds reach ghosts when ps holds them at create. Collective. */
fsi_err fsi_tlsph_set_halo(fsi_tlsph *t, fsi_halo *h);
/** After a restart has set the broken bonds: the quadratic fits they change. Collective. */
fsi_err fsi_tlsph_restored(fsi_tlsph *t);
/** Bytes held by the model (bonds and scratch), excluding the particle fields. */
size_t fsi_tlsph_bytes(const fsi_tlsph *t);
/** List the state a checkpoint must hold beyond the particle fields (core/state.h): broken
 *  bonds, intact counts, failed flags, the corrections (renormalised after breaks), the stress
 *  points' F, P and history, the fracture counters. Names start with @p prefix; @p set is the
 *  particle set's checkpoint name. The broken bonds are also listed as (gid, partner gid) pairs,
 *  gathered on restart, so that a restart on another rank count (another decomposition, other
 *  bond lists) breaks the same bonds; failed flags and corrections move with their particles. */
fsi_err fsi_tlsph_state(fsi_tlsph *t, const char *prefix, const char *set, struct fsi_state *s);

/* Field names registered by fsi_tlsph_create (besides the core ones; shared names in core/fields.h). */
#define FSI_TLSPH_F_REF FSI_FLD_REF        /* X, dim */
#define FSI_TLSPH_F_ACC FSI_FLD_ACC        /* dim */
#define FSI_TLSPH_F_FEXT FSI_FLD_FEXT      /* external force, dim */
#define FSI_TLSPH_F_VOL "volume0"          /* V0 */
#define FSI_TLSPH_F_DEFGRAD "defgrad"      /* F, dim*dim */
#define FSI_TLSPH_F_PK1 "pk1"              /* P in-plane, dim*dim */
#define FSI_TLSPH_F_HIST "plastic_history" /* FSI_MAT_NHIST */
#define FSI_TLSPH_F_DISP FSI_FLD_DISP      /* dim, output */
#define FSI_TLSPH_F_STRESS FSI_FLD_STRESS  /* Cauchy 3x3, output */
#define FSI_TLSPH_F_VM FSI_FLD_VM          /* output */
#define FSI_TLSPH_F_RHO FSI_FLD_DENSITY    /* output */
#define FSI_TLSPH_F_DAMAGE "damage"        /* output */

#endif /* FSI_TLSPH_H */
