/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/fe_test.h - what the solid_fe test files share: bodies (a mesh, its node
 * set and model), the leapfrog step and the dynamic-relaxation loop the static tests use, the
 * theory values (tests/unit/solid_fe/fe_test.c). Expected values in the tests come from beam
 * theory, elasticity or an independent integration written in the test, never from the model.
 * Every test prints what it measured (docs/fe.md quotes these lines). */
#ifndef FE_TEST_H
#define FE_TEST_H
#include <stdbool.h>

#include "core/particles.h"
#include "materials/material.h"
#include "solid_fe/fe.h"

#define PI 3.14159265358979323846
#define RHO 7800.0
#define YOUNG 2.0e11
#define NU 0.3

struct fe_body {
    struct fsi_fe_mesh mesh;
    struct fsi_particles *ps;
    fsi_fe *fe;
};

/* An initialised material (asserts). */
struct fsi_material fe_material(int model, fsi_real E, fsi_real nu, fsi_real rho, fsi_real yield,
                                fsi_real hard);
/* FE parameters on that material, everything else zero. */
struct fsi_fe_params fe_params(int model);
/* Build the model of @p b->mesh (already filled) with @p prm (asserts). */
void fe_body_make(struct fe_body *b, const struct fsi_fe_params *prm);
/* The rectangle [0, Lx] x [y0, y0 + Ly], nx x ny cells of @p type, and its model. */
void fe_body_rect(struct fe_body *b, fsi_real Lx, fsi_real y0, fsi_real Ly, int nx, int ny,
                  int type, const struct fsi_fe_params *prm);
/* The segment (0, 0) -> (L, 0) as n beams, and its model. */
void fe_body_beam(struct fe_body *b, fsi_real L, int n, const struct fsi_fe_params *prm);
void fe_body_free(struct fe_body *b);

fsi_real *fe_fld(const struct fe_body *b, const char *name);
fsi_real *fe_x(const struct fe_body *b);
fsi_real *fe_v(const struct fe_body *b);
/* Node (particle) index nearest to (x, y) in the reference configuration. */
fsi_idx fe_node_at(const struct fe_body *b, fsi_real x, fsi_real y);
/* The nodes of group @p name (fsi_free them). */
fsi_idx *fe_group(const struct fe_body *b, const char *name, fsi_idx *n);

/* The caller's loads: fill "fext" (and "moment") at the current configuration; both are zeroed
 * before the call. NULL: no load. */
typedef void (*fe_load_fn)(struct fe_body *b, void *ctx);
/* Forces and accelerations at the current state (fext, moment from @p load). */
void fe_forces(struct fe_body *b, fe_load_fn load, void *ctx);
/* One kick-drift-kick step of @p dt (the accelerations at the start must be current). */
void fe_step(struct fe_body *b, fsi_real dt, fe_load_fn load, void *ctx);
/* Dynamic relaxation: leapfrog steps of cfl times the stable step for @p duration [s]; the
 * model's Rayleigh alpha damps it (the tests set alpha = 2 omega_1, critical for the first mode,
 * so that every mode decays at least as exp(-omega_1 t), and relax for 26 / omega_1).
 * Returns the steps taken. */
long fe_relax(struct fe_body *b, fsi_real cfl, fe_load_fn load, void *ctx, fsi_real duration);
/* The motion left after a relaxation relative to the static displacement, sqrt(kinetic /
 * strain energy) (for the slowest mode, amplitude / deflection). */
fsi_real fe_motion_left(const struct fe_body *b);
/* |f_ext - f_int| over the free dofs, relative to |f_ext| (moments times 1/lref). */
fsi_real fe_residual(const struct fe_body *b, fsi_real lref);

/* Plane-strain modulus E/(1 - nu^2) and shear modulus E/(2(1 + nu)). */
fsi_real fe_eprime(fsi_real E, fsi_real nu);
fsi_real fe_shear(fsi_real E, fsi_real nu);

#endif
