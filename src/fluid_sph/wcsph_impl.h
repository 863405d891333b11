/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph_impl.h - private: the model struct, the view passed to the stage kernels and
 * the per-dimension stage functions (wcsph_stages.h compiled once per dimension by
 * wcsph_stages2.c and wcsph_stages3.c). */
#ifndef FSI_WCSPH_IMPL_H
#define FSI_WCSPH_IMPL_H
#include "core/kernel.h"
#include "core/nlist.h"
#include "fluid_sph/wcsph.h"
#include "fluid_sph/wcsph_eos.h"

/* Pairs closer than this fraction of h are skipped and counted (no direction to push along). */
#define WCSPH_R_MIN 1e-6
/* Regularisation of 1/r^2 in the viscous terms: r^2 + WCSPH_ETA2 h^2 (Monaghan 1992). */
#define WCSPH_ETA2 0.01

/* Borrowed pointers for one stage call. Fluid arrays span owned + ghost particles (indices from
 * the lists); kernels write only to owned entries [0, nf) (or [0, nw) for walls). */
struct wcsph_view {
    const struct fsi_wcsph_params *prm;
    struct fsi_kernel ker;
    struct fsi_wcsph_eos eos;
    fsi_idx nf; /* owned fluid particles */
    const fsi_real *restrict xf, *restrict vf, *restrict mf, *restrict rhof, *restrict pf;
    fsi_real *restrict gradrho; /* dim per particle; written by the gradient stage */
    fsi_real *restrict acc, *restrict drho;
    fsi_idx nw; /* owned wall particles (0 without walls) */
    const fsi_real *restrict xw, *restrict vw, *restrict aw, *restrict mw;
    fsi_real *restrict pw, *restrict rhow, *restrict vext;
    const struct fsi_nlist *ff, *fw, *wf; /* fw, wf unused when nw == 0 and no wall set */
    bool walls;
};

struct fsi_wcsph {
    struct fsi_wcsph_params prm;
    struct fsi_wcsph_eos eos;
    struct fsi_kernel ker;
    struct fsi_particles *fl, *wl; /* wl NULL without walls */
    int f_rho, f_p, f_acc, f_drho, f_grad;
    int w_p, w_rho, w_acc, w_vext;
    struct fsi_cellgrid grid_f, grid_w;
    struct fsi_nlist ff, fw, wf;
    struct fsi_wcsph_stats stats;
};

/* Renormalised density gradient for delta-SPH (Antuono et al. 2010) on owned fluid particles. */
void wcsph_density_gradient_2d(const struct wcsph_view *w);
void wcsph_density_gradient_3d(const struct wcsph_view *w);
/* Adami pressure, density and no-slip velocity on owned wall particles. */
void wcsph_wall_extrapolate_2d(const struct wcsph_view *w);
void wcsph_wall_extrapolate_3d(const struct wcsph_view *w);
/* Continuity and momentum rates on owned fluid particles; add to the counts in @p st and return
 * the local index of the first particle with a non-finite rate (-1 if none). */
fsi_idx wcsph_rates_2d(const struct wcsph_view *w, struct fsi_wcsph_stats *st);
fsi_idx wcsph_rates_3d(const struct wcsph_view *w, struct fsi_wcsph_stats *st);

#endif /* FSI_WCSPH_IMPL_H */
