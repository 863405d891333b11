/* SPDX-License-Identifier: MIT
 * solid_fe/fe_continuum.c - the plane-strain continuum elements: one-point quadrilateral with
 * physical hourglass stabilisation, constant-strain triangle (docs/fe.md, "Elements").
 *
 * Both are total Lagrangian: F = sum_I x_I (x) b_I with the reference gradients b_I = dN_I/dX
 * (the quadrilateral's mean gradients, Flanagan & Belytschko 1981: b_I = (Y_{I+1} - Y_{I-1},
 * X_{I-1} - X_{I+1}) / (2 A0), exact for any linear field and orthogonal to the hourglass vector
 * h = (1, -1, 1, -1)), P = P(F) from materials/material.h with F33 = 1, and the nodal internal
 * force f_I = A0 P b_I.
 *
 * Hourglass (quadrilateral). The generalised hourglass displacement Q = sum_I gamma_I x_I with
 * gamma_I = (h_I - (h.X) b_Ix - (h.Y) b_Iy) / 4 vanishes for every linear field; in the element's
 * co-rotated frame, q = R^T Q with R the rotation of the polar decomposition of F (angle
 * phi = atan2(F21 - F12, F11 + F22)), the hourglass energy is W_hg = 1/2 q . K q. K is the
 * hourglass block of the incompatible-mode element QM6 (Wilson's modes 1 - xi^2, 1 - eta^2 with
 * Taylor's constant-Jacobian correction, so it passes the patch test), condensed statically and
 * computed once per element in the reference configuration: for a rectangle of sides a x b it is
 * diag(4/3 E' b/a, 4/3 E' a/b), E' = E/(1 - nu^2), the exact energy of pure bending in plane
 * strain (Belytschko & Bindeman 1991's ASQBI for rectangles). The force is the exact gradient of
 * W_hg, including the rotation's dependence on the nodes:
 *   f_I = gamma_I R K q + (q . K J q) dphi/dx_I,   J q = (q_y, -q_x),
 *   dphi/dx_I = ((F11 + F22) (-b_Iy, b_Ix) - (F21 - F12) (b_Ix, b_Iy)) / ((F11 + F22)^2 + (F21 -
 * F12)^2), so the total force and the total moment of the hourglass forces vanish (momentum and
 * angular momentum are conserved) and the energy is conserved by the time integrator's standards.
 */
#include <math.h>
#include <string.h>

#include "core/tensor.h"
#include "solid_fe/fe_impl.h"

#define M_PI_3 1.04719755119659774615 /* pi / 3 */

static const fsi_real HG[4] = {1, -1, 1, -1};
static const fsi_real XI[4] = {-1, 1, 1, -1}, ETA[4] = {-1, -1, 1, 1};

/* F (3x3, F33 = 1) from the current positions of @p nn nodes and their gradients b. */
static void defgrad(int nn, const fsi_idx *c, const fsi_real *x, const fsi_real *b, fsi_real F[9])
{
    fsi_real f[4] = {0, 0, 0, 0};
    for (int I = 0; I < nn; I++) {
        const fsi_real *xi = x + 2 * (size_t)c[I];
        for (int r = 0; r < 2; r++) {
            for (int s = 0; s < 2; s++) {
                f[r * 2 + s] += xi[r] * b[2 * I + s];
            }
        }
    }
    F[0] = f[0], F[1] = f[1], F[2] = 0;
    F[3] = f[2], F[4] = f[3], F[5] = 0;
    F[6] = 0, F[7] = 0, F[8] = 1;
}

/* Velocity gradient dF/dt likewise (2x2 in a 3x3, zero third row and column). */
static void defgrad_rate(int nn, const fsi_idx *c, const fsi_real *v, const fsi_real *b,
                         fsi_real Fd[9])
{
    defgrad(nn, c, v, b, Fd);
    Fd[8] = 0;
}

/* Rayleigh stiffness damping: P_d = beta F (C : sym(F^T dF/dt)), the elastic moduli's viscous
 * stress (zero when beta = 0). */
static void damping_stress(const struct fsi_fe *fe, const fsi_real F[9], const fsi_real Fd[9],
                           fsi_real Pd[9])
{
    fsi_real Ed[9], Sd[9];
    fsi_mat_tmul(3, F, Fd, Ed);
    for (int r = 0; r < 3; r++) {
        for (int s = r + 1; s < 3; s++) {
            const fsi_real m = 0.5 * (Ed[r * 3 + s] + Ed[s * 3 + r]);
            Ed[r * 3 + s] = Ed[s * 3 + r] = m;
        }
    }
    const fsi_real beta = fe->prm.rayleigh_beta;
    const fsi_real lt = fe->lam * (Ed[0] + Ed[4] + Ed[8]);
    for (int k = 0; k < 9; k++) {
        Sd[k] = beta * 2.0 * fe->mu * Ed[k];
    }
    for (int d = 0; d < 3; d++) {
        Sd[d * 4] += beta * lt;
    }
    fsi_mat_mul(3, F, Sd, Pd);
}

/* Material stress at one point: P (3x3), the stored energy density, and the plastic work
 * density S : dEp of this call (J2: the history is committed). Returns -1 for a bad F. */
static int point_stress(const struct fsi_material *mat, const fsi_real F[9], fsi_real *hist,
                        fsi_real P[9], fsi_real *w, fsi_real *dwp)
{
    fsi_real h0[FSI_MAT_NHIST];
    *dwp = 0;
    if (hist) {
        memcpy(h0, hist, sizeof h0);
    }
    if (fsi_material_pk1(mat, F, hist, P) != 0) {
        *w = 0;
        return -1;
    }
    *w = fsi_material_energy(mat, F, hist);
    if (hist && hist[6] != h0[6]) {
        fsi_real Fi[9], S[9];
        fsi_mat_inv(3, F, Fi);
        fsi_mat_mul(3, Fi, P, S);
        /* Voigt xx yy zz yz xz xy, tensor components: shear counts twice */
        static const int rc[6] = {0, 4, 8, 5, 2, 1};
        for (int v = 0; v < 6; v++) {
            *dwp += (v < 3 ? 1.0 : 2.0) * S[rc[v]] * (hist[v] - h0[v]);
        }
    }
    return 0;
}

static void count_bad(struct fsi_fe_stats *st, fsi_idx e)
{
    if (st->n_bad++ == 0) {
        st->first_bad = e;
    }
}

fsi_real fe_quad_forces(const struct fsi_fe *fe, const struct fe_view *w, fsi_idx first,
                        fsi_real *e_strain, fsi_real *plastic_work, struct fsi_fe_stats *st)
{
    const struct fe_quads *q = &fe->q;
    const struct fsi_material *mat = &fe->prm.mat;
    const bool j2 = mat->prm.model == FSI_MAT_J2;
    const bool damp = fe->prm.rayleigh_beta > 0;
    fsi_real ehg = 0;
    for (fsi_idx k = 0; k < q->n; k++) {
        const fsi_idx *c = q->conn + 4 * (size_t)k;
        const fsi_real *b = q->b + 8 * (size_t)k, *g = q->gam + 4 * (size_t)k;
        const fsi_real *K = q->khg + 3 * (size_t)k;
        const fsi_real A0 = q->A0[k];
        fsi_real F[9], P[9], W, dwp;
        defgrad(4, c, w->x, b, F);
        if (point_stress(mat, F, j2 ? q->hist + (size_t)k * FSI_MAT_NHIST : NULL, P, &W, &dwp)) {
            count_bad(st, first + k);
            continue;
        }
        fsi_real Pd[9] = {0};
        if (damp) {
            fsi_real Fd[9];
            defgrad_rate(4, c, w->v, b, Fd);
            damping_stress(fe, F, Fd, Pd);
        }
        /* hourglass: Q, its co-rotated q, the energy and both force terms */
        fsi_real Q[2] = {0, 0}, Qd[2] = {0, 0};
        for (int I = 0; I < 4; I++) {
            for (int d = 0; d < 2; d++) {
                Q[d] += g[I] * w->x[2 * (size_t)c[I] + d];
                Qd[d] += g[I] * w->v[2 * (size_t)c[I] + d];
            }
        }
        const fsi_real ra = F[3] - F[1], rb = F[0] + F[4], r2 = ra * ra + rb * rb;
        const fsi_real rn = sqrt(r2), cp = rb / rn, sp = ra / rn;
        const fsi_real ql[2] = {cp * Q[0] + sp * Q[1], -sp * Q[0] + cp * Q[1]};
        const fsi_real Kq[2] = {K[0] * ql[0] + K[1] * ql[1], K[1] * ql[0] + K[2] * ql[1]};
        const fsi_real whg = 0.5 * (ql[0] * Kq[0] + ql[1] * Kq[1]);
        const fsi_real RKq[2] = {cp * Kq[0] - sp * Kq[1], sp * Kq[0] + cp * Kq[1]};
        const fsi_real dwdphi = Kq[0] * ql[1] - Kq[1] * ql[0]; /* q . K J q */
        fsi_real RKqd[2] = {0, 0};
        if (damp) { /* beta R K R^T dQ/dt */
            const fsi_real qd[2] = {cp * Qd[0] + sp * Qd[1], -sp * Qd[0] + cp * Qd[1]};
            const fsi_real Kqd[2] = {K[0] * qd[0] + K[1] * qd[1], K[1] * qd[0] + K[2] * qd[1]};
            RKqd[0] = fe->prm.rayleigh_beta * (cp * Kqd[0] - sp * Kqd[1]);
            RKqd[1] = fe->prm.rayleigh_beta * (sp * Kqd[0] + cp * Kqd[1]);
        }
        for (int I = 0; I < 4; I++) {
            const fsi_real bx = b[2 * I], by = b[2 * I + 1];
            const fsi_real dphi[2] = {(rb * -by - ra * bx) / r2, (rb * bx - ra * by) / r2};
            const size_t o = 2 * (size_t)c[I];
            for (int d = 0; d < 2; d++) {
                const fsi_real fm = A0 * (P[d * 3] * bx + P[d * 3 + 1] * by);
                const fsi_real fd = A0 * (Pd[d * 3] * bx + Pd[d * 3 + 1] * by) + g[I] * RKqd[d];
                w->fint[o + d] += fm + g[I] * RKq[d] + dwdphi * dphi[d] + fd;
                w->fdamp[3 * (size_t)c[I] + d] += fd;
            }
        }
        e_strain[first + k] = A0 * W + whg;
        plastic_work[first + k] += A0 * dwp;
        ehg += whg;
    }
    return ehg;
}

void fe_tri_forces(const struct fsi_fe *fe, const struct fe_view *w, fsi_idx first,
                   fsi_real *e_strain, fsi_real *plastic_work, struct fsi_fe_stats *st)
{
    const struct fe_tris *t = &fe->t;
    const struct fsi_material *mat = &fe->prm.mat;
    const bool j2 = mat->prm.model == FSI_MAT_J2;
    const bool damp = fe->prm.rayleigh_beta > 0;
    for (fsi_idx k = 0; k < t->n; k++) {
        const fsi_idx *c = t->conn + 3 * (size_t)k;
        const fsi_real *b = t->b + 6 * (size_t)k;
        const fsi_real A0 = t->A0[k];
        fsi_real F[9], P[9], W, dwp;
        defgrad(3, c, w->x, b, F);
        if (point_stress(mat, F, j2 ? t->hist + (size_t)k * FSI_MAT_NHIST : NULL, P, &W, &dwp)) {
            count_bad(st, first + k);
            continue;
        }
        fsi_real Pd[9] = {0};
        if (damp) {
            fsi_real Fd[9];
            defgrad_rate(3, c, w->v, b, Fd);
            damping_stress(fe, F, Fd, Pd);
        }
        for (int I = 0; I < 3; I++) {
            const fsi_real bx = b[2 * I], by = b[2 * I + 1];
            const size_t o = 2 * (size_t)c[I];
            for (int d = 0; d < 2; d++) {
                const fsi_real fd = A0 * (Pd[d * 3] * bx + Pd[d * 3 + 1] * by);
                w->fint[o + d] += A0 * (P[d * 3] * bx + P[d * 3 + 1] * by) + fd;
                w->fdamp[3 * (size_t)c[I] + d] += fd;
            }
        }
        e_strain[first + k] = A0 * W;
        plastic_work[first + k] += A0 * dwp;
    }
}

/* Mean gradients b (4 x 2) and area of the quadrilateral X (4 x 2). */
static fsi_real quad_gradients(const fsi_real X[8], fsi_real b[8])
{
    const fsi_real A = 0.5 * ((X[4] - X[0]) * (X[7] - X[3]) - (X[5] - X[1]) * (X[6] - X[2]));
    for (int I = 0; I < 4; I++) {
        const int n = (I + 1) % 4, p = (I + 3) % 4;
        b[2 * I] = (X[2 * n + 1] - X[2 * p + 1]) / (2.0 * A);
        b[2 * I + 1] = (X[2 * p] - X[2 * n]) / (2.0 * A);
    }
    return A;
}

/* Gradients b (3 x 2) and area of the triangle X (3 x 2). */
static fsi_real tri_gradients(const fsi_real X[6], fsi_real b[6])
{
    const fsi_real A = 0.5 * ((X[2] - X[0]) * (X[5] - X[1]) - (X[3] - X[1]) * (X[4] - X[0]));
    for (int I = 0; I < 3; I++) {
        const int n = (I + 1) % 3, p = (I + 2) % 3;
        b[2 * I] = (X[2 * n + 1] - X[2 * p + 1]) / (2.0 * A);
        b[2 * I + 1] = (X[2 * p] - X[2 * n]) / (2.0 * A);
    }
    return A;
}

/* Solve the n x n system A x = b in place (Gaussian elimination, partial pivoting); n <= 4. */
static void solve_small(int n, fsi_real *A, fsi_real *x, int nrhs)
{
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int r = c + 1; r < n; r++) {
            if (fabs(A[r * n + c]) > fabs(A[p * n + c])) {
                p = r;
            }
        }
        for (int k = 0; k < n; k++) {
            const fsi_real t = A[c * n + k];
            A[c * n + k] = A[p * n + k];
            A[p * n + k] = t;
        }
        for (int k = 0; k < nrhs; k++) {
            const fsi_real t = x[c * nrhs + k];
            x[c * nrhs + k] = x[p * nrhs + k];
            x[p * nrhs + k] = t;
        }
        for (int r = c + 1; r < n; r++) {
            const fsi_real f = A[r * n + c] / A[c * n + c];
            for (int k = c; k < n; k++) {
                A[r * n + k] -= f * A[c * n + k];
            }
            for (int k = 0; k < nrhs; k++) {
                x[r * nrhs + k] -= f * x[c * nrhs + k];
            }
        }
    }
    for (int c = n - 1; c >= 0; c--) {
        for (int k = 0; k < nrhs; k++) {
            fsi_real s = x[c * nrhs + k];
            for (int j = c + 1; j < n; j++) {
                s -= A[c * n + j] * x[j * nrhs + k];
            }
            x[c * nrhs + k] = s / A[c * n + c];
        }
    }
}

void fe_quad_qm6_hourglass(const fsi_real X[8], fsi_real lam, fsi_real mu, fsi_real k[3])
{
    /* 12 dofs: u_x, u_y of the 4 nodes, then of the modes 1 - xi^2 and 1 - eta^2 */
    fsi_real Kf[12 * 12] = {0};
    const fsi_real D[3][3] = {{lam + 2 * mu, lam, 0}, {lam, lam + 2 * mu, 0}, {0, 0, mu}};
    fsi_real J0[4] = {0, 0, 0, 0};
    for (int I = 0; I < 4; I++) { /* dX/dxi at the centre */
        for (int r = 0; r < 2; r++) {
            J0[r * 2] += X[2 * I + r] * XI[I] / 4;
            J0[r * 2 + 1] += X[2 * I + r] * ETA[I] / 4;
        }
    }
    const fsi_real gp = 1.0 / sqrt(3.0);
    for (int p = 0; p < 4; p++) {
        const fsi_real xi = XI[p] * gp, eta = ETA[p] * gp;
        fsi_real dN[4][2], J[4] = {0, 0, 0, 0};
        for (int I = 0; I < 4; I++) {
            dN[I][0] = XI[I] * (1 + eta * ETA[I]) / 4;
            dN[I][1] = ETA[I] * (1 + xi * XI[I]) / 4;
            for (int r = 0; r < 2; r++) {
                J[r * 2] += X[2 * I + r] * dN[I][0];
                J[r * 2 + 1] += X[2 * I + r] * dN[I][1];
            }
        }
        const fsi_real det = J[0] * J[3] - J[1] * J[2];
        /* gradients: G = J^-T dN (nodes), (det0/det) J0^-T dN (modes; det0 cancels) */
        fsi_real G[6][2];
        for (int I = 0; I < 4; I++) {
            G[I][0] = (J[3] * dN[I][0] - J[2] * dN[I][1]) / det;
            G[I][1] = (-J[1] * dN[I][0] + J[0] * dN[I][1]) / det;
        }
        const fsi_real dM[2][2] = {{-2 * xi, 0}, {0, -2 * eta}};
        for (int a = 0; a < 2; a++) {
            G[4 + a][0] = (J0[3] * dM[a][0] - J0[2] * dM[a][1]) / det;
            G[4 + a][1] = (-J0[1] * dM[a][0] + J0[0] * dM[a][1]) / det;
        }
        fsi_real B[3][12] = {{0}};
        for (int I = 0; I < 6; I++) {
            B[0][2 * I] = G[I][0];
            B[1][2 * I + 1] = G[I][1];
            B[2][2 * I] = G[I][1];
            B[2][2 * I + 1] = G[I][0];
        }
        for (int r = 0; r < 12; r++) {
            for (int s = 0; s < 12; s++) {
                fsi_real acc = 0;
                for (int i = 0; i < 3; i++) {
                    for (int j = 0; j < 3; j++) {
                        acc += B[i][r] * D[i][j] * B[j][s];
                    }
                }
                Kf[r * 12 + s] += acc * det;
            }
        }
    }
    /* condense the modes: Kc = Kuu - Kua Kaa^-1 Kau; only its hourglass block is wanted */
    fsi_real H[8][2] = {{0}};
    for (int I = 0; I < 4; I++) {
        H[2 * I][0] = HG[I];
        H[2 * I + 1][1] = HG[I];
    }
    fsi_real KuH[8][2] = {{0}}, KaH[4 * 2];
    for (int r = 0; r < 8; r++) {
        for (int c = 0; c < 2; c++) {
            for (int s = 0; s < 8; s++) {
                KuH[r][c] += Kf[r * 12 + s] * H[s][c];
            }
        }
    }
    for (int a = 0; a < 4; a++) {
        for (int c = 0; c < 2; c++) {
            KaH[a * 2 + c] = 0;
            for (int s = 0; s < 8; s++) {
                KaH[a * 2 + c] += Kf[(8 + a) * 12 + s] * H[s][c];
            }
        }
    }
    fsi_real Kaa[16], Y[8];
    for (int a = 0; a < 4; a++) {
        for (int b2 = 0; b2 < 4; b2++) {
            Kaa[a * 4 + b2] = Kf[(8 + a) * 12 + 8 + b2];
        }
    }
    memcpy(Y, KaH, sizeof Y);
    solve_small(4, Kaa, Y, 2); /* Y = Kaa^-1 Kau H */
    fsi_real Kh[2][2];
    for (int c = 0; c < 2; c++) {
        for (int d = 0; d < 2; d++) {
            fsi_real acc = 0;
            for (int r = 0; r < 8; r++) {
                acc += H[r][c] * KuH[r][d];
            }
            for (int a = 0; a < 4; a++) {
                acc -= KaH[a * 2 + c] * Y[a * 2 + d];
            }
            Kh[c][d] = acc;
        }
    }
    k[0] = Kh[0][0];
    k[1] = 0.5 * (Kh[0][1] + Kh[1][0]);
    k[2] = Kh[1][1];
}

void fe_quad_reference(const struct fsi_fe *fe, const fsi_real X[8], fsi_idx k)
{
    const struct fe_quads *q = &fe->q;
    fsi_real *b = q->b + 8 * (size_t)k, *g = q->gam + 4 * (size_t)k;
    q->A0[k] = quad_gradients(X, b);
    fsi_real hx = 0, hy = 0;
    for (int I = 0; I < 4; I++) {
        hx += HG[I] * X[2 * I];
        hy += HG[I] * X[2 * I + 1];
    }
    for (int I = 0; I < 4; I++) {
        g[I] = 0.25 * (HG[I] - hx * b[2 * I] - hy * b[2 * I + 1]);
    }
    fe_quad_qm6_hourglass(X, fe->lam, fe->mu, q->khg + 3 * (size_t)k);
}

/* Largest eigenvalue of a symmetric 3x3 matrix (row-major), by the trigonometric solution of
 * its characteristic cubic (Smith 1961). */
static fsi_real sym3_max_eig(const fsi_real a[9])
{
    const fsi_real p1 = a[1] * a[1] + a[2] * a[2] + a[5] * a[5];
    const fsi_real q = (a[0] + a[4] + a[8]) / 3.0;
    if (p1 == 0) {
        return fmax(a[0], fmax(a[4], a[8]));
    }
    const fsi_real p2 =
        (a[0] - q) * (a[0] - q) + (a[4] - q) * (a[4] - q) + (a[8] - q) * (a[8] - q) + 2.0 * p1;
    const fsi_real p = sqrt(p2 / 6.0);
    fsi_real B[9];
    for (int k = 0; k < 9; k++) {
        B[k] = (a[k] - (k % 4 == 0 ? q : 0)) / p;
    }
    const fsi_real r =
        0.5 * (B[0] * (B[4] * B[8] - B[5] * B[7]) - B[1] * (B[3] * B[8] - B[5] * B[6]) +
               B[2] * (B[3] * B[7] - B[4] * B[6]));
    const fsi_real phi = r <= -1 ? M_PI_3 : r >= 1 ? 0 : acos(r) / 3.0;
    return q + 2.0 * p * cos(phi);
}

/* Highest frequency squared of a one-point element with nodal masses m_I (exact): its
 * stiffness A B^T C B has, over the lumped masses, the eigenvalues of A C S with
 * S = B M^-1 B^T (3x3, Voigt xx yy xy with engineering shear), i.e. of the symmetric
 * A L^T S L, C = L L^T (plane-strain moduli). */
static fsi_real onepoint_omega2(const struct fsi_fe *fe, int nn, const fsi_real *b, fsi_real A,
                                const fsi_real *m)
{
    fsi_real sxx = 0, syy = 0, sxy = 0;
    for (int I = 0; I < nn; I++) {
        sxx += b[2 * I] * b[2 * I] / m[I];
        syy += b[2 * I + 1] * b[2 * I + 1] / m[I];
        sxy += b[2 * I] * b[2 * I + 1] / m[I];
    }
    const fsi_real S[9] = {sxx, 0, sxy, 0, syy, sxy, sxy, sxy, sxx + syy};
    const fsi_real l11 = sqrt(fe->lam + 2 * fe->mu), l21 = fe->lam / l11;
    const fsi_real l22 = sqrt(fe->lam + 2 * fe->mu - l21 * l21), l33 = sqrt(fe->mu);
    const fsi_real L[9] = {l11, 0, 0, l21, l22, 0, 0, 0, l33};
    fsi_real SL[9], T[9];
    fsi_mat_mul(3, S, L, SL);
    fsi_mat_tmul(3, L, SL, T); /* L^T S L */
    return A * sym3_max_eig(T);
}

static void gather(int nn, const fsi_idx *c, const fsi_real *x, fsi_real *xe)
{
    for (int I = 0; I < nn; I++) {
        xe[2 * I] = x[2 * (size_t)c[I]];
        xe[2 * I + 1] = x[2 * (size_t)c[I] + 1];
    }
}

void fe_quad_omega2(const struct fsi_fe *fe, const fsi_real *x, fsi_real *om2, fsi_idx first)
{
    const struct fe_quads *q = &fe->q;
    for (fsi_idx k = 0; k < q->n; k++) {
        fsi_real xe[8], b[8];
        gather(4, q->conn + 4 * (size_t)k, x, xe);
        const fsi_real A = quad_gradients(xe, b);
        const fsi_real *m = q->m4 + 4 * (size_t)k;
        const fsi_real *K = q->khg + 3 * (size_t)k, *g = q->gam + 4 * (size_t)k;
        /* hourglass: K (x) gamma gamma^T over the masses has the eigenvalues of
         * K sum_I gamma_I^2 / m_I; the sum of the two maxima bounds the element's */
        const fsi_real tr = K[0] + K[2], df = K[0] - K[2];
        const fsi_real kmax = 0.5 * (tr + sqrt(df * df + 4 * K[1] * K[1]));
        fsi_real g2m = 0;
        for (int I = 0; I < 4; I++) {
            g2m += g[I] * g[I] / m[I];
        }
        om2[first + k] = A > 0 ? onepoint_omega2(fe, 4, b, A, m) + kmax * g2m : INFINITY;
    }
}

void fe_tri_omega2(const struct fsi_fe *fe, const fsi_real *x, fsi_real *om2, fsi_idx first)
{
    const struct fe_tris *t = &fe->t;
    const fsi_real rho = fe->prm.mat.prm.rho0;
    for (fsi_idx k = 0; k < t->n; k++) {
        fsi_real xe[6], b[6];
        gather(3, t->conn + 3 * (size_t)k, x, xe);
        const fsi_real A = tri_gradients(xe, b);
        const fsi_real m3 = rho * t->A0[k] / 3.0, m[3] = {m3, m3, m3};
        om2[first + k] = A > 0 ? onepoint_omega2(fe, 3, b, A, m) : INFINITY;
    }
}

void fe_continuum_output(const struct fsi_fe *fe, const fsi_real *x, fsi_real *stress, fsi_real *vm,
                         fsi_real *peeq)
{
    const struct fsi_material *mat = &fe->prm.mat;
    const bool j2 = mat->prm.model == FSI_MAT_J2;
    const fsi_idx nq = fe->q.n;
    for (fsi_idx e = 0; e < nq + fe->t.n; e++) {
        const bool quad = e < nq;
        const fsi_idx k = quad ? e : e - nq;
        const fsi_real *b = quad ? fe->q.b + 8 * (size_t)k : fe->t.b + 6 * (size_t)k;
        const fsi_idx *c = quad ? fe->q.conn + 4 * (size_t)k : fe->t.conn + 3 * (size_t)k;
        const fsi_real *hist = NULL;
        if (j2) {
            hist = (quad ? fe->q.hist : fe->t.hist) + (size_t)k * FSI_MAT_NHIST;
        }
        fsi_real F[9], P[9], h7[FSI_MAT_NHIST] = {0};
        defgrad(quad ? 4 : 3, c, x, b, F);
        if (hist) {
            memcpy(h7, hist, sizeof h7);
        }
        fsi_real *sig = stress + 9 * (size_t)e;
        if (fsi_material_pk1(mat, F, j2 ? h7 : NULL, P) != 0) {
            memset(sig, 0, 9 * sizeof(fsi_real));
        } else {
            fsi_material_cauchy(F, P, sig);
        }
        vm[e] = fsi_von_mises3(sig);
        peeq[e] = hist ? hist[6] : 0;
    }
}
