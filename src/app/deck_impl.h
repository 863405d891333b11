/* SPDX-License-Identifier: MIT
 * app/deck_impl.h - the deck reader's pieces shared by deck*.c and the body kinds' readers
 * (body_<kind>.c): shapes, expressions, regions, particles from geometry, the solids' common
 * blocks. Every check that depends on the input reports file:line:col and key path. */
#ifndef FSI_DECK_IMPL_H
#define FSI_DECK_IMPL_H
#include "app/case.h"

#define FSI_NAME_CHARS "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-."
#ifndef FSI_DECK_MAX_POINTS
#define FSI_DECK_MAX_POINTS                                                                        \
    2e9 /* lattice points one body may scan, nodes of a generated mesh                             \
         * (the fuzz build lowers it) */
#endif

/* What a body kind allows of a shells packing (read_geometry). */
struct fsi_deck_shells {
    bool allowed;       /* shells are for tlsph_solid bodies */
    bool stress_points; /* the body has stress points (they need the lattice) */
    bool fracture;      /* the body breaks bonds (new faces are found by a lattice test) */
};

/* The settings every solid kind reads the same way (TLSPH's parameter names). */
struct fsi_deck_solid {
    struct fsi_material mat;
    fsi_real av_alpha, av_beta; /* Monaghan artificial viscosity */
    fsi_real crit_stretch;      /* fracture.critical_stretch */
    fsi_real S0[9];             /* initial.stress, 3x3 [Pa] */
};

fsi_err fsi_deck_shape(fsi_params *p, const fsi_pnode *node, int dim, bool region,
                       struct fsi_shape *s);
fsi_err fsi_deck_exprs(fsi_params *p, const fsi_pnode *map, const char *key, int dim, fsi_expr **e);
fsi_err fsi_deck_initial_velocity(fsi_params *p, const fsi_pnode *init, struct fsi_particles *ps);
fsi_err fsi_deck_region_ref(fsi_params *p, const fsi_pnode *map, const struct fsi_body *b,
                            bool optional, int *r);
bool fsi_deck_in_region(const struct fsi_body *b, int r, const fsi_real *X, int dim);
/** h_factor (h = h_factor dp) and kernel of a solid or fluid. */
fsi_err fsi_deck_smoothing(fsi_params *p, const fsi_pnode *node, struct fsi_body *b);
fsi_err fsi_deck_material(fsi_params *p, const fsi_pnode *body, struct fsi_material *mat);
/** The body's geometry list, its particles (mass rho0 dp^dim on the lattice, rho0 times the
 *  point's volume in shells) and the boundary flag. */
fsi_err fsi_deck_geometry(struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                          struct fsi_body *b, const struct fsi_deck_shells *sh);
/** A solid on several ranks: its part of the recursive bisection; with @p fixed_ghosts the
 *  partners of its particles in the reference configuration as ghosts and their halo plan. */
fsi_err fsi_deck_decompose_solid(struct fsi_case *c, struct fsi_body *b, bool fixed_ghosts,
                                  fsi_real margin);
/** viscosity {alpha, beta} and fracture {critical_stretch} of a solid. */
fsi_err fsi_deck_solid_damping(fsi_params *p, const fsi_pnode *node, struct fsi_deck_solid *sd);
/** regions: name -> shape over the body's particles (each selects one at least). */
fsi_err fsi_deck_regions(struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                         struct fsi_body *b);
/** A solid's regions, constraints, loads and initial stress (after its particles exist). */
fsi_err fsi_deck_solid_conditions(struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                                  struct fsi_body *b, struct fsi_deck_solid *sd);
/** A solid's initial velocity and perturbation (after its model exists). */
fsi_err fsi_deck_solid_initial(fsi_params *p, const fsi_pnode *node, struct fsi_body *b);
/** A solid model the deck's values could not build (@p e FSI_ERR_ARG): a deck error at the
 *  body's geometry with the model's reason. */
fsi_err fsi_deck_model_created(fsi_params *p, const fsi_pnode *node, const struct fsi_body *b,
                               fsi_err e);

/* The layers and their two-body rules (deck_layers.c). */
fsi_err fsi_deck_contact(struct fsi_case *c, fsi_params *p);
fsi_err fsi_deck_coupling(struct fsi_case *c, fsi_params *p, int fluid, struct fsi_particles **ws,
                          const fsi_real *gravity, fsi_real c0);
fsi_err fsi_deck_fluid_rules(struct fsi_case *c, fsi_params *p, int *wall);
fsi_err fsi_deck_coupling_rules(struct fsi_case *c, fsi_params *p);
fsi_err fsi_deck_overlaps(const struct fsi_case *c, fsi_params *p, const fsi_pnode *bodies);
fsi_err fsi_deck_probes(struct fsi_case *c, fsi_params *p);

#endif /* FSI_DECK_IMPL_H */
