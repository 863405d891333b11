/* SPDX-License-Identifier: MIT
 * coupling/coupling.h - fluid-structure coupling of a WCSPH fluid with TLSPH solids.
 *
 * Method `wall` (docs/coupling.md): every particle of a coupled solid is mirrored
 * as a moving wall particle of the fluid (fluid_sph/wcsph.h, Adami, Hu & Adams 2012: pressure
 * extrapolated from the fluid, no-slip velocity, the wall's acceleration in the pressure term),
 * with the mass rho0_f V_s (V_s = m_s/rho0_s, the solid particle's reference volume). The fluid
 * model writes the force the fluid exerts on each wall particle ("fluid_force", minus the sum of
 * the fluid-wall pair forces), and the coupling hands it to the solid particle the mirror stands
 * for: action equals reaction pair by pair, so the force on the solids and the force on the fluid
 * from the coupled walls sum to zero to round-off.
 *
 * Multirate (the solid's sound speed is often 10-100x the fluid's numerical one): the solids take
 * k substeps of their own leapfrog inside each fluid step with the fluid force frozen; the fluid's
 * mid-step rate evaluation sees the solids at the average of their start and end positions
 * (velocity (x1 - x0)/dt, acceleration (v1 - v0)/dt), and its end-of-step one at their current
 * state. The mirrors occupy [first, first + n) of the wall set, after the tank's own walls.
 *
 * Method `pinball` (docs/coupling.md): the solids are mirrored as in method wall (the fluid's
 * kernel is complete at the solid and the pressure load is the mirrors'), and besides, every
 * fluid particle and every boundary particle of a coupled solid (contact/contact.h) is a pinball
 * of radius radius_factor times its spacing in a contact layer of the coupling's own: after the
 * fluid's velocity correction, with the solids at the end of their substeps, impulses
 * lambda_k >= 0 along the line of centres make the predicted gap of every fluid-solid pair
 * non-negative, g_k + dt/2 (v_f - v_s) . n_k >= 0 (the fluid then drifts half a step), and act
 * on both particles at once (fsi_coupling_constrain), the solid particle's mass in the solve:
 * no fluid particle gets closer to a solid boundary particle than the sum of their radii, and
 * momentum is exchanged exactly. Both methods run decomposed (fsi_coupling_decompose; the
 * layer's pairs across ranks through its ghost pinballs). Pointers are borrowed. */
#ifndef FSI_COUPLING_H
#define FSI_COUPLING_H
#include "core/err.h"
#include "core/fields.h"
#include "core/types.h"
#include "core/state.h"

#include <mpi.h>
#include <stdbool.h>
#include <stdint.h>

struct fsi_particles; /* core/particles.h */
struct fsi_nlist;     /* core/nlist.h */
struct fsi_contact_stats; /* contact/contact.h */

enum fsi_coupling_method {
    FSI_COUPLING_WALL = 0,    /* solid particles as moving Adami wall particles of the fluid */
    FSI_COUPLING_PINBALL = 1, /* fluid-solid pinball pairs with Lagrange multipliers */
};

enum fsi_coupling_tangential {
    FSI_COUPLING_NO_SLIP = 0, /* the mirrors' viscous terms against the no-slip velocity */
    FSI_COUPLING_SLIP = 1,    /* the artificial viscosity along their normal only, no Morris term */
};

struct fsi_coupling_params {
    int method;      /* enum fsi_coupling_method */
    int substeps;    /* solid substeps per fluid step: 0 = automatic (ceil(dt_f/dt_s)), 1 = single
                      * rate (one step of min(dt_f, dt_s) for both), k >= 2 fixed */
    int max_substeps; /* cap of the automatic choice (default 1000) */
    fsi_real impedance; /* factor of the fluid's acoustic impedance in the substep response
                         * (default 0 = off; see fsi_coupling_add_force) */
    fsi_real radius_factor; /* pinball: each pinball's radius / its body's spacing (default 0.25:
                             * a fluid particle is held off a solid boundary particle at half the
                             * mean spacing, where the mirrors' pressure keeps it at one) */
    int tangential; /* enum fsi_coupling_tangential: the fluid's tangential exchange with the
                     * mirrors (default NO_SLIP), set on the fluid model by its body
                     * (fsi_wcsph_params.solid_av) */
    bool predict; /* the substeps hold the force extrapolated to the step's middle, 1.5 F_n -
                   * 0.5 F_n-1, instead of the last gather's F_n (see fsi_coupling_add_force) */
    bool wall_acceleration; /* the mirrors carry the solid's mean acceleration into the wall
                             * pressure (default false: see below) */
    fsi_real gravity[3]; /* the fluid's body acceleration (its model's), for the force balance
                          * (fsi_coupling_stats.balance); default 0 */
};

/* Statistics of the last fsi_coupling_gather call. */
struct fsi_coupling_stats {
    fsi_real force[3];     /* total force of the fluid on the coupled solids [N or N/m] */
    fsi_real min_gap;      /* smallest distance from a fluid particle to a mirror, / solid dp */
    fsi_real min_gap_interior; /* the same to a mirror of an interior solid particle (one that
                                * is not flagged "boundary"): below about 1, a fluid particle
                                * is inside the body beyond its surface layer */
    fsi_idx n_loaded;      /* solid particles with a non-zero fluid force */
    /* the smallest min_gap and min_gap_interior over every gather since the last
     * fsi_coupling_reset_window (so that a probe row covers every step since the previous row) */
    fsi_real window_gap, window_gap_interior;
    /* pinball: fluid-solid pairs the multipliers held at the last constraint (over all ranks),
     * and the most since fsi_coupling_reset_window */
    fsi_idx n_pinned, window_pinned;
    /* action = reaction, measured at every gather: |F_sf + F_fs| / S, F_sf the force the solids
     * are handed, F_fs the force of the solids on the fluid, S the sum of the magnitudes that
     * make them up. Wall method: F_fs = sum over the fluid of m (a - g) plus the tank walls'
     * share (sum of their "fluid_force"; the fluid's own pairs cancel), so the fluid model's
     * pair reactions, the hand-over to the solids and, decomposed, its transfer between the
     * ranks are all in it; S = sum of m |a - g| and of every wall's |fluid_force|. Pinball:
     * the multipliers' forces (coupling_force) on both sides are added to F_fs and F_sf and
     * their magnitudes to S. Round-off (about 1e-15) when the exchange is exact;
     * window_balance is the largest since fsi_coupling_reset_window. The substeps' impedance
     * term (fsi_coupling_add_force) and the predicted hold's extrapolation are not in F_sf:
     * the first is a damping about the fluid step's mean velocity whose impulses telescope
     * (bounded by Z A times one step's change of displacement), the second differs from the
     * evaluated force by half its change over a step, whose sum telescopes too. */
    fsi_real balance, window_balance;
};

typedef struct fsi_coupling fsi_coupling; /* opaque */

void fsi_coupling_params_default(struct fsi_coupling_params *p); /**< wall, automatic, 1000. */

/** A coupling whose mirrors go to the wall set @p walls (the fluid's wall set, which it must be
 *  created with after the solids are added); @p rho0_fluid, @p c0_fluid the fluid's reference
 *  density and sound speed. */
fsi_err fsi_coupling_create(const struct fsi_coupling_params *prm, struct fsi_particles *walls,
                            fsi_real rho0_fluid, fsi_real c0_fluid, fsi_coupling **out);
void fsi_coupling_destroy(fsi_coupling **cp); /**< NULL-safe; sets *cp = NULL. */

/** The fluid set of the coupling (pinball: every particle a pinball of radius radius_factor
 *  @p dp). Call before adding the solids. */
fsi_err fsi_coupling_add_fluid(fsi_coupling *cp, struct fsi_particles *fluid, fsi_real dp);

/** Mirror every owned particle of the solid set @p solid (reference density @p rho0_solid, its
 *  particle spacing @p dp) as wall particles appended to the wall set; @p id receives the solid's
 *  index in the coupling. An int field "boundary" on the solid (non-zero: surface particle) marks
 *  the particles left out of min_gap_interior (without it every particle counts as interior);
 *  @p rigid (per particle, may be NULL) marks particles of prescribed velocity (infinite mass in
 *  the pinball solve). The solid set must not be reordered afterwards (TLSPH never is). */
fsi_err fsi_coupling_add_solid(fsi_coupling *cp, struct fsi_particles *solid, fsi_real rho0_solid,
                               fsi_real dp, const uint8_t *rigid, int *id);

/** Save the solids' positions and velocities at the start of a fluid step. */
void fsi_coupling_begin(fsi_coupling *cp);
/** Pinball method: with the fluid's velocities at the step's end and its positions @p drift
 *  before the end of its motion (the predictor-corrector: at mid-step, drift dt/2 to come;
 *  MRIStep: at the step's end, drift dt over the next step), and the solids at the step's end,
 *  apply the multipliers' impulses to the fluid's and the solids' velocities (equal and
 *  opposite), reported as forces over @p dt. A no-op for the wall method. */
fsi_err fsi_coupling_constrain(fsi_coupling *cp, fsi_real drift, fsi_real dt);
/** Mirrors to the solids over the fluid step of length @p dt they took since fsi_coupling_begin:
 *  positions x0 + frac (x - x0) (frac 0.5: mid-step, 1: now), velocities the step's mean
 *  (x - x0)/dt, so that the fluid never samples the solids' own fast vibration; accelerations
 *  (v - v0)/dt with wall_acceleration, else 0; @p dt = 0: the current positions and velocities.
 *  Why no acceleration by default: Adami's wall pressure p_w = ... + rho_f (g - a_w) . r_wf makes
 *  the held fluid force answer the solid's own acceleration one step late with an added mass of
 *  the order of rho_f h per unit area, more than a rubber gate's particle layer (rho_s dp): the
 *  explicit loop then has a gain above 1 and diverges within 2 ms (docs/coupling.md). Left out, p_w misses rho_f a_w . r, about 1 % of the gate's load. */
fsi_err fsi_coupling_sync(fsi_coupling *cp, fsi_real dt, fsi_real frac);
/** Take the wall set's "fluid_force" of the mirrors as the solids' coupling force (held until
 *  the next gather) and fill the statistics (pinball: the total force adds the last
 *  constraint's, already in the solids' velocities, so not held); the gap is measured over the
 *  fluid-wall list @p fw (the fluid model's, fsi_wcsph_get_nlist) with the fluid positions
 *  @p xf (NULL @p fw: no gap). */
fsi_err fsi_coupling_gather(fsi_coupling *cp, const fsi_real *xf, const struct fsi_nlist *fw);
/** The force of the last gather on solid @p id's particles [N], dim per particle (borrowed). */
const fsi_real *fsi_coupling_force(const fsi_coupling *cp, int id);
/** Restart the window of window_gap and window_gap_interior. */
void fsi_coupling_reset_window(fsi_coupling *cp);
/** List the state a checkpoint must hold: each solid's held force (and the one before, with
 *  predict), impedance terms, the velocity the fluid saw, the step-start state, and the window
 *  minima. Names start with
 *  @p prefix. */
fsi_err fsi_coupling_state(fsi_coupling *cp, const char *prefix, struct fsi_state *s);
/** The checkpoint name of solid @p id's particle set: its per-particle state (held force, step
 *  start, impedance terms) is then listed per particle and follows the particles to their new
 *  owners on a restart on another rank count (without a name it is rank-local). */
fsi_err fsi_coupling_name_solid(fsi_coupling *cp, int id, const char *name);
/** After a checkpoint was read: the mirror plans are rebuilt at the next sync. */
void fsi_coupling_restored(fsi_coupling *cp);
/** Add the coupling force of solid @p id at its current velocities to its external force array
 *  @p fext (dim per particle): the force of the last gather, plus the fluid's acoustic response
 *  to the solid's velocity change since then,
 *    F_i = F_i(gather) - Z A_i ((v_i - vbar_i) . n_i) n_i,   Z = impedance rho0_f c0_f,
 *  n_i = F_i/|F_i| and A_i = |F_i|/p_i (p_i the mirror's extrapolated pressure, A_i <= 2 dp^(dim-1);
 *  none where p_i <= 0), vbar_i the velocity the fluid saw. A wall moving into the fluid at u
 *  raises its pressure by rho c u at once; the held force only answers one fluid step later, and
 *  that lag drives particle-scale oscillations of the solid (negative damping of about 0.16 Z A
 *  at the fluid's Courant number 0.25) unless the response is applied in the substeps.
 *  With predict the held force is 1.5 F_n - 0.5 F_n-1 (F_n-1 the gather before; the first
 *  gather takes F_n-1 = F_n): the force at the middle of the step the substeps span, not at
 *  its start, which takes the lag's negative damping away (docs/coupling.md). */
void fsi_coupling_add_force(const fsi_coupling *cp, int id, fsi_real *fext);

/** Decomposed runs (either method; the fluid decomposed with fsi_wcsph_decompose, the solids by
 *  TLSPH's fixed bisection): the solid particles stay with their owners, whose rank for each gid
 *  of solid k is @p owners[k][gid] (borrowed); the mirrors move with the fluid's wall set, and
 *  every sync and gather first rebuilds the plans between the two when *@p wall_builds (the
 *  fluid's list-build counter, borrowed) has changed since. Sync then sends x, x0, v, v0 of each
 *  solid particle to its mirror's rank; gather sends the mirror's force, velocity and pressure
 *  back, and sums the statistics over the ranks. Sync and gather become collective. */
fsi_err fsi_coupling_decompose(fsi_coupling *cp, MPI_Comm comm, const int64_t *wall_builds,
                               const int32_t *const *owners);

/** Solid substeps and their length for a fluid step: from the stable steps @p dt_fluid and
 *  @p dt_solid, returns k and sets *dt to the fluid step (k substeps of *dt / k each). */
int fsi_coupling_substeps(const fsi_coupling *cp, fsi_real dt_fluid, fsi_real dt_solid,
                          fsi_real *dt);

const struct fsi_coupling_stats *fsi_coupling_get_stats(const fsi_coupling *cp);
const struct fsi_coupling_params *fsi_coupling_get_params(const fsi_coupling *cp);
/** The first wall index and the count of the mirrors of solid @p id. */
void fsi_coupling_mirrors(const fsi_coupling *cp, int id, fsi_idx *first, fsi_idx *n);

/** Pinball method: the statistics of its contact layer (pairs, iterations, residual). */
const struct fsi_contact_stats *fsi_coupling_contact_stats(const fsi_coupling *cp);

/* The per-particle force field of the pinball method's contact layer (fluid and solids). */
#define FSI_COUPLING_F_FORCE "coupling_force"
/* Wall-set fields the wall method registers: 1 + the solid a mirror stands for (0: a tank wall),
 * and 1 where its solid particle is interior (not flagged "boundary") */
#define FSI_COUPLING_F_SOLID FSI_FLD_WALL_SOLID
#define FSI_COUPLING_F_INTERIOR "coupling_interior"

#endif /* FSI_COUPLING_H */
