/* SPDX-License-Identifier: MIT
 * app/case.h - a run as read from the deck: bodies with their particles, regions, constraints,
 * loads and initial state; solver and output settings; probes. Built by deck.c, advanced by
 * driver.c. */
#ifndef FSI_CASE_H
#define FSI_CASE_H
#include "core/expr.h"
#include "core/geometry.h"
#include "core/halo.h"
#include "contact/contact.h"
#include "coupling/coupling.h"
#include "core/particles.h"
#include "io/params.h"
#include "solid_ulsph/ulsph.h"
#include "fluid_sph/wcsph.h"
#include "solid_tlsph/tlsph.h"

#define FSI_NAME 64

enum fsi_body_kind { FSI_BODY_TLSPH = 0, FSI_BODY_FLUID = 1, FSI_BODY_WALL = 2, FSI_BODY_UL = 3 };
enum fsi_integrator { FSI_INT_LEAPFROG = 0, FSI_INT_ARKODE_ERK = 1, FSI_INT_ARKODE_MRI = 2 };
enum fsi_load_kind { FSI_LOAD_TRACTION = 0, FSI_LOAD_FORCE = 1, FSI_LOAD_BODY = 2 };
enum fsi_probe_kind {
    FSI_PROBE_POINT = 0, /* particle nearest a point: position/displacement/velocity */
    FSI_PROBE_ENERGY,    /* kinetic, strain, hourglass, external work, total */
    FSI_PROBE_REACTION,  /* force the constraints of a region exert */
    FSI_PROBE_BONDS,     /* broken bonds and largest stretch */
    FSI_PROBE_MOMENTUM,  /* linear and angular momentum */
    FSI_PROBE_STRESS,    /* Cauchy stress of the particle nearest a point */
    FSI_PROBE_PRESSURE,  /* fluid: kernel-interpolated pressure at a point */
    FSI_PROBE_FRONT,     /* fluid: largest x . dir over the fluid particles (surge front) */
    FSI_PROBE_MASS,      /* fluid: total mass */
    FSI_PROBE_CONTACT,   /* contact layer: active pairs, force of the planes, penetration, work */
    FSI_PROBE_COUPLING,  /* fluid-structure coupling: force on the solids, fluid-solid gap */
};
enum fsi_point_quantity { FSI_Q_DISPLACEMENT = 0, FSI_Q_VELOCITY, FSI_Q_POSITION };

struct fsi_region {
    char name[FSI_NAME];
    struct fsi_shape shape;
};

struct fsi_constraint {
    int region;                /* index into the body's regions */
    int fixed[FSI_MAXDIM];     /* component held at zero velocity */
    fsi_expr *vel[FSI_MAXDIM]; /* prescribed velocity component v(t) or NULL */
};

struct fsi_load {
    int region;                 /* -1: whole body */
    int kind;                   /* enum fsi_load_kind */
    fsi_real value[FSI_MAXDIM]; /* traction [Pa], total force [N], or acceleration [m/s^2] */
    fsi_expr *ramp;             /* factor of t (NULL = 1) */
    fsi_idx count;              /* particles in the region */
};

struct fsi_body {
    char name[FSI_NAME];
    int id, kind;  /* enum fsi_body_kind */
    fsi_real dp;   /* lattice spacing [m] */
    fsi_real rho0; /* reference density [kg/m^3] (walls: that of the fluid they bound) */
    fsi_real h;    /* smoothing length [m] (solids and fluids) */
    int kernel;    /* enum fsi_kernel_kind (solids and fluids) */
    struct fsi_particles *ps;
    fsi_tlsph *tl; /* TLSPH solids */
    struct fsi_tlsph_params tp; /* solids (TLSPH and UL): the deck's solid settings */
    fsi_ulsph *ul;              /* classic UL solids */
    struct fsi_ulsph_params up;
    fsi_wcsph *wc; /* fluids */
    struct fsi_wcsph_params wp;
    int wall;         /* fluids: index of the wall body (-1: none) */
    int contact_id;   /* index in the contact layer (-1: not in contact) */
    int coupling_id;  /* index in the fluid-structure coupling (-1: not coupled) */
    int f_v0, f_rho0; /* fluids: step-start copies for the predictor-corrector */
    int f_body, f_boundary;
    int packing; /* enum fsi_packing: lattice, or shells (one sphere or disc, body-fitted) */
    int n_regions;
    struct fsi_region *regions;
    int n_constraints;
    struct fsi_constraint *constraints;
    int n_loads;
    struct fsi_load *loads;
    /* per particle: constraint index + 1 per component (0 = free) */
    int32_t *cons;
    fsi_real *reaction; /* per particle, dim: force the constraints applied [N] */
    fsi_real ext_work;  /* work of loads, gravity and constraints so far [J] */
    fsi_halo *halo;     /* TLSPH on several ranks: the ghost exchange (NULL on one rank) */
    int32_t *gid_owner; /* TLSPH on several ranks: the rank owning each gid (the coupling's map) */
};

/** A solid body: TLSPH or classic updated-Lagrangian (they share loads, constraints, probes). */
static inline bool fsi_body_is_solid(const struct fsi_body *b)
{
    return b->kind == FSI_BODY_TLSPH || b->kind == FSI_BODY_UL;
}

struct fsi_probe {
    char name[FSI_NAME];
    int kind, body, region, quantity;
    fsi_real point[FSI_MAXDIM]; /* point probes; the direction for front probes */
    fsi_idx particle;           /* nearest particle (point probes) */
};

struct fsi_case {
    char deck[4096];
    int rank, nranks; /* this process in MPI_COMM_WORLD (0 and 1 when MPI is not running) */
    int dim;
    char title[256];
    fsi_real gravity[FSI_MAXDIM];
    int n_bodies;
    struct fsi_body *bodies;
    struct {
        fsi_real end_time, cfl, dt, rtol, atol;
        int integrator, order;
        long max_steps;
        int rebalance_every; /* decomposed fluids: recut the regions every N list builds */
    } solver;
    struct {
        fsi_real snapshot_interval, probe_interval;
        char base[FSI_NAME];
        int snapshots;
        int checkpoint_steps;      /* a checkpoint every this many steps (0: none) */
        fsi_real checkpoint_wall;  /* and every this many wall-clock seconds (0: none) */
        int checkpoint_keep;       /* checkpoints kept on disk (older ones removed) */
    } output;
    int n_probes;
    struct fsi_probe *probes;
    fsi_contact *contact; /* NULL without a contact block */
    fsi_coupling *coupling; /* NULL without a coupling block */
    struct fsi_particles *coupling_walls; /* the fluid's wall set when no wall body (owned) */
    int fluid_body;                       /* the coupled fluid body (-1: none) */
    fsi_params *params; /* kept to write the resolved deck */
};

/** Read @p deck with the overrides @p sets[0..nsets), validate everything, build bodies. On any
 *  deck error returns FSI_ERR_CONFIG (message starts with file:line:col). Writes nothing. */
fsi_err fsi_case_create(const char *deck, int nsets, char *const *sets, struct fsi_case **out);
void fsi_case_destroy(struct fsi_case **c);
/** Particles in all bodies, owned on all ranks (collective when decomposed). */
fsi_idx fsi_case_particles(const struct fsi_case *c);
/** Smallest stable dt over bodies (solver.dt when set). */
fsi_real fsi_case_stable_dt(const struct fsi_case *c);
/** The same, and separately the smallest over the solids and over the fluids (INFINITY: none;
 *  both solver.dt when set). */
fsi_real fsi_case_stable_dt_parts(const struct fsi_case *c, fsi_real *dt_solid,
                                  fsi_real *dt_fluid);

#endif /* FSI_CASE_H */
