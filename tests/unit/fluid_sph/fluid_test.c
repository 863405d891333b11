/* SPDX-License-Identifier: MIT
 * tests/unit/fluid_sph/fluid_test.c - the helpers of fluid_test.h. */
#define _XOPEN_SOURCE 700
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/err.h"
#include "core/geometry.h"
#include "core/kernel.h"
#include "core/mem.h"
#include "core/nlist.h"
#include "core/particles.h"
#include "fluid_sph/wcsph.h"
#include "fluid_sph/wcsph_eos.h"
#include "fluid_sph/wcsph_impl.h" /* the stages' kernel factors */
#include "fluid_test.h"
#include "testutil.h"

struct fsi_wcsph_params params(fsi_real c0)
{
    struct fsi_wcsph_params p;
    fsi_wcsph_params_default(&p);
    p.dp = DP;
    p.h = HFAC * DP;
    p.rho0 = RHO0;
    p.c0 = c0;
    return p;
}

fsi_real *pos(const struct fsi_particles *ps)
{
    return fsi_particles_real(ps, ps->f_x);
}

fsi_real *vel(const struct fsi_particles *ps)
{
    return fsi_particles_real(ps, ps->f_v);
}

fsi_real *mass(const struct fsi_particles *ps)
{
    return fsi_particles_real(ps, ps->f_m);
}

fsi_real dpow(int dim)
{
    return dim == 2 ? DP * DP : DP * DP * DP;
}

void tank_fill(struct tank *t, int dim, int nx, int ny, int nz, bool walls, bool closed,
               fsi_real wall_top)
{
    memset(t, 0, sizeof *t);
    t->dim = dim;
    t->nk[0] = nx;
    t->nk[1] = ny;
    t->nk[2] = dim == 3 ? nz : 1;
    t->W = nx * DP;
    t->H = ny * DP;
    const fsi_real Z = nz * DP, L = 3 * DP, origin[3] = {0.5 * DP, 0.5 * DP, 0.5 * DP};
    t->fl = tu_lattice_set(dim, DP, t->nk, RHO0 * dpow(dim), 0);
    if (!walls) {
        return;
    }
    const fsi_real top = closed ? t->H + L : wall_top;
    struct fsi_shape sh[2] = {
        {.kind = FSI_SHAPE_BOX, .a = {-L, -L, dim == 3 ? -L : 0}, .b = {t->W + L, top, Z + L}},
        {.kind = FSI_SHAPE_BOX,
         .subtract = true,
         .a = {0, 0, 0},
         .b = {t->W, closed ? t->H : top + 1.0, Z}},
    };
    if (dim == 2) {
        sh[0].b[2] = 0;
        sh[1].b[2] = 0;
    }
    fsi_real *x = NULL;
    fsi_idx n = 0;
    assert_int_equal(fsi_lattice_fill(dim, DP, sh, 2, origin, &x, &n), FSI_OK);
    assert_true(n > 0);
    t->wl = tu_particle_set(dim, n, x, RHO0 * dpow(dim), 1000000);
    fsi_free(x);
}

void tank_free(struct tank *t)
{
    fsi_wcsph_destroy(&t->w);
    assert_null(t->w);
    fsi_wcsph_destroy(&t->w); /* NULL-safe */
    fsi_wcsph_destroy(NULL);
    fsi_particles_destroy(&t->fl);
    fsi_particles_destroy(&t->wl);
}

void set_hydrostatic(struct tank *t, const struct fsi_wcsph_params *p)
{
    struct fsi_wcsph_eos eos = fsi_wcsph_eos_make(p->rho0, p->c0, p->gamma, p->p_b);
    const fsi_real *x = pos(t->fl);
    fsi_real *rho = tu_field(t->fl, FSI_WCSPH_F_RHO), *m = mass(t->fl);
    for (fsi_idx i = 0; i < t->fl->n_owned; i++) {
        rho[i] = fsi_wcsph_eos_hydrostatic_density(&eos, GRAV, t->H - x[(size_t)i * t->dim + 1]);
        m[i] = rho[i] * dpow(t->dim);
    }
}
