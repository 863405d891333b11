/* SPDX-License-Identifier: MIT
 * solid_tlsph/tlsph_impl.h - private: the model struct, the view passed to stage kernels and
 * the per-dimension stage functions (tlsph_stages.h compiled once per dimension). */
#ifndef FSI_TLSPH_IMPL_H
#define FSI_TLSPH_IMPL_H
#include <math.h>

#include "core/kernel.h"
#include "core/tensor.h"
#include "solid_tlsph/tlsph.h"

/* Reference bonds, CSR over owned particles (j: local index, ghosts allowed). */
struct tlsph_bonds {
    fsi_idx n;         /* particles */
    fsi_idx *off;      /* [n + 1] */
    fsi_idx *j;        /* [nb] */
    fsi_real *g;       /* [nb * dim] grad W(X_j - X_i), uncorrected; first-order weights only
                        * (NULL with quadratic ones, whose set-up and refits recompute it:
                        * tlsph_grad0) */
    fsi_real *kw;      /* [nb] W(|X_j - X_i|) / |X_j - X_i|^2, the hourglass terms' bond factor
                        * (stored so that the force pass divides once per bond, not three times);
                        * the fits recompute W from the kernel (tlsph_w0) */
    uint8_t *broken;   /* [nb] 1 once broken */
    fsi_idx *n_intact; /* [n] intact bonds per particle */
    fsi_idx *n_init;   /* [n] bonds at creation */
    /* quadratic gradients only (NULL otherwise): the weights gamma_ij of
     *   F_i = sum_j V0_j (x_j - x_i) (x) gamma_ij,
     * exact for every displacement field of degree <= 2 (moving least squares with the basis
     * m = (R, R (x) R) of R = X_j - X_i, weights V0_j W_ij: gamma_ij = W_ij [I 0] M_i^-1 m_ij,
     * M_i = sum_j V0_j W_ij m_ij m_ij^T). The first-order L_i g_ij is exact for linear fields
     * only, and at a free surface, where the neighbourhood is one-sided, a bending field's
     * gradient comes out O(h) too small there: plates too soft in bending (cases/README.md).
     * The internal force is the derivative of sum_i V0_i Psi(F_i):
     *   f_i = sum_j V0_i V0_j (P_i gamma_ij - P_j gamma_ji),
     * so momentum and angular momentum stay exact. */
    fsi_real *gam;     /* [nb * dim] */
    fsi_real *gamr;    /* [nb * dim] gamma_ji, the partner's weight of the bond (tlsph_qreverse;
                        * a ghost partner's from its owner's fit, sent by the halo) */
    fsi_real *qC;      /* [capacity * NQ * dim] each particle's fit: gamma_ij = W_ij C_i^T m_ij / h */
    uint8_t *qok;      /* [capacity] 1 where the fit is regular, else gamma = L g */
};

/* Stress points (Dyka 1995; Rabczuk, Belytschko & Xiao 2004) in total-Lagrangian form: a second
 * set of quadrature points at the centres of the particle lattice's full cells. Each carries
 *   F_s = sum_j x_j (x) G_sj,  G_sj = V_j L_s g_sj - phi_sj c_s,  c_s = sum_k V_k L_s g_sk,
 * with g_sj = grad W(X_j - X_s), Shepard weights phi_sj = V_j W_sj / sum_k V_k W_sk and
 * L_s = (sum_j V_j g_sj (x) (X_j - Xs~))^-1, Xs~ = sum_j phi_sj X_j. This F is exact for linear
 * motions (sum_j G_sj = 0, sum_j X_j (x) G_sj = I). The internal force is the derivative of the
 * quadrature of the stored energy, f_j = -sum_s w_s P_s G_sj, so momentum and angular momentum
 * stay exact. Quadrature weights: w_s = alpha dp^dim per point and q_i V0_i per particle with
 * q_i = 1 - alpha n_i / 2^dim (n_i: points at the corners of particle i's cells), so the weights
 * sum to the body's volume; alpha = 1/2. G depends on the reference configuration only. */
#define TLSPH_SP_ALPHA 0.5

struct tlsph_spoints {
    fsi_idx n;       /* stress points */
    fsi_real *X;     /* [n * dim] reference positions */
    fsi_real vol;    /* quadrature weight of each point [m^dim] */
    fsi_idx *off;    /* [n + 1] CSR over points */
    fsi_idx *j;      /* [nb] particles within the support */
    fsi_real *G;     /* [nb * dim] */
    fsi_idx *toff;   /* [n_owned + n_ghost + 1] transpose: particle j -> slots */
    fsi_idx *tk;     /* [nb] bond slot k (of point ts[..]) */
    fsi_idx *ts;     /* [nb] the point owning that slot */
    fsi_real *F, *P; /* [n * dim * dim] */
    fsi_real *hist;  /* [n * FSI_MAT_NHIST] */
    fsi_real *q;     /* [n_particles] particle quadrature fraction q_i */
    fsi_real *f;     /* [capacity * dim] sum_s P_s G_sj per particle, ghosts included (their
                      * shares go to the owners: fsi_halo_backward_add) */
};

/* Borrowed pointers for one stage call; kernels write only to [0, n). */
struct tlsph_view {
    fsi_idx n;
    const fsi_real *X, *x, *v, *m, *vol;
    fsi_real *L, *F, *P, *B, *acc, *hist;
    uint8_t *failed; /* [n] set by the stress stage: 1 if the particle carries no stress */
    const fsi_real *fext;
    struct tlsph_bonds *b;
    struct tlsph_spoints *sp; /* NULL without stress points */
    const struct fsi_tlsph_params *prm;
    struct fsi_kernel ker; /* the reference kernel (the fits' W0) */
    fsi_real c0;           /* P-wave speed of the material */
};

/* grad W(X_j - X_i) of the reference kernel into @p g, by the same arithmetic as when the
 * bonds were made (tlsph.c build_bonds), so stored and recomputed values agree bit for bit. */
static inline void tlsph_grad0(const struct fsi_kernel *ker, const fsi_real *Xi,
                               const fsi_real *Xj, int dim, fsi_real *g)
{
    fsi_real R[FSI_MAXDIM], r2 = 0;
    for (int d = 0; d < dim; d++) {
        R[d] = Xj[d] - Xi[d];
        r2 += R[d] * R[d];
    }
    const fsi_real r = sqrt(r2);
    const fsi_real dw = fsi_kernel_dwdr(ker, r);
    for (int d = 0; d < dim; d++) {
        g[d] = dw * R[d] / r;
    }
}

/* W0 of the bond from X_i to X_j, by the same arithmetic as when the bonds were made (so a fit
 * redone after fracture or a restart is bit for bit the one at set-up). */
static inline fsi_real tlsph_w0(const struct fsi_kernel *ker, const fsi_real *Xi,
                                const fsi_real *Xj, int dim)
{
    fsi_real r2 = 0;
    for (int d = 0; d < dim; d++) {
        const fsi_real R = Xj[d] - Xi[d];
        r2 += R * R;
    }
    return fsi_kernel_w(ker, sqrt(r2));
}

struct fsi_tlsph {
    struct fsi_tlsph_params prm;
    struct fsi_particles *ps;
    struct tlsph_bonds bonds;
    struct tlsph_spoints spoints; /* n = 0 without stress points */
    fsi_real *L, *B;              /* per particle dim*dim: correction and q P L */
    uint8_t *failed;              /* per particle: failed material (see tlsph_failed) */
    int f_ref, f_acc, f_fext, f_vol, f_F, f_P, f_hist, f_disp, f_stress, f_vm, f_rho, f_dmg;
    struct fsi_tlsph_stats stats;
    fsi_real hg_energy; /* last hourglass energy estimate */
    fsi_real c_hg;      /* the energy form's bond-spring wave speed (hg_wave_speed) [m/s] */
    bool refit;         /* bonds broke in the last stress pass (quadratic fits to send) */
    fsi_halo *halo;     /* ghost exchange when decomposed (borrowed; NULL on one rank) */
    int64_t *ck_pairs;  /* broken bonds as (gid, partner gid) pairs for checkpoints */
    size_t cap_pairs;   /* pairs allocated */
};

/* A particle that lost bonds fails (carries no stress, stores no energy) when too few bonds are
 * left to define a gradient or its remaining bonds give an inverted F (F3: 3x3 completion). */
static inline bool tlsph_failed(const struct tlsph_bonds *b, fsi_idx i, int dim,
                                const fsi_real F3[9])
{
    if (b->n_intact[i] >= b->n_init[i]) {
        return false;
    }
    if (b->n_intact[i] <= dim) {
        return true;
    }
    const fsi_real J = F3[0] * (F3[4] * F3[8] - F3[5] * F3[7]) -
                       F3[1] * (F3[3] * F3[8] - F3[5] * F3[6]) +
                       F3[2] * (F3[3] * F3[7] - F3[4] * F3[6]);
    return !(J > 0 && isfinite(J));
}

void tlsph_correction_2d(struct tlsph_view *w, const uint8_t *which);
void tlsph_correction_3d(struct tlsph_view *w, const uint8_t *which);
void tlsph_defgrad_2d(struct tlsph_view *w, struct fsi_tlsph_stats *st);
void tlsph_defgrad_3d(struct tlsph_view *w, struct fsi_tlsph_stats *st);
void tlsph_stress_2d(struct tlsph_view *w, struct fsi_tlsph_stats *st);
void tlsph_stress_3d(struct tlsph_view *w, struct fsi_tlsph_stats *st);
fsi_real tlsph_forces_2d(struct tlsph_view *w);
void tlsph_sp_stress_2d(struct tlsph_view *w, struct fsi_tlsph_stats *st);
void tlsph_sp_stress_3d(struct tlsph_view *w, struct fsi_tlsph_stats *st);
void tlsph_sp_forces_2d(struct tlsph_view *w, fsi_idx nt);
void tlsph_sp_forces_3d(struct tlsph_view *w, fsi_idx nt);
fsi_real tlsph_forces_3d(struct tlsph_view *w);
void tlsph_qreverse_2d(struct tlsph_view *w, const uint8_t *which);
void tlsph_qreverse_3d(struct tlsph_view *w, const uint8_t *which);
void tlsph_hg_stress_2d(struct tlsph_view *w);
void tlsph_hg_stress_3d(struct tlsph_view *w);

/* The moment matrix of tlsph_correction is inverted where it is near -I (a negative trace,
 * |det M| > 0.05 (|tr M|/dim)^dim); elsewhere L falls back to -I/m, m = -tr M/dim (or -I). */
#define TLSPH_L_COND                                                                               \
    ((struct fsi_inv_cond){                                                                        \
        .sign = -1, .signed_det = false, .rtol = 0.05, .fallback = FSI_INV_FALLBACK_ISOTROPIC})

#endif /* FSI_TLSPH_IMPL_H */
