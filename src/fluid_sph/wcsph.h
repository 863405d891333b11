/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph.h - updated-Lagrangian weakly-compressible SPH fluid with wall particles.
 *
 * Fluid particles carry mass, velocity and density; per call of fsi_wcsph_compute_rates the
 * model refreshes its Verlet neighbour lists (fluid-fluid, fluid-wall, wall-fluid CSR lists of
 * the pairs within (2 + skin) h, rebuilt once a particle has moved more than skin h / 2 since the
 * last build), evaluates the Tait EOS (wcsph_eos.h), extrapolates pressure, density and a no-slip
 * velocity onto the wall particles (Adami, Hu & Adams 2012), then computes on owned fluid particles
 *   drho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij  + delta h c0 sum_j psi_ij . grad_i W_ij V_j
 *   dv_i/dt   = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij + visc_i + g
 * (seed eqs. 8 and 10; delta-SPH of Molteni & Colagrossi 2009 with the Antuono et al. 2010
 * correction; Monaghan 1992 artificial viscosity Pi_ij; Morris et al. 1997 laminar viscosity).
 * The equations and defaults are in docs/fluid_sph.md. Wall particles are a separate set whose
 * positions, velocities ("velocity") and accelerations ("acceleration") the caller prescribes
 * (zero for a fixed wall); their mass must be rho0 V_w (V_w the wall particle's volume, dp^dim
 * on a lattice). The model integrates nothing: the caller advances x, v and rho from the rates.
 * Units SI; in 2D masses and energies are per unit thickness. Pointers are borrowed. */
#ifndef FSI_WCSPH_H
#define FSI_WCSPH_H
#include "core/err.h"
#include "core/fields.h"
#include "core/types.h"
#include "core/state.h"
#include <mpi.h>

struct fsi_particles; /* core/particles.h */
struct fsi_nlist;     /* core/nlist.h */

/* The artificial viscosity of the fluid-wall pairs: wall_av at fixed walls, solid_av at the
 * mirrors of coupled solids. */
enum fsi_wcsph_wall_av {
    FSI_WCSPH_WALL_AV_NO_SLIP = 0, /* against Adami's no-slip velocity 2 v_w - v~_f (default) */
    FSI_WCSPH_WALL_AV_SLIP = 1,    /* its wall-normal part only: no friction along the wall */
};

enum fsi_wcsph_delta_form {
    FSI_WCSPH_DELTA_ANTUONO = 0, /* MC term minus the renormalised density gradients (default) */
    FSI_WCSPH_DELTA_MOLTENI = 1, /* Molteni & Colagrossi 2009 term only */
};

struct fsi_wcsph_params {
    int kernel;          /* enum fsi_kernel_kind */
    fsi_real dp;         /* initial particle spacing [m] */
    fsi_real h;          /* smoothing length [m] (support 2h), >= dp/2 */
    fsi_real rho0;       /* reference density [kg/m^3], > 0 */
    fsi_real c0;         /* numerical sound speed [m/s], > 0 (>= 10 U_max) */
    fsi_real gamma;      /* Tait exponent, >= 1 (default 7) */
    fsi_real p_b;        /* background pressure [Pa], >= 0 (default 0) */
    fsi_real alpha;      /* Monaghan artificial viscosity, >= 0 (default 0.02) */
    int wall_av;         /* enum fsi_wcsph_wall_av: its form at fixed walls (default NO_SLIP) */
    int solid_av;        /* the same at the mirrors of coupled solids (coupling.tangential;
                          * default NO_SLIP); SLIP there also drops their Morris viscous term */
    fsi_real nu;         /* kinematic viscosity for the Morris term [m^2/s], >= 0 (0 = off) */
    fsi_real delta;      /* delta-SPH coefficient, >= 0 (default 0.1, 0 = off) */
    int delta_form;      /* enum fsi_wcsph_delta_form (default ANTUONO) */
    fsi_real gravity[3]; /* body acceleration [m/s^2] (first dim components used) */
    fsi_real cfl;        /* Courant number of the acoustic criterion, in (0, 1] (default 0.25) */
    int resort_every;    /* re-sort fluid particles by cell at the first list rebuild once N
                          * calls have passed since the last re-sort (default 20, 0 = never) */
    fsi_real skin;       /* Verlet skin in units of h, in [0, 10] (default 0.25): the lists hold
                          * the pairs within (2 + skin) h and are rebuilt once a particle (fluid or
                          * wall) has moved more than skin h / 2 since the last build (0: on any
                          * move); 0.2 .. 0.3 runs fastest on the 2D dam break, fluid_perf.md */
};

/* Statistics of the last fsi_wcsph_compute_rates call. */
struct fsi_wcsph_stats {
    fsi_idx n_coincident; /* fluid-fluid/fluid-wall entries with r < 1e-6 h (skipped) */
    fsi_idx n_bad;        /* fluid particles with a non-positive or non-finite density or rate */
    fsi_gid first_bad;    /* gid of the first of them (-1 if none) */
    int64_t n_ff, n_fw;   /* entries of the fluid-fluid and fluid-wall lists of the last build */
    int64_t n_calls;      /* calls since create */
    int64_t n_sorts;      /* re-sorts since create */
    int64_t n_builds;     /* neighbour-list builds since create */
};

/* Energies of the owned fluid [J, or J/m in 2D]. */
struct fsi_wcsph_energy {
    fsi_real kinetic;   /* sum 1/2 m |v|^2 */
    fsi_real potential; /* -sum m g . x */
    fsi_real internal;  /* sum m e(rho), e from fsi_wcsph_eos_energy (zero at rho0) */
};

/* Which neighbour list fsi_wcsph_get_nlist returns. */
enum fsi_wcsph_list {
    FSI_WCSPH_LIST_FF = 0, /* owned fluid -> fluid (owned + ghost), self excluded */
    FSI_WCSPH_LIST_FW = 1, /* owned fluid -> wall (owned + ghost) */
    FSI_WCSPH_LIST_WF = 2, /* owned wall -> fluid (owned + ghost) */
};

typedef struct fsi_wcsph fsi_wcsph; /* opaque; defined in wcsph_impl.h */

/** Fill @p p with the defaults: Wendland C2, gamma 7, p_b 0, alpha 0.02, nu 0, delta 0.1
 *  (Antuono), no gravity, cfl 0.25, resort every 20 calls, skin 0.25; dp, h, rho0, c0 = 0 (must
 *  be set). */
void fsi_wcsph_params_default(struct fsi_wcsph_params *p);

/** Build the model on the fluid set @p fluid and the wall set @p wall (NULL: none); both are
 *  borrowed and must outlive the model. Validates @p prm (FSI_ERR_ARG), registers the fields
 *  below; a "density" field the caller registered (and filled) before is kept, a new one is
 *  filled with rho0. Fluid and wall masses must be > 0. */
fsi_err fsi_wcsph_create(const struct fsi_wcsph_params *prm, struct fsi_particles *fluid,
                         struct fsi_particles *wall, fsi_wcsph **out);
void fsi_wcsph_destroy(fsi_wcsph **w); /**< NULL-safe; sets *w = NULL. */

/** Neighbour search, EOS, wall extrapolation and the rates "density_rate" [kg/m^3/s] and
 *  "acceleration" [m/s^2] of the owned fluid particles. The Verlet lists are rebuilt when a
 *  particle has moved more than skin h / 2 since their build or a set changed size; such a
 *  rebuild, once resort_every calls have passed since the last re-sort, first reorders the fluid
 *  set by cell (fsi_particles_permute: every registered field moves, gid is kept; data kept
 *  outside the set's registry must be re-associated through gid). Returns FSI_ERR_NUMERIC
 *  (first bad gid in the stats) on a non-positive or non-finite density or a non-finite rate. */
fsi_err fsi_wcsph_compute_rates(fsi_wcsph *w);

/** Split the model over the ranks of @p comm (borrowed, must outlive the model), before its first
 *  rate call, when every rank holds the whole fluid set and the first @p n_wall_whole particles
 *  of the wall set (as built from the deck; the wall particles after them are this rank's own,
 *  e.g. the coupling's mirrors of its solid particles, and stay). Each rank keeps a share; from then on, at every list rebuild (decided by all ranks together), the
 *  particles go to the rank whose region holds them (core/decomp.h), the regions are recut with
 *  each particle weighted by its neighbour count at the first rebuild and every
 *  @p rebalance_every rebuilds after it (0: never), and every rank receives as ghosts the other
 *  ranks' fluid and wall particles within the list radius (2 + skin) h of its region. Between
 *  rebuilds each rate call refreshes the ghosts' x, v and rho (walls: x, v, a), then their
 *  density gradients (delta-SPH) and the extrapolated wall state as they are computed; the
 *  fluid's force on ghost walls is summed into their owners. Rate calls, stable_dt's reduction
 *  by the caller, and bad-particle errors (the same on every rank) are then collective.
 *  Collective. */
fsi_err fsi_wcsph_decompose(fsi_wcsph *w, MPI_Comm comm, int rebalance_every,
                            fsi_idx n_wall_whole);

/** Stable step [s]: min(cfl h/(c0 + max|v|), 0.25 sqrt(h/max|a|), 0.125 h^2/nu), from the
 *  velocities and the accelerations of the last compute_rates call (local to this rank). */
fsi_real fsi_wcsph_stable_dt(const fsi_wcsph *w);
/** The same step, and what sets it in *lim (NULL: not wanted). */
fsi_real fsi_wcsph_stable_dt_limit(const fsi_wcsph *w, struct fsi_dt_limit *lim);

/** Pressure at point @p x [Pa]: Shepard-normalised kernel sum over the owned fluid particles
 *  within the support, sum p_j W_j V_j / sum W_j V_j with p_j from the EOS of the current
 *  density and V_j = m_j/rho_j; 0 if no fluid particle is within 2h. O(N) per call. */
fsi_real fsi_wcsph_probe_pressure(const fsi_wcsph *w, const fsi_real *x);
/** The two sums of fsi_wcsph_probe_pressure over the owned particles: @p sums[0] = sum p_j W_j V_j,
 *  @p sums[1] = sum W_j V_j (decomposed, the ranks' sums add up to the whole fluid's). */
void fsi_wcsph_probe_pressure_sums(const fsi_wcsph *w, const fsi_real *x, fsi_real *sums);

/* A pressure sensor's face on a wall surface: centre x, normal n into the fluid (made unit by
 * the functions), size = the disc's diameter (3D) or the segment's length (2D) [m]. */
struct fsi_wcsph_sensor {
    fsi_real x[3], n[3], size;
};
/** The sample points covering a sensor's face: *n per side at spacing size/n <= dp/4 (n >= 1);
 *  in 2D the midpoints of n equal parts of the segment, in 3D the centres of an n x n grid of
 *  squares over the disc's bounding square kept where they lie in the disc (equal areas).
 *  Returns the number of points. */
fsi_idx fsi_wcsph_sensor_samples(const fsi_wcsph *w, const struct fsi_wcsph_sensor *s, int *n);
/** A sensor's reading p = sums[0]/sums[1] [Pa]: over its sample points x_k and the owned fluid
 *  and owned wall particles b, sums[0] = sum_k sum_b p_b V_b W(x_k - x_b) and
 *  sums[1] = sum_k sum_b V_b W(x_k - x_b); fluid p_b from the EOS of the current density and
 *  V_b = m_b/rho_b, walls p_w as extrapolated by the last compute_rates call (p_b where dry) and
 *  V_w = m_w/rho0; a wall particle counts for the samples it faces (FSI_FLD_WALL_SIDE, as for the
 *  fluid). Decomposed, the ranks' sums add up. One pass over the particles; per particle within
 *  size/2 + 2h of the centre, the samples within its support. */
void fsi_wcsph_sensor_sums(const fsi_wcsph *w, const struct fsi_wcsph_sensor *s, fsi_real sums[2]);
/** Total mass of the owned fluid particles [kg, or kg/m in 2D]. */
fsi_real fsi_wcsph_total_mass(const fsi_wcsph *w);
/** Kinetic, potential and internal energy of the owned fluid particles. */
void fsi_wcsph_compute_energy(const fsi_wcsph *w, struct fsi_wcsph_energy *e);
/** Surge front: max over owned fluid particles of x . dir/|dir| [m]; @p dir NULL means the
 *  x axis. -HUGE_VAL if there is no fluid particle (or dir is zero). */
fsi_real fsi_wcsph_front(const fsi_wcsph *w, const fsi_real *dir);

const struct fsi_wcsph_stats *fsi_wcsph_get_stats(const fsi_wcsph *w);
const struct fsi_wcsph_params *fsi_wcsph_get_params(const fsi_wcsph *w);
/** One of the Verlet lists in use at the last compute_rates call (enum fsi_wcsph_list): the
 *  pairs within (2 + skin) h at their last build, in no particular order within a list (indices
 *  are local indices of the sets at that time), or NULL for an unknown id. */
const struct fsi_nlist *fsi_wcsph_get_nlist(const fsi_wcsph *w, int which);
/** Bytes held by the model (lists, grids), excluding the particle fields. */
size_t fsi_wcsph_bytes(const fsi_wcsph *w);
/** List the state a checkpoint must hold beyond the particle fields: the call and re-sort
 *  counters, the owned particles' Verlet build positions (the lists' contents depend on where
 *  they were built, so a restart rebuilds them from there) and, decomposed, the regions. Call
 *  after the first rate call, and on restart after the sets were read (fsi_checkpoint_get_set_moving
 *  may have changed the owned counts). Names start with @p prefix. */
fsi_err fsi_wcsph_state(fsi_wcsph *w, const char *prefix, struct fsi_state *s);
/** After the state listed by fsi_wcsph_state was read back: on the writer's rank count
 *  (@p redistributed false) rebuild the ghosts (decomposed: chosen at the build positions, as the
 *  checkpointed run chose them) and the neighbour lists from the restored build positions, so the
 *  next call sums every pair as the checkpointed run did; on another rank count (true) leave the
 *  next rate call to cut the regions afresh, migrate and build new lists (the same pairs, summed
 *  in another order). */
fsi_err fsi_wcsph_restore_lists(fsi_wcsph *w, bool redistributed);

/* Fields registered on the fluid set by fsi_wcsph_create (besides gid, x, v, m). */
#define FSI_WCSPH_F_RHO FSI_FLD_DENSITY         /* rho [kg/m^3], state */
#define FSI_WCSPH_F_P FSI_FLD_PRESSURE          /* p [Pa], from the EOS in compute_rates */
#define FSI_WCSPH_F_ACC FSI_FLD_ACC             /* dv/dt [m/s^2], dim */
#define FSI_WCSPH_F_DRHO "density_rate"        /* drho/dt [kg/m^3/s] */
#define FSI_WCSPH_F_GRADRHO "density_gradient" /* renormalised grad rho (delta-SPH), dim */
/* Fields registered on the wall set (besides gid, x, v = wall velocity, m = rho0 V_w). */
#define FSI_WCSPH_F_WALL_P FSI_FLD_PRESSURE           /* extrapolated p_w [Pa] */
#define FSI_WCSPH_F_WALL_RHO FSI_FLD_DENSITY          /* rho_w = EOS^-1(p_w) [kg/m^3] */
#define FSI_WCSPH_F_WALL_ACC FSI_FLD_ACC              /* a_w, caller-set [m/s^2], dim */
#define FSI_WCSPH_F_WALL_VEXT "velocity_extrapolated" /* 2 v_w - v~_f [m/s], dim */
/* Force the fluid exerts on each owned wall particle [N, or N/m in 2D], dim: minus the sum of the
 * fluid-wall pair forces m_i m*_w F_iw of the momentum equation, so that summed over the walls it
 * is exactly the reaction of the wall force on the fluid (written by compute_rates). */
#define FSI_WCSPH_F_WALL_FORCE FSI_FLD_FLUID_FORCE

#endif /* FSI_WCSPH_H */
