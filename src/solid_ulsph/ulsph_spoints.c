/* SPDX-License-Identifier: MIT
 * solid_ulsph/ulsph_spoints.c - stress points for the classic UL solid (Dyka & Ingel 1995; seed
 * section 3.4), in the same two-point quadrature as the TLSPH ones (solid_tlsph/tlsph_impl.h).
 *
 * A second set of points starts at the centres of the full lattice cells and moves with the
 * Shepard-interpolated particle velocity. Each carries its own density (continuity) and
 * deviatoric stress (Jaumann), from the velocity gradient
 *   L_s = sum_i v_i (x) G_si,  G_si = V_i g_si - phi_si c_s,  g_si = grad W(x_s - x_i),
 *   c_s = sum_k V_k g_sk,  phi_si = V_i W_si / sum_k V_k W_sk      (sum_i G_si = 0).
 * The internal force on particle i is f_i = -sum_s w_s sigma_s G_si with w_s = m_s / rho_s, so
 * sum_i v_i . f_i = -sum_s w_s sigma_s : L_s (the power of the stress-point quadrature) and
 * sum_i f_i = 0 (momentum exact). Particles keep the fraction q_i = 1 - alpha n_i / 2^dim of
 * their own quadrature weight (n_i: stress points at the corners of particle i's cells), the
 * points get alpha dp^dim each (alpha = 1/2), so the weights sum to the body's volume.
 * Serial: the force loop scatters from points to particles. */
#include <math.h>
#include <string.h>

#include "core/mem.h"
#include "core/particles.h"
#include "core/tensor.h"
#include "solid_ulsph/ulsph_impl.h"

#define UL_SP_ALPHA 0.5

fsi_err ulsph_sp_create(fsi_ulsph *u)
{
    struct fsi_particles *ps = u->ps;
    struct ulsph_spoints *sp = &u->sp;
    const int dim = ps->dim, ncorner = dim == 2 ? 4 : 8;
    const fsi_idx n = ps->n_owned;
    const fsi_real dp = u->prm.dp;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x);
    fsi_real *cand = fsi_malloc("ulsph stress points", (size_t)n * dim + 1, sizeof(fsi_real));
    fsi_idx *corners = fsi_malloc("ulsph stress points", (size_t)n + 1, sizeof(fsi_idx));
    struct fsi_nlist nl = {0};
    fsi_err e = FSI_OK;
    FSI_CHECK_GOTO(cand && corners, e, FSI_ERR_MEM, out, "cannot allocate stress points");
    for (size_t q = 0; q < (size_t)n * dim; q++) {
        cand[q] = x[q] + 0.5 * dp;
    }
    /* u->grid holds the particles (built by the first search, cell >= 2h >= dp) */
    FSI_CALL_GOTO(fsi_nlist_build(&nl, &u->grid, cand, n, x, 0.9 * dp, false), e, out);
    sp->n = 0;
    for (fsi_idx i = 0; i < n; i++) {
        if (nl.offset[i + 1] - nl.offset[i] != ncorner) {
            continue;
        }
        memmove(cand + (size_t)sp->n * dim, cand + (size_t)i * dim, dim * sizeof(fsi_real));
        for (fsi_idx k = nl.offset[i]; k < nl.offset[i + 1]; k++) {
            corners[nl.nbr[k]]++;
        }
        sp->n++;
    }
    FSI_CHECK_GOTO(sp->n > 0, e, FSI_ERR_ARG, out,
                   "the body has no full lattice cell: no stress point can be placed");
    const size_t ns = (size_t)sp->n;
    sp->x = fsi_malloc("ulsph stress points", ns * dim, sizeof(fsi_real));
    sp->rho = fsi_malloc("ulsph stress points", ns, sizeof(fsi_real));
    sp->S = fsi_malloc("ulsph stress points", ns * 9, sizeof(fsi_real));
    sp->sig = fsi_malloc("ulsph stress points", ns * dim * dim, sizeof(fsi_real));
    sp->q = fsi_malloc("ulsph stress points", (size_t)n + 1, sizeof(fsi_real));
    FSI_CHECK_GOTO(sp->x && sp->rho && sp->S && sp->sig && sp->q, e, FSI_ERR_MEM, out,
                   "cannot allocate stress points");
    memcpy(sp->x, cand, ns * dim * sizeof(fsi_real));
    sp->mass = UL_SP_ALPHA * u->prm.mat.prm.rho0 * pow(dp, dim);
    for (fsi_idx s = 0; s < sp->n; s++) {
        sp->rho[s] = u->prm.mat.prm.rho0;
        for (int q = 0; q < 9; q++) {
            sp->S[(size_t)s * 9 + q] = u->prm.S0[q] + (q % 4 == 0 ? u->p0 : 0);
        }
    }
    for (fsi_idx i = 0; i < n; i++) {
        sp->q[i] = 1.0 - UL_SP_ALPHA * (fsi_real)corners[i] / ncorner;
    }
out:
    fsi_nlist_finalize(&nl);
    fsi_free(cand);
    fsi_free(corners);
    return e;
}

void ulsph_sp_destroy(struct ulsph_spoints *sp)
{
    fsi_nlist_finalize(&sp->nl);
    fsi_free(sp->x);
    fsi_free(sp->rho);
    fsi_free(sp->S);
    fsi_free(sp->sig);
    fsi_free(sp->q);
    fsi_free(sp->G);
    memset(sp, 0, sizeof(*sp));
}

/* Shepard weights phi and, if @p G, the gradient weights G of point s over its list. */
static void sp_weights(const fsi_ulsph *u, const fsi_real *x, const fsi_real *m,
                       const fsi_real *rho, fsi_idx s, fsi_real *phi, fsi_real *G)
{
    const struct ulsph_spoints *sp = &u->sp;
    const int dim = u->ps->dim;
    const struct fsi_kernel ker = fsi_kernel_make(u->prm.kernel, dim, u->prm.h);
    const fsi_real *xs = sp->x + (size_t)s * dim;
    fsi_real wsum = 0, c[FSI_MAXDIM] = {0, 0, 0};
    const fsi_idx k0 = sp->nl.offset[s], k1 = sp->nl.offset[s + 1];
    for (fsi_idx k = k0; k < k1; k++) {
        const fsi_idx i = sp->nl.nbr[k];
        fsi_real R[FSI_MAXDIM], r2 = 0;
        for (int d = 0; d < dim; d++) {
            R[d] = xs[d] - x[(size_t)i * dim + d];
            r2 += R[d] * R[d];
        }
        const fsi_real r = sqrt(r2), vol = m[i] / rho[i];
        phi[k - k0] = vol * fsi_kernel_w(&ker, r);
        wsum += phi[k - k0];
        if (G) {
            const fsi_real f = r > 0 ? vol * fsi_kernel_dwdr(&ker, r) / r : 0;
            for (int d = 0; d < dim; d++) {
                G[(size_t)k * dim + d] = f * R[d];
                c[d] += f * R[d];
            }
        }
    }
    for (fsi_idx k = k0; k < k1; k++) {
        phi[k - k0] = wsum > 0 ? phi[k - k0] / wsum : 0;
        if (G) {
            for (int d = 0; d < dim; d++) {
                G[(size_t)k * dim + d] -= phi[k - k0] * c[d];
            }
        }
    }
}

fsi_err ulsph_sp_update(fsi_ulsph *u, fsi_real dt)
{
    struct fsi_particles *ps = u->ps;
    struct ulsph_spoints *sp = &u->sp;
    const int dim = ps->dim, dd = dim * dim;
    const fsi_real *x = fsi_particles_real(ps, ps->f_x), *v = fsi_particles_real(ps, ps->f_v);
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    const fsi_real *rho = fsi_particles_real(ps, u->f_rho);
    const fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
    const fsi_real rc = FSI_KERNEL_SUPPORT * u->prm.h;
    const fsi_real G = u->prm.mat.mu, K = u->prm.mat.bulk, rho0 = u->prm.mat.prm.rho0;
    fsi_real phi[4096];
    /* move the points with the interpolated velocity */
    if (dt > 0) {
        FSI_CALL(fsi_nlist_build(&sp->nl, &u->grid, sp->x, sp->n, x, rc, false));
        ulsph_sort_rows(&sp->nl, gid, sp->n); /* one order whatever the grid's build */
        for (fsi_idx s = 0; s < sp->n; s++) {
            const fsi_idx k0 = sp->nl.offset[s], k1 = sp->nl.offset[s + 1];
            FSI_CHECK(k1 - k0 <= 4096, FSI_ERR_ARG, "stress point with %d neighbours",
                      (int)(k1 - k0));
            sp_weights(u, x, m, rho, s, phi, NULL);
            for (fsi_idx k = k0; k < k1; k++) {
                for (int d = 0; d < dim; d++) {
                    sp->x[(size_t)s * dim + d] += dt * phi[k - k0] * v[(size_t)sp->nl.nbr[k] * dim + d];
                }
            }
        }
    }
    FSI_CALL(fsi_nlist_build(&sp->nl, &u->grid, sp->x, sp->n, x, rc, false));
    ulsph_sort_rows(&sp->nl, gid, sp->n);
    const fsi_idx nb = sp->nl.offset[sp->n];
    if (nb > sp->cap_G) {
        fsi_free(sp->G);
        sp->G = fsi_malloc("ulsph stress points", (size_t)nb * dim, sizeof(fsi_real));
        FSI_CHECK(sp->G, FSI_ERR_MEM, "cannot allocate stress-point weights");
        sp->cap_G = nb;
    }
    for (fsi_idx s = 0; s < sp->n; s++) {
        const fsi_idx k0 = sp->nl.offset[s], k1 = sp->nl.offset[s + 1];
        FSI_CHECK(k1 - k0 <= 4096, FSI_ERR_ARG, "stress point with %d neighbours", (int)(k1 - k0));
        sp_weights(u, x, m, rho, s, phi, sp->G);
        fsi_real L[9] = {0};
        for (fsi_idx k = k0; k < k1; k++) {
            const fsi_idx i = sp->nl.nbr[k];
            for (int a = 0; a < dim; a++) {
                for (int b = 0; b < dim; b++) {
                    L[a * dim + b] += v[(size_t)i * dim + a] * sp->G[(size_t)k * dim + b];
                }
            }
        }
        fsi_real *S = sp->S + (size_t)s * 9;
        const fsi_real trD = ulsph_jaumann(dim, L, G, dt, S);
        if (dt > 0) {
            sp->rho[s] *= 1 - dt * trD;
        }
        const fsi_real p = u->p0 + K * (sp->rho[s] / rho0 - 1);
        FSI_CHECK(sp->rho[s] > 0 && isfinite(p + S[0] + S[4] + S[8]), FSI_ERR_NUMERIC,
                  "stress point %lld: non-positive density or non-finite stress", (long long)s);
        for (int a = 0; a < dim; a++) {
            for (int b = 0; b < dim; b++) {
                sp->sig[(size_t)s * dd + a * dim + b] = S[a * 3 + b] - (a == b ? p : 0);
            }
        }
    }
    return FSI_OK;
}

void ulsph_sp_forces(fsi_ulsph *u)
{
    struct fsi_particles *ps = u->ps;
    const struct ulsph_spoints *sp = &u->sp;
    const int dim = ps->dim, dd = dim * dim;
    const fsi_real *m = fsi_particles_real(ps, ps->f_m);
    fsi_real *acc = fsi_particles_real(ps, u->f_acc);
    for (fsi_idx s = 0; s < sp->n; s++) {
        const fsi_real w = sp->mass / sp->rho[s];
        const fsi_real *sig = sp->sig + (size_t)s * dd;
        for (fsi_idx k = sp->nl.offset[s]; k < sp->nl.offset[s + 1]; k++) {
            const fsi_idx i = sp->nl.nbr[k];
            const fsi_real *g = sp->G + (size_t)k * dim;
            for (int a = 0; a < dim; a++) {
                fsi_real f = 0;
                for (int b = 0; b < dim; b++) {
                    f += sig[a * dim + b] * g[b];
                }
                acc[(size_t)i * dim + a] -= w * f / m[i];
            }
        }
    }
}

fsi_real ulsph_sp_energy(const fsi_ulsph *u)
{
    const struct ulsph_spoints *sp = &u->sp;
    const fsi_real G = u->prm.mat.mu, K = u->prm.mat.bulk, rho0 = u->prm.mat.prm.rho0;
    fsi_real e = 0;
    for (fsi_idx s = 0; s < sp->n; s++) {
        fsi_real ss = 0;
        for (int q = 0; q < 9; q++) {
            ss += sp->S[(size_t)s * 9 + q] * sp->S[(size_t)s * 9 + q];
        }
        const fsi_real dpr = K * (sp->rho[s] / rho0 - 1);
        e += sp->mass / sp->rho[s] * (ss / (4 * G) + dpr * dpr / (2 * K));
    }
    return e;
}
