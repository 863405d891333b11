/* SPDX-License-Identifier: MIT
 * contact/contact_pcg.c - Lagrange multipliers by an active-set loop around SUNDIALS PCG.
 *
 * With u_k the normal relative velocity before any impulse and b_k = -(g_k / dt + u_k), the
 * multipliers of the active set A solve W_AA lambda_A = b_A, W = G M^-1 G^T, applied matrix-free
 * (impulses into a velocity scratch, then their normal relative velocities), Jacobi-
 * preconditioned (diag W = 1/m_a + 1/m_b). Starting from the constraints that would penetrate
 * without impulses, the loop drops members whose multiplier came out negative and adds the
 * constraints still penetrating, until neither happens. W_AA is singular for redundant
 * constraints: it is regularised by 1e-8 diag W (least-norm in the limit), and a convergence
 * failure of PCG is not fatal -- the active-set test on the resulting impulses decides.
 * On several ranks the multipliers of every rank's constraints form one N_VParallel vector, the
 * operator completes each velocity change through the ghost pinballs (contact_sum_ghost_dv), and
 * the active-set decisions and the residual are reduced, so every rank takes the same steps. */
#include <math.h>
#include <string.h>

#include <nvector/nvector_parallel.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_iterative.h>
#include <sunlinsol/sunlinsol_pcg.h>

#include "contact/contact_impl.h"
#include "core/comm.h"
#include "core/mem.h"

#define PCG_REG 1e-8 /* relative regularisation of W_AA while the active set is sought */

struct pcg_data {
    fsi_contact *c;
    const fsi_idx *act; /* active constraint indices */
    fsi_idx na;
    fsi_real reg;       /* PCG_REG, then 0 for the final refinement */
};

/* z = W_AA v. */
static int atimes(void *data, N_Vector v, N_Vector z)
{
    struct pcg_data *pd = data;
    fsi_contact *c = pd->c;
    const int dim = c->dim;
    const sunrealtype *vp = N_VGetArrayPointer(v);
    sunrealtype *zp = N_VGetArrayPointer(z);
    const bool ranks = c->comm != MPI_COMM_NULL;
    if (ranks) { /* other ranks' constraints reach this rank's pinballs through their ghosts */
        memset(c->dv, 0, (size_t)c->npin * dim * sizeof(fsi_real));
    }
    for (fsi_idx q = 0; !ranks && q < pd->na; q++) { /* clear the touched entries only */
        const struct ccons *k = &c->cons[pd->act[q]];
        memset(c->dv + (size_t)k->a * dim, 0, dim * sizeof(fsi_real));
        if (k->b >= 0) {
            memset(c->dv + (size_t)k->b * dim, 0, dim * sizeof(fsi_real));
        }
    }
    for (fsi_idx q = 0; q < pd->na; q++) {
        const struct ccons *k = &c->cons[pd->act[q]];
        const fsi_real ia = inv_mass(c, k->a), ib = k->b >= 0 ? inv_mass(c, k->b) : 0;
        for (int d = 0; d < dim; d++) {
            c->dv[(size_t)k->a * dim + d] += ia * vp[q] * k->n[d];
            if (k->b >= 0) {
                c->dv[(size_t)k->b * dim + d] -= ib * vp[q] * k->n[d];
            }
        }
    }
    if (ranks && c->ex_n && contact_sum_ghost_dv(c, c->dv) != FSI_OK) {
        return -1; /* (no ghost pinballs: every pair involves one rank's pinballs only) */
    }
    for (fsi_idx q = 0; q < pd->na; q++) {
        const struct ccons *k = &c->cons[pd->act[q]];
        fsi_real s = 0;
        for (int d = 0; d < dim; d++) {
            s += (c->dv[(size_t)k->a * dim + d] - (k->b >= 0 ? c->dv[(size_t)k->b * dim + d] : 0)) *
                 k->n[d];
        }
        /* Tikhonov term: W_AA is singular for redundant constraints and the gaps need not be
         * consistent with it; the regularised system is SPD, and a multiplier it drives
         * negative leaves the active set */
        zp[q] = s + pd->reg * k->w * vp[q];
    }
    return 0;
}

static int psolve(void *data, N_Vector r, N_Vector z, sunrealtype tol, int lr)
{
    (void)tol;
    (void)lr;
    struct pcg_data *pd = data;
    const sunrealtype *rp = N_VGetArrayPointer(r);
    sunrealtype *zp = N_VGetArrayPointer(z);
    for (fsi_idx q = 0; q < pd->na; q++) {
        zp[q] = rp[q] / pd->c->cons[pd->act[q]].w;
    }
    return 0;
}

/* Normal relative velocity of every candidate with the current velocities plus the impulses
 * lambda (in c->cons[].lam) applied through dv (collective on several ranks). */
static fsi_err rates(fsi_contact *c, const fsi_real *u0, fsi_real dt, fsi_real *r)
{
    const int dim = c->dim;
    memset(c->dv, 0, (size_t)c->npin * dim * sizeof(fsi_real));
    for (fsi_idx q = 0; q < c->ncons; q++) {
        const struct ccons *k = &c->cons[q];
        if (k->lam == 0) {
            continue;
        }
        const fsi_real ia = inv_mass(c, k->a), ib = k->b >= 0 ? inv_mass(c, k->b) : 0;
        for (int d = 0; d < dim; d++) {
            c->dv[(size_t)k->a * dim + d] += ia * k->lam * k->n[d];
            if (k->b >= 0) {
                c->dv[(size_t)k->b * dim + d] -= ib * k->lam * k->n[d];
            }
        }
    }
    if (c->comm != MPI_COMM_NULL && c->ex_n) {
        FSI_CALL(contact_sum_ghost_dv(c, c->dv));
    }
    for (fsi_idx q = 0; q < c->ncons; q++) {
        const struct ccons *k = &c->cons[q];
        fsi_real s = u0[q];
        for (int d = 0; d < dim; d++) {
            s += (c->dv[(size_t)k->a * dim + d] - (k->b >= 0 ? c->dv[(size_t)k->b * dim + d] : 0)) *
                 k->n[d];
        }
        r[q] = k->g / dt + s;
    }
    return FSI_OK;
}

/* Several ranks: the sum (op MPI_SUM), maximum or logical or of @p v over the ranks. */
static fsi_err reduce(const fsi_contact *c, void *v, MPI_Datatype t, MPI_Op op)
{
    if (c->comm == MPI_COMM_NULL) {
        return FSI_OK;
    }
    FSI_CALL(fsi_comm_allreduce(c->comm, MPI_IN_PLACE, v, 1, t, op));
    return FSI_OK;
}

/* Solve W_AA lambda_A = b_A (+ reg diag W) with PCG from zero, or from the current multipliers
 * if @p warm; multipliers into c->cons[].lam. */
static fsi_err pcg(fsi_contact *c, const fsi_idx *act, fsi_idx na, const fsi_real *u0, fsi_real dt,
                   fsi_real reg, bool warm)
{
    /* the multipliers of all ranks are one vector (N_VParallel: its dot products reduce) */
    int64_t n_all = na;
    FSI_CALL(reduce(c, &n_all, MPI_INT64_T, MPI_SUM));
    N_Vector x = c->comm != MPI_COMM_NULL
                     ? N_VNew_Parallel(c->comm, (sunindextype)na, (sunindextype)n_all, c->sunctx)
                     : N_VNew_Serial((sunindextype)na, c->sunctx);
    N_Vector b = x ? N_VClone(x) : NULL;
    SUNLinearSolver LS =
        b ? SUNLinSol_PCG(x, SUN_PREC_LEFT, (int)fmin((double)n_all + 10, 1000), c->sunctx) : NULL;
    struct pcg_data pd = {c, act, na, reg};
    int flag = -1;
    if (LS && SUNLinSolSetATimes(LS, &pd, atimes) == 0 &&
        SUNLinSolSetPreconditioner(LS, &pd, NULL, psolve) == 0 && SUNLinSolInitialize(LS) == 0 &&
        SUNLinSolSetup(LS, NULL) == 0) {
        sunrealtype *bp = N_VGetArrayPointer(b), *xp = N_VGetArrayPointer(x);
        for (fsi_idx q = 0; q < na; q++) {
            bp[q] = -(c->cons[act[q]].g / dt + u0[act[q]]);
            xp[q] = warm ? c->cons[act[q]].lam : 0;
        }
        flag = SUNLinSolSolve(LS, NULL, x, b, c->prm.tol * sqrt((fsi_real)n_all));
        c->st.iterations += SUNLinSolNumIters(LS);
        int ok = flag >= 0;
        for (fsi_idx q = 0; warm && q < na; q++) {
            ok = ok && xp[q] >= 0;
        }
        if (reduce(c, &ok, MPI_INT, MPI_LAND) != FSI_OK) {
            ok = 0;
        }
        for (fsi_idx q = 0; q < na && (ok || !warm); q++) {
            c->cons[act[q]].lam = xp[q];
        }
        if (warm) {
            flag = 0; /* a failed refinement keeps the regularised multipliers */
        }
    }
    if (LS) {
        SUNLinSolFree(LS);
    }
    if (b) {
        N_VDestroy(b);
    }
    if (x) {
        N_VDestroy(x);
    }
    FSI_CHECK(flag >= 0, FSI_ERR_SUNDIALS, "contact PCG failed with flag %d on %d constraints", flag,
              (int)na);
    return FSI_OK;
}

fsi_err contact_solve_pcg(fsi_contact *c, fsi_real dt)
{
    const int dim = c->dim;
    const fsi_idx m = c->ncons;
    c->st.iterations = 0;
    c->st.residual = 0;
    int64_t m_all = m; /* ranks without constraints take part in the others' solve */
    FSI_CALL(reduce(c, &m_all, MPI_INT64_T, MPI_SUM));
    if (m_all == 0) {
        return FSI_OK;
    }
    if (!c->sunctx) {
        FSI_CHECK(SUNContext_Create(NULL, &c->sunctx) == 0, FSI_ERR_SUNDIALS,
                  "SUNContext_Create failed");
    }
    if ((fsi_idx)c->npin > c->cap_dv) {
        fsi_free(c->dv);
        c->dv = fsi_malloc("contact pcg", (size_t)c->npin * dim, sizeof(fsi_real));
        FSI_CHECK(c->dv, FSI_ERR_MEM, "cannot allocate the PCG scratch");
        c->cap_dv = c->npin;
    }
    fsi_real *u0 = fsi_malloc("contact pcg", (size_t)m + 1, sizeof(fsi_real));
    fsi_real *r = fsi_malloc("contact pcg", (size_t)m + 1, sizeof(fsi_real));
    fsi_idx *act = fsi_malloc("contact pcg", (size_t)m + 1, sizeof(fsi_idx));
    uint8_t *in = fsi_malloc("contact pcg", (size_t)m + 1, 1);
    fsi_err e = FSI_OK;
    FSI_CHECK_GOTO(u0 && r && act && in, e, FSI_ERR_MEM, out, "cannot allocate the PCG system");
    for (fsi_idx q = 0; q < m; q++) {
        struct ccons *k = &c->cons[q];
        fsi_real w[3];
        rel_vel(c, k, w);
        u0[q] = 0;
        for (int d = 0; d < dim; d++) {
            u0[q] += w[d] * k->n[d];
        }
        in[q] = k->w > 0 && k->g / dt + u0[q] < 0;
    }
    const fsi_real tol = c->prm.tol;
    for (int outer = 0; outer < 100; outer++) {
        fsi_idx na = 0;
        for (fsi_idx q = 0; q < m; q++) {
            if (in[q]) {
                act[na++] = q;
            } else {
                c->cons[q].lam = 0;
            }
        }
        int64_t na_all = na;
        FSI_CALL_GOTO(reduce(c, &na_all, MPI_INT64_T, MPI_SUM), e, out);
        if (na_all > 0) {
            FSI_CALL_GOTO(pcg(c, act, na, u0, dt, PCG_REG, false), e, out);
        }
        int changed = 0;
        for (fsi_idx q = 0; q < m; q++) { /* drop negative multipliers */
            if (in[q] && c->cons[q].lam < 0) {
                in[q] = 0;
                c->cons[q].lam = 0;
                changed = 1;
            }
        }
        FSI_CALL_GOTO(reduce(c, &changed, MPI_INT, MPI_LOR), e, out);
        if (changed) {
            continue;
        }
        FSI_CALL_GOTO(rates(c, u0, dt, r), e, out);
        fsi_real res = 0;
        for (fsi_idx q = 0; q < m; q++) { /* add constraints still penetrating */
            if (!in[q] && c->cons[q].w > 0 && r[q] < -tol) {
                in[q] = 1;
                changed = 1;
            }
            res = fmax(res, in[q] ? fabs(r[q]) : fmax(0.0, -r[q]));
        }
        FSI_CALL_GOTO(reduce(c, &res, MPI_DOUBLE, MPI_MAX), e, out);
        FSI_CALL_GOTO(reduce(c, &changed, MPI_INT, MPI_LOR), e, out);
        c->st.residual = res;
        if (!changed) {
            break;
        }
    }
    { /* refine without regularisation on the final active set */
        fsi_idx na = 0;
        for (fsi_idx q = 0; q < m; q++) {
            if (in[q]) {
                act[na++] = q;
            }
        }
        int64_t na_all = na;
        FSI_CALL_GOTO(reduce(c, &na_all, MPI_INT64_T, MPI_SUM), e, out);
        if (na_all > 0) {
            FSI_CALL_GOTO(pcg(c, act, na, u0, dt, 0, true), e, out);
        }
    }
    for (fsi_idx q = 0; q < m; q++) { /* apply the impulses */
        struct ccons *k = &c->cons[q];
        if (k->lam > 0) {
            fsi_real J[3];
            for (int d = 0; d < dim; d++) {
                J[d] = k->lam * k->n[d];
            }
            apply(c, k, J);
        }
    }
out:
    fsi_free(u0);
    fsi_free(r);
    fsi_free(act);
    fsi_free(in);
    return e;
}
