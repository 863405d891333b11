/* SPDX-License-Identifier: MIT
 * app/body.h - a body of a case and the method table of its kind.
 *
 * A body is a particle set (a solid's particles, a fluid's, a wall's; a finite-element body's
 * nodes) with the bookkeeping every kind shares (regions, constraints, loads, the contact and
 * coupling indices) and a kind: one `struct fsi_body_ops` in one body_<kind>.c, which reads its
 * deck block, builds and frees its model, and answers the integrators, probes, snapshots,
 * checkpoints and `sphfsi check`. The driver loops over bodies and calls what the table holds;
 * it never asks what kind a body is. A NULL entry means the body takes no part in that stage.
 *
 * Time integration splits the bodies into two partitions: the fast one (solids: forces, then
 * kick-drift-kick leapfrog substeps) and the slow one (fluids: rates, then the symplectic
 * predictor-corrector). A kind fills the entries of its partition; walls fill neither. */
#ifndef FSI_APP_BODY_H
#define FSI_APP_BODY_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "contact/contact.h"
#include "core/expr.h"
#include "core/geometry.h"
#include "core/halo.h"
#include "core/nlist.h"
#include "core/particles.h"
#include "core/state.h"
#include "io/checkpoint.h"
#include "io/params.h"
#include "io/snapshot.h"
#include "materials/material.h"

#define FSI_NAME 64
#define FSI_STATE_FIELDS 4 /* most fields a body integrates (x, v, rho; room for rotations) */

struct fsi_case;
struct fsi_body;
struct fsi_probe;

/* What a body keeps between force evaluations (an integrator that evaluates forces at trial
 * stages it may reject takes only bodies up to its level). */
enum fsi_body_memory {
    FSI_MEM_NONE = 0, /* forces are a function of x, v and t alone */
    FSI_MEM_HISTORY,  /* history committed at every evaluation (fracture, plasticity) */
    FSI_MEM_STATE,    /* a state of its own advanced with the step (density, stress rates) */
};

enum fsi_load_kind { FSI_LOAD_TRACTION = 0, FSI_LOAD_FORCE = 1, FSI_LOAD_BODY = 2 };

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

/* What a force or rate evaluation needs of the run. */
struct fsi_stage {
    struct fsi_case *c;
    fsi_real t;         /* time of the evaluation [s] */
    fsi_real dt;        /* the step just taken (0: none; constraints differentiate over it) */
    bool first;         /* no solid step taken yet (a state that advances with dt stays put) */
    long step;          /* the run's step, for messages */
    bool hold_coupling; /* add the fluid's held coupling force to the solids' external force */
    /* MRIStep: add m r_v(t) of the slow partition's forcing to @p f (NULL: none) */
    void (*forcing)(void *ctx, const struct fsi_body *b, fsi_real t, fsi_real *f);
    void *forcing_ctx;
};

/* The fields of a body's integrated state and of their rates (SUNDIALS' layout, app/state_vec). */
struct fsi_body_state {
    int n;                       /* fields (0: the body is not integrated) */
    int field[FSI_STATE_FIELDS]; /* particle field of each state component */
    int rate[FSI_STATE_FIELDS];  /* particle field of its time derivative */
    int ncomp[FSI_STATE_FIELDS]; /* components per particle */
};

struct fsi_body_ops {
    const char *kind; /* the deck's `kind:` value */
    bool meshed;      /* a mesh, not a lattice: no `spacing` key (dp = its shortest edge) */
    int min_layers;   /* particles through its thinnest extent at which bending is validated
                       * (sphfsi check warns below it); 0: no such validation */
    /* --- deck --- */
    /** Read and validate the body's block (name, kind and spacing are read) and build its
     *  particles and model; deck errors located by @p p. */
    fsi_err (*read)(struct fsi_case *c, fsi_params *p, const fsi_pnode *node, struct fsi_body *b);
    /** Once every body is read: join the others it works with (a fluid takes its walls). */
    fsi_err (*connect)(struct fsi_case *c, fsi_params *p, struct fsi_body *b);
    /** Once the deck is read, on several ranks: spread the body over them. */
    fsi_err (*distribute)(struct fsi_case *c, struct fsi_body *b);
    void (*destroy)(struct fsi_body *b); /* its model and kind data (not the shared parts) */
    unsigned probes; /* the body probes it answers: 1u << enum fsi_probe_kind (app/case.h) */
    int (*memory)(const struct fsi_body *b); /* enum fsi_body_memory (NULL: none) */
    /* --- time step --- */
    /** Lower *dt_fast (fast partition) or *dt_slow by the body's stable step at @p cfl; @p lim
     *  (NULL: not wanted) receives what sets the body's own step. */
    void (*stable_dt)(const struct fsi_body *b, fsi_real cfl, fsi_real *dt_fast, fsi_real *dt_slow,
                      struct fsi_dt_limit *lim);
    /* --- fast partition: forces and leapfrog --- */
    void (*constrain)(struct fsi_body *b, fsi_real t); /* prescribed velocities at t */
    fsi_err (*forces)(struct fsi_body *b, const struct fsi_stage *s);
    /** v += h/2 a, then the prescribed velocities at @p t_after; @p work: first add the half
     *  step's external work with the velocities before the kick. */
    void (*kick)(struct fsi_body *b, fsi_real h, fsi_real t_after, bool work);
    void (*drift)(struct fsi_body *b, fsi_real h);    /* x += h v, and the half step's work */
    void (*add_work)(struct fsi_body *b, fsi_real h); /* ext_work += h P (ARKODE) */
    /* --- slow partition: rates and predictor-corrector --- */
    fsi_err (*rates)(struct fsi_body *b, const struct fsi_stage *s);
    void (*predict)(struct fsi_body *b, fsi_real dt);
    void (*correct)(struct fsi_body *b, fsi_real dt);
    void (*finish)(struct fsi_body *b, fsi_real dt);
    /* --- SUNDIALS: the integrated fields --- */
    void (*state)(const struct fsi_body *b, struct fsi_body_state *st);
    /* --- output and probes --- */
    fsi_err (*output)(struct fsi_body *b); /* refresh the output-only fields */
    /** Energy probe: column names (when @p cols) and values (when @p val); returns the count. */
    int (*energy)(const struct fsi_body *b, char (*cols)[16], fsi_real *val);
    void (*bonds)(const struct fsi_body *b, fsi_real val[2]); /* broken, largest stretch */
    void (*track_stretch)(struct fsi_body *b);                /* a bonds probe watches it */
    void (*pressure_sums)(const struct fsi_body *b, const fsi_real *pt, fsi_real sums[2]);
    /** Sensor probe: the two sums of its reading (fluid_sph/wcsph.h fsi_wcsph_sensor_sums). */
    void (*sensor_sums)(const struct fsi_body *b, const struct fsi_probe *pr, fsi_real sums[2]);
    /** Force probe: the fluid's force on the body's owned particles in the probe's box and its
     *  moment about the probe's point (this rank's share); returns the count. */
    int (*fluid_force)(const struct fsi_body *b, const struct fsi_probe *pr, fsi_real *val);
    fsi_real (*front)(const struct fsi_body *b, const fsi_real *dir);
    fsi_real (*mass)(const struct fsi_body *b);
    /* --- checkpoints --- */
    fsi_err (*restore_set)(struct fsi_body *b, fsi_checkpoint *ck); /* its particles */
    fsi_err (*checkpoint)(struct fsi_body *b, struct fsi_state *s); /* its model's state */
    fsi_err (*restored)(struct fsi_body *b, bool redistributed);
    /* --- sphfsi check --- */
    void (*describe)(const struct fsi_body *b, const struct fsi_case *c, FILE *f);
    size_t (*bytes)(const struct fsi_body *b);
    fsi_real (*bonds_per_particle)(const struct fsi_body *b); /* reference bonds (the summary) */
    /* --- layers --- */
    /** Contact: the body's bonds, so that bonded neighbours do not touch (self-contact). */
    fsi_err (*contact_join)(struct fsi_body *b, fsi_contact *ct, int id, bool self);
    /** Coupling: the fluid-wall pair list the coupling gathers the solids' load from. */
    const struct fsi_nlist *(*wall_pairs)(const struct fsi_body *b);
    /** Coupling by wall particles: the set that stands for the body among the fluid's walls,
     *  built for a fluid of spacing @p dp, density @p rho0 and kernel support @p support
     *  (borrowed; NULL entry: the body's own particles are mirrored). */
    fsi_err (*coupling_skin)(struct fsi_body *b, fsi_real dp, fsi_real rho0, fsi_real support,
                             struct fsi_particles **skin);
    /** Meshed bodies: a probe's site at its point (interpolation weights of a point probe, the
     *  element of a section probe, the face of a gauge), or a deck error message in @p why. */
    fsi_err (*probe_setup)(const struct fsi_body *b, struct fsi_probe *pr, char *why, size_t n);
    /** The values of a section or gauge probe (returns their count). */
    int (*probe_values)(const struct fsi_body *b, const struct fsi_probe *pr, fsi_real *val);
    /** Finite elements: the cells over the nodes (output topology and faces carrying
     *  pinballs); NULL for particle bodies. */
    const struct fsi_snapshot_mesh *(*mesh)(struct fsi_body *b);
};

struct fsi_body {
    char name[FSI_NAME];
    int id;
    const struct fsi_body_ops *ops;
    void *impl;    /* the kind's own data (body_<kind>.c) */
    fsi_real dp;   /* lattice spacing [m] */
    fsi_real rho0; /* reference density [kg/m^3] (walls: that of the fluid they bound) */
    fsi_real h;    /* smoothing length [m] (solids and fluids) */
    int kernel;    /* enum fsi_kernel_kind (solids and fluids) */
    const struct fsi_material *mat; /* solids: their material (NULL otherwise) */
    struct fsi_particles *ps;
    int contact_id;  /* index in the contact layer (-1: not in contact) */
    int coupling_id; /* index in the fluid-structure coupling (-1: not coupled) */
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
    fsi_halo *halo;     /* on several ranks, fixed ghosts: the ghost exchange (NULL otherwise) */
    int32_t *gid_owner; /* solids on several ranks: the rank owning each gid (the coupling's map) */
};

/** The kinds, in the order of the deck's `kind:` names; NULL-terminated. */
extern const struct fsi_body_ops *const fsi_body_kinds[];
extern const struct fsi_body_ops fsi_body_tlsph_ops, fsi_body_ulsph_ops, fsi_body_fluid_ops,
    fsi_body_wall_ops, fsi_body_fe_ops;

#endif /* FSI_APP_BODY_H */
