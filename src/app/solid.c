/* SPDX-License-Identifier: MIT
 * app/solid.c - loads, constraints and the leapfrog pieces the solid kinds share (solid.h). */
#include "app/solid.h"

#include "core/fields.h"

#include <stdio.h>

static fsi_real ramp_at(const struct fsi_load *ld, fsi_real t)
{
    return ld->ramp ? fsi_expr_eval(ld->ramp, 0, 0, 0, t) : 1.0;
}

void fsi_solid_apply_loads(struct fsi_body *b, const struct fsi_stage *st)
{
    const struct fsi_case *c = st->c;
    const fsi_real t = st->t;
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    const fsi_idx n = ps->n_owned;
    fsi_real *f = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_FEXT));
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    const fsi_real *X = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_REF));
    for (fsi_idx i = 0; i < n; i++) {
        for (int d = 0; d < dim; d++) {
            f[(size_t)i * dim + d] = m[i] * c->gravity[d];
        }
    }
    if (c->coupling && b->coupling_id >= 0 && st->hold_coupling) {
        fsi_coupling_add_force(c->coupling, b->coupling_id, f); /* the fluid's, held */
    }
    if (st->forcing) { /* MRIStep: the slow partition's forcing, m r_v(t) */
        st->forcing(st->forcing_ctx, b, t, f);
    }
    const fsi_real area = dim == 2 ? b->dp : b->dp * b->dp;
    for (int k = 0; k < b->n_loads; k++) {
        const struct fsi_load *ld = &b->loads[k];
        const fsi_real s = ramp_at(ld, t);
        for (fsi_idx i = 0; i < n; i++) {
            const fsi_real *Xi = X + (size_t)i * dim;
            if (ld->region >= 0 &&
                !fsi_shape_contains(&b->regions[ld->region].shape, dim, Xi, 1e-9 * b->dp)) {
                continue;
            }
            fsi_real w = ld->kind == FSI_LOAD_TRACTION ? area
                         : ld->kind == FSI_LOAD_FORCE  ? 1.0 / (fsi_real)ld->count
                                                       : m[i];
            for (int d = 0; d < dim; d++) {
                f[(size_t)i * dim + d] += w * s * ld->value[d];
            }
        }
    }
}

static fsi_real presc_vel(const struct fsi_constraint *ct, int d, const fsi_real *X, int dim,
                          fsi_real t)
{
    if (!ct->vel[d]) {
        return 0;
    }
    return fsi_expr_eval(ct->vel[d], X[0], X[1], dim == 3 ? X[2] : 0, t);
}

void fsi_solid_constrain(struct fsi_body *b, fsi_real t)
{
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *X = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_REF));
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        for (int d = 0; d < dim; d++) {
            int32_t k = b->cons[(size_t)i * dim + d];
            if (k) {
                v[(size_t)i * dim + d] =
                    presc_vel(&b->constraints[k - 1], d, X + (size_t)i * dim, dim, t);
            }
        }
    }
}

void fsi_solid_constrain_accel(struct fsi_body *b, fsi_real t, fsi_real dt)
{
    struct fsi_particles *ps = b->ps;
    const int dim = ps->dim;
    fsi_real *a = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_ACC));
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    const fsi_real *X = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_REF));
    const fsi_real eps = dt > 0 ? 0.5 * dt : 1e-9;
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        for (int d = 0; d < dim; d++) {
            const size_t q = (size_t)i * dim + d;
            int32_t k = b->cons[q];
            if (!k) {
                b->reaction[q] = 0;
                continue;
            }
            const struct fsi_constraint *ct = &b->constraints[k - 1];
            fsi_real ap = 0;
            if (ct->vel[d]) {
                const fsi_real *Xi = X + (size_t)i * dim;
                ap = (presc_vel(ct, d, Xi, dim, t + eps) - presc_vel(ct, d, Xi, dim, t - eps)) /
                     (2 * eps);
            }
            b->reaction[q] = m[i] * (ap - a[q]);
            a[q] = ap;
        }
    }
}

/* Power of loads and constraint forces on velocities v [W]. */
static fsi_real ext_power(const struct fsi_body *b)
{
    const struct fsi_particles *ps = b->ps;
    const size_t nd = (size_t)ps->n_owned * ps->dim;
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *f = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_FEXT));
    fsi_real p = 0;
    for (size_t q = 0; q < nd; q++) {
        p += (f[q] + b->reaction[q]) * v[q];
    }
    return p;
}

void fsi_solid_kick(struct fsi_body *b, fsi_real h, fsi_real t_after, bool work)
{
    struct fsi_particles *ps = b->ps;
    const size_t nd = (size_t)ps->n_owned * ps->dim;
    fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *a = fsi_particles_real(ps, fsi_particles_find(ps, FSI_FLD_ACC));
    if (work) {
        b->ext_work += 0.5 * h * ext_power(b); /* v is still v(n+1/2) here */
    }
    for (size_t q = 0; q < nd; q++) {
        v[q] += 0.5 * h * a[q];
    }
    fsi_solid_constrain(b, t_after);
}

void fsi_solid_drift(struct fsi_body *b, fsi_real h)
{
    struct fsi_particles *ps = b->ps;
    const size_t nd = (size_t)ps->n_owned * ps->dim;
    fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    for (size_t q = 0; q < nd; q++) {
        x[q] += h * v[q];
    }
    b->ext_work += 0.5 * h * ext_power(b);
}

void fsi_solid_add_work(struct fsi_body *b, fsi_real h)
{
    b->ext_work += h * ext_power(b);
}

void fsi_solid_state(const struct fsi_body *b, struct fsi_body_state *st)
{
    const struct fsi_particles *ps = b->ps;
    st->n = 2;
    st->field[0] = ps->f_x;
    st->rate[0] = ps->f_v;
    st->field[1] = ps->f_v;
    st->rate[1] = fsi_particles_find(ps, FSI_FLD_ACC);
    st->ncomp[0] = st->ncomp[1] = ps->dim;
}

int fsi_solid_energy(const struct fsi_body *b, char (*cols)[16], fsi_real *val, fsi_real kinetic,
                     fsi_real strain, fsi_real hourglass)
{
    static const char *const names[] = {"kinetic", "strain", "hourglass", "external_work", "total"};
    for (int k = 0; cols && k < 5; k++) {
        snprintf(cols[k], 16, "%s", names[k]);
    }
    if (val) {
        val[0] = kinetic;
        val[1] = strain;
        val[2] = hourglass;
        val[3] = b->ext_work;
        val[4] = kinetic + strain + hourglass - b->ext_work;
    }
    return 5;
}
