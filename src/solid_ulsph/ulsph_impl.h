/* SPDX-License-Identifier: MIT
 * solid_ulsph/ulsph_impl.h - private: the UL solid's struct, the view passed to its stage kernels
 * and the per-dimension stages (ulsph_stages.h compiled once per dimension). */
#ifndef FSI_ULSPH_IMPL_H
#define FSI_ULSPH_IMPL_H
#include <math.h>
#include <mpi.h>

#include "core/kernel.h"
#include "core/tensor.h"
#include "core/nlist.h"
#include "core/halo.h"
#include "solid_ulsph/ulsph.h"

/* Borrowed pointers for one stage call; kernels write only to [0, n). */
struct ulsph_view {
    fsi_idx n;
    const fsi_real *x, *m, *fext;
    fsi_real *v, *rho, *S, *p, *acc;
    fsi_real *B;  /* [n dd] gradient correction (identity unless corrected) */
    fsi_real *G;  /* [n dd] sigma_i B_i / rho_i^2 (in-plane block) */
    fsi_real *R;  /* [n dd] artificial stress tensor (NULL unless selected) */
    fsi_real *dv; /* [n dim] conservative-smoothing increment */
    fsi_real *L;  /* [n dd] velocity gradient */
    fsi_real *V;  /* [owned + ghost] volume m / rho at the step start */
    fsi_real *drho; /* [n] density rate */
    const struct fsi_nlist *nl; /* pairs within (2 + skin) h at the build, rows in gid order */
    fsi_real rc2;               /* (2h)^2: the entries beyond it are skipped */
    fsi_real inv_h, gnorm;      /* 1 / h and the kernel's norm / h^2 */
    struct fsi_kernel ker;
    const struct fsi_ulsph_params *prm;
    fsi_real p0;    /* initial pressure -tr(S0)/3 [Pa] */
    fsi_real w_dp;  /* W(dp), artificial stress normalisation */
    const fsi_real *q; /* [n] particle quadrature fraction (NULL: 1) */
};

/* R = sum_k r_k q_k q_k^T over the principal stresses sigma_k > 0 of the symmetric in-plane
 * block @p sig (dim x dim), r_k = -coef sigma_k (coef = eta / rho^2). 2D in closed form, 3D by
 * cyclic Jacobi rotations. */
static inline void ulsph_art_stress(int dim, const fsi_real *sig, fsi_real coef, fsi_real *R)
{
    if (dim == 2) {
        const fsi_real a = sig[0], b = sig[1], d = sig[3];
        const fsi_real th = 0.5 * atan2(2 * b, a - d);
        const fsi_real c = cos(th), s = sin(th);
        const fsi_real s1 = c * c * a + 2 * s * c * b + s * s * d;
        const fsi_real s2 = s * s * a - 2 * s * c * b + c * c * d;
        const fsi_real r1 = s1 > 0 ? -coef * s1 : 0, r2 = s2 > 0 ? -coef * s2 : 0;
        R[0] = r1 * c * c + r2 * s * s;
        R[3] = r1 * s * s + r2 * c * c;
        R[1] = R[2] = (r1 - r2) * s * c;
        return;
    }
    fsi_real A[9], Q[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    for (int k = 0; k < 9; k++) {
        A[k] = sig[k];
    }
    for (int sweep = 0; sweep < 30; sweep++) {
        const fsi_real off = A[1] * A[1] + A[2] * A[2] + A[5] * A[5];
        const fsi_real diag = A[0] * A[0] + A[4] * A[4] + A[8] * A[8];
        if (off <= 1e-30 * diag || off == 0) {
            break;
        }
        for (int pq = 0; pq < 3; pq++) {
            const int p = pq == 2 ? 1 : 0, q = pq == 0 ? 1 : 2;
            const fsi_real apq = A[p * 3 + q];
            if (apq == 0) {
                continue;
            }
            const fsi_real theta = (A[q * 3 + q] - A[p * 3 + p]) / (2 * apq);
            const fsi_real t = (theta >= 0 ? 1 : -1) / (fabs(theta) + sqrt(theta * theta + 1));
            const fsi_real c = 1 / sqrt(t * t + 1), s = t * c;
            for (int k = 0; k < 3; k++) { /* A <- A J */
                const fsi_real akp = A[k * 3 + p], akq = A[k * 3 + q];
                A[k * 3 + p] = c * akp - s * akq;
                A[k * 3 + q] = s * akp + c * akq;
            }
            for (int k = 0; k < 3; k++) { /* A <- J^T A */
                const fsi_real apk = A[p * 3 + k], aqk = A[q * 3 + k];
                A[p * 3 + k] = c * apk - s * aqk;
                A[q * 3 + k] = s * apk + c * aqk;
            }
            for (int k = 0; k < 3; k++) { /* Q <- Q J */
                const fsi_real qkp = Q[k * 3 + p], qkq = Q[k * 3 + q];
                Q[k * 3 + p] = c * qkp - s * qkq;
                Q[k * 3 + q] = s * qkp + c * qkq;
            }
        }
    }
    for (int k = 0; k < 9; k++) {
        R[k] = 0;
    }
    for (int e = 0; e < 3; e++) {
        const fsi_real se = A[e * 4];
        if (se <= 0) {
            continue;
        }
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                R[r * 3 + c] += -coef * se * Q[r * 3 + e] * Q[c * 3 + e];
            }
        }
    }
}

/* The hypoelastic update S += dt (2 G dev(D) + W S - S W) (Jaumann rate) from the in-plane
 * velocity gradient L (dim x dim; plane strain: no out-of-plane motion); returns tr D. With
 * dt = 0, S is left alone. */
static inline fsi_real ulsph_jaumann(int dim, const fsi_real *L, fsi_real G, fsi_real dt,
                                     fsi_real *S)
{
    fsi_real D3[9] = {0}, W3[9] = {0};
    for (int a = 0; a < dim; a++) {
        for (int b = 0; b < dim; b++) {
            D3[a * 3 + b] = 0.5 * (L[a * dim + b] + L[b * dim + a]);
            W3[a * 3 + b] = 0.5 * (L[a * dim + b] - L[b * dim + a]);
        }
    }
    const fsi_real trD = D3[0] + D3[4] + D3[8];
    if (dt > 0) {
        fsi_real Sd[9];
        for (int a = 0; a < 3; a++) {
            for (int b = 0; b < 3; b++) {
                fsi_real ws = 0;
                for (int c = 0; c < 3; c++) {
                    ws += W3[a * 3 + c] * S[c * 3 + b] - S[a * 3 + c] * W3[c * 3 + b];
                }
                Sd[a * 3 + b] = 2 * G * (D3[a * 3 + b] - (a == b ? trD / 3 : 0)) + ws;
            }
        }
        for (int q = 0; q < 9; q++) {
            S[q] += dt * Sd[q];
        }
    }
    return trD;
}

/* Stress points (ulsph_spoints.c). */
struct ulsph_spoints {
    fsi_idx n;
    fsi_real *x;     /* [n dim] current positions */
    fsi_real *rho;   /* [n] density */
    fsi_real *S;     /* [n 9] deviatoric stress */
    fsi_real *sig;   /* [n dd] in-plane Cauchy stress */
    fsi_real mass;   /* alpha rho0 dp^dim each */
    fsi_real *q;     /* [n_particles] particle quadrature fraction */
    struct fsi_nlist nl; /* points -> particles within 2h */
    fsi_real *G;     /* [nb dim] gradient weights of the list slots */
    fsi_idx cap_G;
};

struct fsi_ulsph {
    struct fsi_ulsph_params prm;
    struct fsi_particles *ps;
    struct fsi_cellgrid grid;
    struct fsi_nlist nl; /* Verlet lists: pairs within (2 + skin) h of the build positions xb */
    fsi_real *xb;        /* [n_owned dim] owned positions at the last build */
    bool built;          /* lists valid (false: rebuild at the next search) */
    fsi_real *B, *G, *R, *dv, *L, *drho; /* scratch per particle */
    fsi_real *V;                         /* owned + ghost, as G and R */
    fsi_real p0;
    /* watched pairs (initial neighbours, i < j) */
    int64_t n_pairs;
    fsi_idx *pair;  /* [2 n_pairs] */
    fsi_real *len0; /* [n_pairs] */
    fsi_gid *pair_gid; /* decomposed: the partner's gid (pair[2k + 1] its local index, found
                        * again after each list build) */
    int64_t partners_build; /* the build the local partner indices belong to */
    fsi_real amax;  /* largest |a| of the last accel call */
    /* decomposed (fsi_ulsph_decompose): ghosts within the support of this rank's particles,
     * chosen again at every search, and their exchange plan */
    bool decomposed;
    MPI_Comm comm;
    struct fsi_halo *halo;
    fsi_idx cap_scr; /* particles (owned + ghost) G and R have room for */
    int f_ref, f_acc, f_fext, f_rho, f_S, f_p, f_disp, f_stress, f_vm;
    struct fsi_ulsph_stats stats;
    struct ulsph_spoints sp; /* n = 0 without stress points */
};

/* Every row of @p nl (n rows) in the gid order of its entries (ulsph.c). */
void ulsph_sort_rows(struct fsi_nlist *nl, const fsi_gid *gid, fsi_idx n);
fsi_err ulsph_sp_create(fsi_ulsph *u);
void ulsph_sp_destroy(struct ulsph_spoints *sp);
fsi_err ulsph_sp_update(fsi_ulsph *u, fsi_real dt);
void ulsph_sp_forces(fsi_ulsph *u);
fsi_real ulsph_sp_energy(const fsi_ulsph *u);
void ulsph_correction_2d(struct ulsph_view *w);
void ulsph_correction_3d(struct ulsph_view *w);
void ulsph_smooth_2d(struct ulsph_view *w);
void ulsph_smooth_3d(struct ulsph_view *w);
void ulsph_stress_2d(struct ulsph_view *w, fsi_real dt, struct fsi_ulsph_stats *st);
void ulsph_stress_3d(struct ulsph_view *w, fsi_real dt, struct fsi_ulsph_stats *st);
fsi_real ulsph_forces_2d(struct ulsph_view *w);
fsi_real ulsph_forces_3d(struct ulsph_view *w);

/* The moment matrix of ulsph_correction is inverted where it is near I (a positive trace,
 * |det M| > 0.05 (tr M/dim)^dim); elsewhere B = I (the uncorrected gradient). */
#define UL_B_COND                                                                                  \
    ((struct fsi_inv_cond){                                                                        \
        .sign = 1, .signed_det = false, .rtol = 0.05, .fallback = FSI_INV_FALLBACK_IDENTITY})

#endif /* FSI_ULSPH_IMPL_H */
