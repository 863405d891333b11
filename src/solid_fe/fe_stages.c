/* SPDX-License-Identifier: MIT
 * solid_fe/fe_stages.c - the FE model's stages: internal forces, accelerations with the fixed
 * dofs, the leapfrog kick and drift, output, the stable step and the energies. */
#include <math.h>
#include <string.h>

#include "core/particles.h"
#include "solid_fe/fe_impl.h"

static const char *const block_name[FSI_FE_NTYPES] = {"point", "beam", "triangle", "quadrangle"};

static struct fe_view view_of(fsi_fe *fe)
{
    struct fsi_particles *ps = fe->ps;
    const bool rot = fe->bm.n > 0;
    struct fe_view w = {
        .n = ps->n_owned,
        .X = fsi_particles_real(ps, fe->f_ref),
        .x = fsi_particles_real(ps, ps->f_x),
        .v = fsi_particles_real(ps, ps->f_v),
        .th = rot ? fsi_particles_real(ps, fe->f_rot) : NULL,
        .om = rot ? fsi_particles_real(ps, fe->f_omega) : NULL,
        .fint = fsi_particles_real(ps, fe->f_fint),
        .mint = rot ? fsi_particles_real(ps, fe->f_mint) : NULL,
        .fdamp = fe->fdamp,
    };
    return w;
}

/* The model element's type. */
static int elem_type(const fsi_fe *fe, fsi_idx e)
{
    return e < fe->q.n ? FSI_FE_QUAD4 : e < fe->q.n + fe->t.n ? FSI_FE_TRI3 : FSI_FE_BEAM2;
}

fsi_err fsi_fe_compute_forces(fsi_fe *fe)
{
    FSI_CHECK(fe, FSI_ERR_ARG, "NULL model");
    struct fe_view w = view_of(fe);
    memset(w.fint, 0, 2 * sizeof(fsi_real) * (size_t)w.n);
    memset(fe->fdamp, 0, 3 * sizeof(fsi_real) * (size_t)w.n);
    if (w.mint) {
        memset(w.mint, 0, sizeof(fsi_real) * (size_t)w.n);
    }
    fe->stats.n_bad = 0;
    fe->stats.first_bad = -1;
    fe->hourglass = fe_quad_forces(fe, &w, 0, fe->e_strain, fe->plastic_work, &fe->stats);
    fe_tri_forces(fe, &w, fe->q.n, fe->e_strain, fe->plastic_work, &fe->stats);
    fe_beam_forces(fe, &w, fe->q.n + fe->t.n, fe->e_strain, fe->plastic_work, &fe->stats);
    fsi_real es = 0;
    for (fsi_idx e = 0; e < fe->n_elems; e++) {
        es += fe->e_strain[e];
    }
    fe->strain = es;
    if (fe->stats.n_bad > 0) {
        const fsi_idx e = fe->stats.first_bad;
        FSI_CHECK(0, FSI_ERR_NUMERIC,
                  "%s: element %lld (%s) is inverted or not finite (det F <= 0 or a failed "
                  "fibre); %d such element(s)",
                  fe->source, (long long)fe->elem_tag[e], block_name[elem_type(fe, e)],
                  (int)fe->stats.n_bad);
    }
    return FSI_OK;
}

/* Hold the fixed components of the vector a (2) of node i, and (beams) the rotation *r. */
static void hold(const fsi_fe *fe, fsi_idx i, fsi_real *a, fsi_real *r)
{
    const uint8_t m = fe->fix[i];
    if (m & FE_FIX_NORMAL) {
        const fsi_real *n = fe->fix_n + 2 * (size_t)i, an = a[0] * n[0] + a[1] * n[1];
        a[0] -= an * n[0];
        a[1] -= an * n[1];
    }
    if (m & FSI_FE_DOF_X) {
        a[0] = 0;
    }
    if (m & FSI_FE_DOF_Y) {
        a[1] = 0;
    }
    if (r && (m & FSI_FE_DOF_ROT)) {
        *r = 0;
    }
}

fsi_err fsi_fe_compute_accel(fsi_fe *fe)
{
    FSI_CHECK(fe, FSI_ERR_ARG, "NULL model");
    struct fsi_particles *ps = fe->ps;
    const fsi_idx n = ps->n_owned;
    const fsi_real al = fe->prm.rayleigh_alpha;
    const fsi_real *m = fsi_particles_real(ps, ps->f_m), *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *fext = fsi_particles_real(ps, fe->f_fext);
    const fsi_real *fint = fsi_particles_real(ps, fe->f_fint);
    fsi_real *a = fsi_particles_real(ps, fe->f_acc), *re = fsi_particles_real(ps, fe->f_reac);
    const bool rot = fe->bm.n > 0;
    const fsi_real *J = rot ? fsi_particles_real(ps, fe->f_jrot) : NULL;
    const fsi_real *om = rot ? fsi_particles_real(ps, fe->f_omega) : NULL;
    const fsi_real *mext = rot ? fsi_particles_real(ps, fe->f_mom) : NULL;
    const fsi_real *mint = rot ? fsi_particles_real(ps, fe->f_mint) : NULL;
    fsi_real *aa = rot ? fsi_particles_real(ps, fe->f_alpha) : NULL;
    fsi_real *rm = rot ? fsi_particles_real(ps, fe->f_reac_m) : NULL;
    for (fsi_idx i = 0; i < n; i++) {
        fsi_real ai[2], free_a[2], ar = 0, free_r = 0;
        for (int d = 0; d < 2; d++) {
            const size_t q = 2 * (size_t)i + d;
            free_a[d] = ai[d] = (fext[q] - fint[q]) / m[i] - al * v[q];
        }
        if (rot) {
            free_r = ar = J[i] > 0 ? (mext[i] - mint[i]) / J[i] - al * om[i] : 0;
        }
        hold(fe, i, ai, rot ? &ar : NULL);
        for (int d = 0; d < 2; d++) {
            a[2 * (size_t)i + d] = ai[d];
            re[2 * (size_t)i + d] = m[i] * (ai[d] - free_a[d]);
        }
        if (rot) {
            aa[i] = ar;
            rm[i] = J[i] * (ar - free_r);
        }
    }
    return FSI_OK;
}

void fsi_fe_kick(fsi_fe *fe, fsi_real h)
{
    struct fsi_particles *ps = fe->ps;
    const fsi_idx n = ps->n_owned;
    const fsi_real al = fe->prm.rayleigh_alpha;
    const bool damp = al > 0 || fe->prm.rayleigh_beta > 0;
    const bool rot = fe->bm.n > 0;
    fsi_real *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *m = fsi_particles_real(ps, ps->f_m), *a = fsi_particles_real(ps, fe->f_acc);
    fsi_real *om = rot ? fsi_particles_real(ps, fe->f_omega) : NULL;
    const fsi_real *aa = rot ? fsi_particles_real(ps, fe->f_alpha) : NULL;
    const fsi_real *J = rot ? fsi_particles_real(ps, fe->f_jrot) : NULL;
    fsi_real pd = 0; /* power of the damping forces, with the velocities before the kick */
    for (fsi_idx i = 0; i < n; i++) {
        fsi_real *vi = v + 2 * (size_t)i;
        if (damp) {
            const fsi_real *fd = fe->fdamp + 3 * (size_t)i;
            pd += (al * m[i] * vi[0] + fd[0]) * vi[0] + (al * m[i] * vi[1] + fd[1]) * vi[1];
            if (rot) {
                pd += (al * J[i] * om[i] + fd[2]) * om[i];
            }
        }
        vi[0] += h * a[2 * (size_t)i];
        vi[1] += h * a[2 * (size_t)i + 1];
        fsi_real w = 0;
        if (rot) {
            om[i] += h * aa[i];
            w = om[i];
        }
        if (fe->fix[i]) {
            hold(fe, i, vi, rot ? &w : NULL);
            if (rot) {
                om[i] = w;
            }
        }
    }
    fe->damping_work += h * pd;
}

void fsi_fe_drift(fsi_fe *fe, fsi_real h)
{
    struct fsi_particles *ps = fe->ps;
    const size_t nd = 2 * (size_t)ps->n_owned;
    fsi_real *x = fsi_particles_real(ps, ps->f_x);
    const fsi_real *v = fsi_particles_real(ps, ps->f_v);
    for (size_t q = 0; q < nd; q++) {
        x[q] += h * v[q];
    }
    if (fe->bm.n > 0) {
        fsi_real *th = fsi_particles_real(ps, fe->f_rot);
        const fsi_real *om = fsi_particles_real(ps, fe->f_omega);
        for (fsi_idx i = 0; i < ps->n_owned; i++) {
            th[i] += h * om[i];
        }
    }
}

/* The cell field called name (NULL if the model has none). */
static fsi_real *cell(fsi_fe *fe, const char *name)
{
    for (int k = 0; k < fe->n_cell; k++) {
        if (strcmp(fe->cell[k].name, name) == 0) {
            return (fsi_real *)fe->cell[k].data;
        }
    }
    return NULL;
}

fsi_err fsi_fe_compute_output(fsi_fe *fe)
{
    FSI_CHECK(fe, FSI_ERR_ARG, "NULL model");
    struct fsi_particles *ps = fe->ps;
    const size_t nd = 2 * (size_t)ps->n_owned;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x), *X = fsi_particles_real(ps, fe->f_ref);
    fsi_real *u = fsi_particles_real(ps, fe->f_disp);
    for (size_t q = 0; q < nd; q++) {
        u[q] = x[q] - X[q];
    }
    fsi_real *peeq = cell(fe, "plastic_strain");
    if (fe->q.n + fe->t.n > 0) {
        fe_continuum_output(fe, x, cell(fe, "stress"), cell(fe, "von_mises"), peeq);
    }
    if (fe->bm.n > 0) {
        const fsi_idx base = fe->q.n + fe->t.n;
        fsi_real *N = cell(fe, "axial_force"), *M = cell(fe, "bending_moment");
        fsi_real *V = cell(fe, "shear_force"), *top = cell(fe, "stress_top");
        fsi_real *bot = cell(fe, "stress_bottom");
        const bool j2 = fe->prm.mat.prm.model == FSI_MAT_J2;
        const int nf = fe->n_fibres;
        for (fsi_idx k = 0; k < fe->bm.n; k++) {
            const fsi_real *s = fe->bm.sect + FE_SECT * (size_t)k;
            const fsi_idx e = base + k;
            N[e] = s[0];
            M[e] = 0.5 * (s[1] + s[2]);
            /* dM/dx between the Gauss points, 1/sqrt(3) L0 apart */
            V[e] = (s[2] - s[1]) / (0.57735026918962576451 * fe->bm.L0[k]);
            top[e] = s[3];
            bot[e] = s[4];
            fsi_real amax = 0;
            for (int q = 0; j2 && q < 2 * nf; q++) {
                const fsi_real *h = fe->bm.hist + ((size_t)k * 2 * nf + q) * FSI_MAT_NHIST;
                amax = fmax(amax, h[6]);
            }
            peeq[e] = amax;
        }
    }
    return FSI_OK;
}

fsi_real fsi_fe_stable_dt(const fsi_fe *fe, fsi_real cfl)
{
    return fsi_fe_stable_dt_limit(fe, cfl, NULL);
}

fsi_real fsi_fe_stable_dt_limit(const fsi_fe *fe, fsi_real cfl, struct fsi_dt_limit *lim)
{
    const fsi_real *x = fsi_particles_real(fe->ps, fe->ps->f_x);
    fe_quad_omega2(fe, x, fe->om2, 0);
    fe_tri_omega2(fe, x, fe->om2, fe->q.n);
    if (fe->bm.n > 0) {
        const struct fe_view w = view_of((fsi_fe *)fe);
        fe_beam_omega2(fe, &w, fe->om2, fe->q.n + fe->t.n);
    }
    const fsi_real al = fe->prm.rayleigh_alpha, be = fe->prm.rayleigh_beta;
    fsi_real dt = INFINITY;
    fsi_idx worst = -1;
    for (fsi_idx e = 0; e < fe->n_elems; e++) {
        const fsi_real om = sqrt(fe->om2[e]);
        /* central difference with damping ratio xi at omega: 2/omega (sqrt(1 + xi^2) - xi) */
        const fsi_real xi = al / (2 * om) + 0.5 * be * om;
        const fsi_real dte = 2.0 / om * (sqrt(1 + xi * xi) - xi);
        if (dte < dt) {
            dt = dte;
            worst = e;
        }
    }
    if (lim) {
        static const char *const crit[FSI_FE_NTYPES] = {
            "", "beam: cfl 2/omega_e, axial, bending and rotational terms",
            "triangle: cfl 2/omega_e, constant strain",
            "quadrangle: cfl 2/omega_e, one point + hourglass"};
        lim->criterion = worst >= 0 ? crit[elem_type(fe, worst)] : "no elements";
        lim->index = worst;
        lim->element = true;
    }
    return cfl * dt;
}

void fsi_fe_compute_energy(const fsi_fe *fe, struct fsi_fe_energy *e)
{
    const struct fsi_particles *ps = fe->ps;
    const fsi_real *v = fsi_particles_real(ps, ps->f_v), *m = fsi_particles_real(ps, ps->f_m);
    fsi_real ek = 0, er = 0, ep = 0;
    for (fsi_idx i = 0; i < ps->n_owned; i++) {
        ek += 0.5 * m[i] *
              (v[2 * (size_t)i] * v[2 * (size_t)i] + v[2 * (size_t)i + 1] * v[2 * (size_t)i + 1]);
    }
    if (fe->bm.n > 0) {
        const fsi_real *om = fsi_particles_real(ps, fe->f_omega);
        const fsi_real *J = fsi_particles_real(ps, fe->f_jrot);
        for (fsi_idx i = 0; i < ps->n_owned; i++) {
            er += 0.5 * J[i] * om[i] * om[i];
        }
    }
    for (fsi_idx k = 0; k < fe->n_elems; k++) {
        ep += fe->plastic_work[k];
    }
    e->kinetic = ek + er;
    e->rotational = er;
    e->strain = fe->strain;
    e->hourglass = fe->hourglass;
    e->plastic = ep;
    e->damping = fe->damping_work;
}
