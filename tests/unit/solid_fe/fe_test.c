/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/fe_test.c - the solid_fe tests' shared bodies and loops (fe_test.h). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "core/err.h"
#include "core/mem.h"
#include "fe_test.h"
#include "testutil.h"

struct fsi_material fe_material(int model, fsi_real E, fsi_real nu, fsi_real rho, fsi_real yield,
                                fsi_real hard)
{
    struct fsi_material_params p = {
        .model = model, .rho0 = rho, .young = E, .poisson = nu, .yield = yield, .hardening = hard};
    struct fsi_material mat;
    assert_int_equal(fsi_material_init(&p, &mat), FSI_OK);
    return mat;
}

struct fsi_fe_params fe_params(int model)
{
    struct fsi_fe_params p;
    memset(&p, 0, sizeof p);
    p.mat = fe_material(model, YOUNG, NU, RHO, 2.5e8, 2.0e9);
    return p;
}

void fe_body_make(struct fe_body *b, const struct fsi_fe_params *prm)
{
    assert_int_equal(fsi_particles_create(2, 16, &b->ps), FSI_OK);
    fsi_err e = fsi_fe_create(prm, &b->mesh, b->ps, &b->fe);
    if (e != FSI_OK) {
        fprintf(stderr, "%s\n", fsi_err_message());
    }
    assert_int_equal(e, FSI_OK);
}

void fe_body_rect(struct fe_body *b, fsi_real Lx, fsi_real y0, fsi_real Ly, int nx, int ny,
                  int type, const struct fsi_fe_params *prm)
{
    const fsi_real x0[2] = {0, y0}, size[2] = {Lx, Ly};
    assert_int_equal(fsi_fe_mesh_rectangle(x0, size, nx, ny, type, &b->mesh), FSI_OK);
    fe_body_make(b, prm);
}

void fe_body_beam(struct fe_body *b, fsi_real L, int n, const struct fsi_fe_params *prm)
{
    const fsi_real a[2] = {0, 0}, c[2] = {L, 0};
    assert_int_equal(fsi_fe_mesh_segment(a, c, n, &b->mesh), FSI_OK);
    fe_body_make(b, prm);
}

void fe_body_free(struct fe_body *b)
{
    fsi_fe_destroy(&b->fe);
    fsi_fe_destroy(&b->fe); /* NULL-safe */
    fsi_particles_destroy(&b->ps);
    fsi_fe_mesh_free(&b->mesh);
}

fsi_real *fe_fld(const struct fe_body *b, const char *name)
{
    return tu_field(b->ps, name);
}

fsi_real *fe_x(const struct fe_body *b)
{
    return fsi_particles_real(b->ps, b->ps->f_x);
}

fsi_real *fe_v(const struct fe_body *b)
{
    return fsi_particles_real(b->ps, b->ps->f_v);
}

fsi_idx fe_node_at(const struct fe_body *b, fsi_real x, fsi_real y)
{
    const fsi_real *X = fe_fld(b, FSI_FE_F_REF);
    fsi_idx best = -1;
    fsi_real d2 = INFINITY;
    for (fsi_idx i = 0; i < b->ps->n_owned; i++) {
        const fsi_real dx = X[2 * i] - x, dy = X[2 * i + 1] - y;
        if (dx * dx + dy * dy < d2) {
            d2 = dx * dx + dy * dy;
            best = i;
        }
    }
    return best;
}

fsi_idx *fe_group(const struct fe_body *b, const char *name, fsi_idx *n)
{
    fsi_idx *nodes = NULL;
    assert_int_equal(fsi_fe_group_nodes(b->fe, name, &nodes, n), FSI_OK);
    return nodes;
}

void fe_forces(struct fe_body *b, fe_load_fn load, void *ctx)
{
    const fsi_idx n = b->ps->n_owned;
    memset(fe_fld(b, FSI_FE_F_FEXT), 0, 2 * sizeof(fsi_real) * (size_t)n);
    if (fsi_fe_has_rotations(b->fe)) {
        memset(fe_fld(b, FSI_FE_F_MOMENT), 0, sizeof(fsi_real) * (size_t)n);
    }
    if (load) {
        load(b, ctx);
    }
    fsi_err e = fsi_fe_compute_forces(b->fe);
    if (e != FSI_OK) {
        fprintf(stderr, "%s\n", fsi_err_message());
    }
    assert_int_equal(e, FSI_OK);
    assert_int_equal(fsi_fe_compute_accel(b->fe), FSI_OK);
}

void fe_step(struct fe_body *b, fsi_real dt, fe_load_fn load, void *ctx)
{
    fsi_fe_kick(b->fe, 0.5 * dt);
    fsi_fe_drift(b->fe, dt);
    fe_forces(b, load, ctx);
    fsi_fe_kick(b->fe, 0.5 * dt);
}

fsi_real fe_residual(const struct fe_body *b, fsi_real lref)
{
    const fsi_idx n = b->ps->n_owned;
    const fsi_real *fe = fe_fld(b, FSI_FE_F_FEXT), *fi = fe_fld(b, FSI_FE_F_FINT);
    const fsi_real *re = fe_fld(b, FSI_FE_F_REACTION);
    fsi_real r2 = 0, f2 = 0;
    for (fsi_idx i = 0; i < 2 * n; i++) { /* the reaction closes the balance on fixed dofs */
        const fsi_real r = fe[i] - fi[i] + re[i];
        r2 += r * r;
        f2 += fe[i] * fe[i];
    }
    if (fsi_fe_has_rotations(b->fe)) {
        const fsi_real *me = fe_fld(b, FSI_FE_F_MOMENT), *mi = fe_fld(b, FSI_FE_F_MINT);
        const fsi_real *rm = fe_fld(b, FSI_FE_F_REACTION_M);
        for (fsi_idx i = 0; i < n; i++) {
            const fsi_real r = (me[i] - mi[i] + rm[i]) / lref;
            r2 += r * r;
            f2 += me[i] * me[i] / (lref * lref);
        }
    }
    return sqrt(r2 / f2);
}

long fe_relax(struct fe_body *b, fsi_real cfl, fe_load_fn load, void *ctx, fsi_real duration)
{
    fe_forces(b, load, ctx);
    long k = 0;
    for (fsi_real t = 0; t < duration; k++) {
        const fsi_real dt = fsi_fe_stable_dt(b->fe, cfl);
        assert_true(dt > 0 && isfinite(dt));
        assert_true(k < 4000000); /* a test is quick, or it fails */
        fe_step(b, dt, load, ctx);
        t += dt;
    }
    return k;
}

fsi_real fe_motion_left(const struct fe_body *b)
{
    struct fsi_fe_energy en;
    fsi_fe_compute_energy(b->fe, &en);
    return sqrt(en.kinetic / en.strain);
}

fsi_real fe_eprime(fsi_real E, fsi_real nu)
{
    return E / (1 - nu * nu);
}

fsi_real fe_shear(fsi_real E, fsi_real nu)
{
    return E / (2 * (1 + nu));
}
