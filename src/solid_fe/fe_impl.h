/* SPDX-License-Identifier: MIT
 * solid_fe/fe_impl.h - the FE model's private data and the element kernels' interface.
 *
 * Elements are kept in blocks of one type each (quadrilaterals, triangles, beams; the model's
 * element index runs through them in that order), each block a struct of arrays of reference
 * data computed at create. Kernels (fe_continuum.c, fe_beam.c) loop over one block, read the
 * node fields through a view and accumulate into the internal-force arrays; they never allocate
 * or print, and count bad elements in the stats. */
#ifndef FSI_FE_IMPL_H
#define FSI_FE_IMPL_H
#include "solid_fe/fe.h"

#define FE_MAX_FIBRES 31
#define FE_FIX_NORMAL 8 /* constraint u . n = 0 with the node's normal (beside enum fsi_fe_dof) */

/* Quadrilaterals: one point, hourglass stabilised. */
struct fe_quads {
    fsi_idx n;
    fsi_idx *conn;  /* 4 per element, counter-clockwise */
    fsi_real *A0;   /* reference area [m^2] */
    fsi_real *b;    /* mean shape-function gradients dN_I/dX: 8 per element (I-major, x y) */
    fsi_real *gam;  /* hourglass projection vectors gamma_I, 4 per element */
    fsi_real *khg;  /* hourglass stiffness K (K11, K12, K22) [N/m per m of depth] */
    fsi_real *m4;   /* the element's shares of the lumped nodal masses, 4 per element [kg/m] */
    fsi_real *hist; /* FSI_MAT_NHIST per element (J2) */
};

/* Triangles: constant strain. */
struct fe_tris {
    fsi_idx n;
    fsi_idx *conn; /* 3 per element, counter-clockwise */
    fsi_real *A0;
    fsi_real *b; /* 6 per element */
    fsi_real *hist;
};

/* Co-rotational Euler-Bernoulli beams. */
struct fe_beams {
    fsi_idx n;
    fsi_idx *conn;  /* 2 per element */
    fsi_real *L0;   /* reference length [m] */
    fsi_real *cs0;  /* cos, sin of the reference chord angle, 2 per element */
    fsi_real *hist; /* J2: 2 Gauss points x n_fibres x FSI_MAT_NHIST per element */
    fsi_real *sect; /* per element, from the last force pass: N, M at the two Gauss points,
                     * top and bottom fibre stress (averaged over the Gauss points) */
};
#define FE_SECT 5 /* N, M_g0, M_g1, sigma_top, sigma_bottom */

/* Borrowed node data for the kernels. */
struct fe_view {
    fsi_idx n;
    const fsi_real *X, *x, *v; /* 2 per node */
    const fsi_real *th, *om;   /* beams: rotation and angular velocity (NULL without) */
    fsi_real *fint, *mint;     /* accumulated internal forces (mint: beams) */
    fsi_real *fdamp;           /* 3 per node: the stiffness-damping part of fint, mint */
};

struct fsi_fe {
    struct fsi_fe_params prm;
    struct fsi_particles *ps;
    int f_ref, f_acc, f_fext, f_fint, f_reac, f_disp;
    int f_rot, f_omega, f_alpha, f_mom, f_mint, f_reac_m, f_jrot; /* beams (-1 otherwise) */
    fsi_real lam, mu, ep; /* Lame constants and the plane-strain modulus E/(1 - nu^2) [Pa] */
    char source[256];

    fsi_idx n_elems;
    int n_blocks;
    struct fsi_fe_block blocks[3];
    struct fe_quads q;
    struct fe_tris t;
    struct fe_beams bm;
    int n_fibres;
    fsi_real fib_eta[FE_MAX_FIBRES], fib_w[FE_MAX_FIBRES]; /* the section rule on [-1, 1] */
    int64_t *elem_tag;                                     /* per model element */
    int64_t *elem_line;
    fsi_real *e_strain;     /* per element: stored energy at the last force pass */
    fsi_real *plastic_work; /* per element: plastic dissipation so far */
    fsi_real strain, hourglass, damping_work;
    fsi_real *fdamp; /* 3 per node */
    fsi_real *om2;   /* per element: the stable-step frequency bound (scratch) */

    /* constraints: per node a mask (enum fsi_fe_dof | FE_FIX_NORMAL) and a unit normal */
    uint8_t *fix;
    fsi_real *fix_n;

    fsi_idx n_faces;
    struct fsi_fe_face *faces;

    /* physical groups of the mesh: their nodes and faces (CSR over groups) */
    int n_groups;
    char (*group_name)[FSI_FE_NAME];
    fsi_idx *gn_off, *gn; /* nodes */
    fsi_idx *gf_off, *gf; /* faces */

    int n_cell;
    struct fsi_fe_cell_field cell[8];
    fsi_real *cell_data; /* every cell field, contiguous */

    struct fsi_fe_stats stats;
};

/* Kernels (fe_continuum.c, fe_beam.c): internal forces of one block, the stored energy and
 * plastic work per element added into e_strain / plastic_work (indexed by model element from
 * @p first); return the hourglass energy of the block. */
fsi_real fe_quad_forces(const struct fsi_fe *fe, const struct fe_view *w, fsi_idx first,
                        fsi_real *e_strain, fsi_real *plastic_work, struct fsi_fe_stats *st);
void fe_tri_forces(const struct fsi_fe *fe, const struct fe_view *w, fsi_idx first,
                   fsi_real *e_strain, fsi_real *plastic_work, struct fsi_fe_stats *st);
void fe_beam_forces(const struct fsi_fe *fe, const struct fe_view *w, fsi_idx first,
                    fsi_real *e_strain, fsi_real *plastic_work, struct fsi_fe_stats *st);
/** Reference data of quadrilateral k from its nodes X (4 x 2): area, gradients, hourglass. */
void fe_quad_reference(const struct fsi_fe *fe, const fsi_real X[8], fsi_idx k);
/** The QM6 hourglass stiffness (K11, K12, K22) of a quadrilateral X (4 x 2, counter-clockwise)
 *  in plane strain with Lame constants lam, mu (exposed for the unit tests through fe.c). */
void fe_quad_qm6_hourglass(const fsi_real X[8], fsi_real lam, fsi_real mu, fsi_real k[3]);
/** Stable-step bounds omega_e^2 [1/s^2] of the elements of each block, into om2 (model order). */
void fe_quad_omega2(const struct fsi_fe *fe, const fsi_real *x, fsi_real *om2, fsi_idx first);
void fe_tri_omega2(const struct fsi_fe *fe, const fsi_real *x, fsi_real *om2, fsi_idx first);
void fe_beam_omega2(const struct fsi_fe *fe, const struct fe_view *w, fsi_real *om2, fsi_idx first);
/** Continuum output: Cauchy stress (9), von Mises and equivalent plastic strain at the element
 *  centre (history copied, not advanced). */
void fe_continuum_output(const struct fsi_fe *fe, const fsi_real *x, fsi_real *stress, fsi_real *vm,
                         fsi_real *peeq);

#endif /* FSI_FE_IMPL_H */
