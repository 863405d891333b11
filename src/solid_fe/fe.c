/* SPDX-License-Identifier: MIT
 * solid_fe/fe.c - the FE model's lifecycle: parameters, node set and fields, element blocks and
 * their reference data, lumped masses and rotational inertias, cell fields, the checkpoint state,
 * accessors. Faces, groups and loads are in fe_faces.c, the stages in fe_stages.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/mem.h"
#include "core/particles.h"
#include "solid_fe/fe_impl.h"

fsi_err fe_build_faces(fsi_fe *fe); /* fe_faces.c */
fsi_err fe_build_groups(fsi_fe *fe, const struct fsi_fe_mesh *mesh, const fsi_idx *node_of,
                        const fsi_idx *elem_of); /* fe_faces.c */

static fsi_err check_params(const struct fsi_fe_params *p, int mdim)
{
    FSI_CHECK(p->mat.c0 > 0 && p->mat.prm.rho0 > 0, FSI_ERR_ARG, "material not initialised");
    FSI_CHECK(p->rayleigh_alpha >= 0 && p->rayleigh_beta >= 0 &&
                  isfinite(p->rayleigh_alpha + p->rayleigh_beta),
              FSI_ERR_CONFIG, "Rayleigh damping alpha %g, beta %g must be >= 0", p->rayleigh_alpha,
              p->rayleigh_beta);
    if (mdim == 1) {
        FSI_CHECK(p->thickness > 0 && isfinite(p->thickness), FSI_ERR_CONFIG,
                  "beams: thickness %g must be > 0", p->thickness);
        FSI_CHECK(p->n_fibres == 0 ||
                      (p->n_fibres >= 5 && p->n_fibres <= FE_MAX_FIBRES && p->n_fibres % 2 == 1),
                  FSI_ERR_CONFIG, "beams: %d fibres through the thickness (odd, 5 .. %d)",
                  p->n_fibres, FE_MAX_FIBRES);
        FSI_CHECK(p->rot_inertia_scale == 0 ||
                      (p->rot_inertia_scale >= 1 && isfinite(p->rot_inertia_scale)),
                  FSI_ERR_CONFIG, "beams: rotational inertia scale %g must be >= 1",
                  p->rot_inertia_scale);
    }
    return FSI_OK;
}

/* Gauss-Lobatto points and weights on [-1, 1] (n >= 2): the ends and the roots of P'_{n-1},
 * by Newton's iteration on x P_N - P_{N-1} from the Chebyshev-Lobatto points (N = n - 1),
 * weights 2 / (N (N + 1) P_N(x)^2). */
static void lobatto(int n, fsi_real *x, fsi_real *w)
{
    const int N = n - 1;
    for (int i = 0; i < n; i++) {
        fsi_real xi = -cos(3.14159265358979323846 * i / N), pn = 1;
        for (int it = 0; it < 100; it++) {
            fsi_real p0 = 1, p1 = xi;
            for (int k = 2; k <= N; k++) {
                const fsi_real p2 = ((2 * k - 1) * xi * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            pn = p1;
            const fsi_real dx = (xi * p1 - p0) / (n * p1);
            xi -= dx;
            if (fabs(dx) < 1e-16) {
                break;
            }
        }
        x[i] = xi;
        w[i] = 2.0 / (N * (N + 1) * pn * pn);
    }
}

/* The fibres through the section, eta in [-1, 1] (n odd >= 5): Gauss-Lobatto with (n + 1)/2
 * points on each half, the axis fibre shared. Exact for the elastic stress (polynomial) and for
 * the fully plastic one (constant on each half, kinked at the axis), and the surface fibres are
 * points of the rule (first yield). */
static void section_fibres(int n, fsi_real *eta, fsi_real *w)
{
    const int m = (n + 1) / 2;
    fsi_real x[FE_MAX_FIBRES], v[FE_MAX_FIBRES];
    lobatto(m, x, v);
    for (int i = 0; i < n; i++) {
        eta[i] = w[i] = 0;
    }
    for (int i = 0; i < m; i++) { /* [-1, 0] and [0, 1]: eta = (x -+ 1)/2, weight v/2 */
        eta[i] = 0.5 * (x[i] - 1);
        w[i] += 0.5 * v[i];
        eta[m - 1 + i] = 0.5 * (x[i] + 1);
        w[m - 1 + i] += 0.5 * v[i];
    }
}

static fsi_err register_fields(fsi_fe *fe, bool beams)
{
    struct fsi_particles *ps = fe->ps;
    const int R = FSI_F_RESTART, O = FSI_F_OUTPUT;
    struct {
        const char *name;
        int ncomp, flags;
        const char *unit;
        int *id;
        bool beam;
    } fields[] = {
        {FSI_FE_F_REF, 2, R, "m", &fe->f_ref, false},
        {FSI_FE_F_ACC, 2, R, "m/s^2", &fe->f_acc, false},
        {FSI_FE_F_FEXT, 2, 0, "N/m", &fe->f_fext, false},
        {FSI_FE_F_FINT, 2, 0, "N/m", &fe->f_fint, false},
        {FSI_FE_F_REACTION, 2, O, "N/m", &fe->f_reac, false},
        {FSI_FE_F_DISP, 2, O, "m", &fe->f_disp, false},
        {FSI_FE_F_ROT, 1, R | O, "rad", &fe->f_rot, true},
        {FSI_FE_F_OMEGA, 1, R | O, "rad/s", &fe->f_omega, true},
        {FSI_FE_F_ALPHA, 1, R, "rad/s^2", &fe->f_alpha, true},
        {FSI_FE_F_MOMENT, 1, 0, "N", &fe->f_mom, true},
        {FSI_FE_F_MINT, 1, 0, "N", &fe->f_mint, true},
        {FSI_FE_F_REACTION_M, 1, O, "N", &fe->f_reac_m, true},
        {FSI_FE_F_JROT, 1, 0, "kg m", &fe->f_jrot, true},
    };
    for (size_t k = 0; k < sizeof fields / sizeof fields[0]; k++) {
        *fields[k].id = -1;
        if (fields[k].beam && !beams) {
            continue;
        }
        FSI_CHECK(fsi_particles_find(ps, fields[k].name) < 0, FSI_ERR_ARG,
                  "the node set already has a field '%s'", fields[k].name);
        FSI_CALL(fsi_particles_register(ps, fields[k].name, FSI_T_REAL, fields[k].ncomp,
                                        fields[k].unit, fields[k].flags, fields[k].id));
    }
    return FSI_OK;
}

/* Element blocks: counts, arrays, model element order (quads, triangles, beams). */
static fsi_err alloc_blocks(fsi_fe *fe, fsi_idx nq, fsi_idx nt, fsi_idx nb, fsi_idx nnodes)
{
    const bool j2 = fe->prm.mat.prm.model == FSI_MAT_J2;
    const size_t nh = FSI_MAT_NHIST, ne = (size_t)(nq + nt + nb);
    struct fe_quads *q = &fe->q;
    struct fe_tris *t = &fe->t;
    struct fe_beams *b = &fe->bm;
    q->n = nq;
    t->n = nt;
    b->n = nb;
    fe->n_elems = (fsi_idx)ne;
    q->conn = fsi_malloc("fe elements", 4 * (size_t)nq + 1, sizeof(fsi_idx));
    q->A0 = fsi_malloc("fe elements", (size_t)nq + 1, sizeof(fsi_real));
    q->b = fsi_malloc("fe elements", 8 * (size_t)nq + 1, sizeof(fsi_real));
    q->gam = fsi_malloc("fe elements", 4 * (size_t)nq + 1, sizeof(fsi_real));
    q->khg = fsi_malloc("fe elements", 3 * (size_t)nq + 1, sizeof(fsi_real));
    q->m4 = fsi_malloc("fe elements", 4 * (size_t)nq + 1, sizeof(fsi_real));
    q->hist = fsi_malloc("fe history", (j2 ? nh * (size_t)nq : 0) + 1, sizeof(fsi_real));
    t->conn = fsi_malloc("fe elements", 3 * (size_t)nt + 1, sizeof(fsi_idx));
    t->A0 = fsi_malloc("fe elements", (size_t)nt + 1, sizeof(fsi_real));
    t->b = fsi_malloc("fe elements", 6 * (size_t)nt + 1, sizeof(fsi_real));
    t->hist = fsi_malloc("fe history", (j2 ? nh * (size_t)nt : 0) + 1, sizeof(fsi_real));
    b->conn = fsi_malloc("fe elements", 2 * (size_t)nb + 1, sizeof(fsi_idx));
    b->L0 = fsi_malloc("fe elements", (size_t)nb + 1, sizeof(fsi_real));
    b->cs0 = fsi_malloc("fe elements", 2 * (size_t)nb + 1, sizeof(fsi_real));
    b->sect = fsi_malloc("fe elements", FE_SECT * (size_t)nb + 1, sizeof(fsi_real));
    b->hist = fsi_malloc("fe history", (j2 ? 2 * nh * fe->n_fibres * (size_t)nb : 0) + 1,
                         sizeof(fsi_real));
    fe->elem_tag = fsi_malloc("fe elements", ne + 1, sizeof(int64_t));
    fe->elem_line = fsi_malloc("fe elements", ne + 1, sizeof(int64_t));
    fe->e_strain = fsi_malloc("fe elements", ne + 1, sizeof(fsi_real));
    fe->plastic_work = fsi_malloc("fe elements", ne + 1, sizeof(fsi_real));
    fe->om2 = fsi_malloc("fe scratch", ne + 1, sizeof(fsi_real));
    fe->fdamp = fsi_malloc("fe scratch", 3 * (size_t)nnodes + 1, sizeof(fsi_real));
    fe->fix = fsi_malloc("fe constraints", (size_t)nnodes + 1, 1);
    fe->fix_n = fsi_malloc("fe constraints", 2 * (size_t)nnodes + 1, sizeof(fsi_real));
    FSI_CHECK(q->conn && q->A0 && q->b && q->gam && q->khg && q->m4 && q->hist && t->conn &&
                  t->A0 && t->b && t->hist && b->conn && b->L0 && b->cs0 && b->sect && b->hist &&
                  fe->elem_tag && fe->elem_line && fe->e_strain && fe->plastic_work && fe->om2 &&
                  fe->fdamp && fe->fix && fe->fix_n,
              FSI_ERR_MEM, "cannot allocate %zu elements", ne);
    const int types[3] = {FSI_FE_QUAD4, FSI_FE_TRI3, FSI_FE_BEAM2};
    const int npe[3] = {4, 3, 2};
    const fsi_idx cnt[3] = {nq, nt, nb};
    const fsi_idx *conn[3] = {q->conn, t->conn, b->conn};
    fsi_idx first = 0;
    for (int k = 0; k < 3; k++) {
        if (cnt[k] > 0) {
            fe->blocks[fe->n_blocks++] = (struct fsi_fe_block){.type = types[k],
                                                               .nodes_per_elem = npe[k],
                                                               .first = first,
                                                               .n = cnt[k],
                                                               .conn = conn[k]};
        }
        first += cnt[k];
    }
    return FSI_OK;
}

/* Reference data and lumped masses of every element (nodes already in the set). */
static void build_elements(fsi_fe *fe)
{
    struct fsi_particles *ps = fe->ps;
    const fsi_real *X = fsi_particles_real(ps, fe->f_ref);
    fsi_real *m = fsi_particles_real(ps, ps->f_m);
    const fsi_real rho = fe->prm.mat.prm.rho0;
    const fsi_real gp = 1.0 / sqrt(3.0);
    static const fsi_real XI[4] = {-1, 1, 1, -1}, ETA[4] = {-1, -1, 1, 1};
    for (fsi_idx k = 0; k < fe->q.n; k++) {
        const fsi_idx *c = fe->q.conn + 4 * (size_t)k;
        fsi_real Xe[8], mI[4] = {0, 0, 0, 0};
        for (int I = 0; I < 4; I++) {
            Xe[2 * I] = X[2 * (size_t)c[I]];
            Xe[2 * I + 1] = X[2 * (size_t)c[I] + 1];
        }
        fe_quad_reference(fe, Xe, k);
        /* row-sum lumping: m_I = rho int N_I dA (2 x 2 Gauss, exact for the bilinear map) */
        for (int p = 0; p < 4; p++) {
            const fsi_real xi = XI[p] * gp, eta = ETA[p] * gp;
            fsi_real J[4] = {0, 0, 0, 0};
            for (int I = 0; I < 4; I++) {
                for (int r = 0; r < 2; r++) {
                    J[r * 2] += Xe[2 * I + r] * XI[I] * (1 + eta * ETA[I]) / 4;
                    J[r * 2 + 1] += Xe[2 * I + r] * ETA[I] * (1 + xi * XI[I]) / 4;
                }
            }
            const fsi_real det = J[0] * J[3] - J[1] * J[2];
            for (int I = 0; I < 4; I++) {
                mI[I] += rho * det * (1 + xi * XI[I]) * (1 + eta * ETA[I]) / 4;
            }
        }
        for (int I = 0; I < 4; I++) {
            m[c[I]] += mI[I];
            fe->q.m4[4 * (size_t)k + I] = mI[I];
        }
    }
    for (fsi_idx k = 0; k < fe->t.n; k++) {
        const fsi_idx *c = fe->t.conn + 3 * (size_t)k;
        fsi_real *b = fe->t.b + 6 * (size_t)k;
        const fsi_real *p0 = X + 2 * (size_t)c[0], *p1 = X + 2 * (size_t)c[1];
        const fsi_real *p2 = X + 2 * (size_t)c[2];
        const fsi_real A =
            0.5 * ((p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]));
        const fsi_real *P[3] = {p0, p1, p2};
        for (int I = 0; I < 3; I++) {
            const fsi_real *n = P[(I + 1) % 3], *pr = P[(I + 2) % 3];
            b[2 * I] = (n[1] - pr[1]) / (2.0 * A);
            b[2 * I + 1] = (pr[0] - n[0]) / (2.0 * A);
            m[c[I]] += rho * A / 3.0;
        }
        fe->t.A0[k] = A;
    }
    if (fe->bm.n > 0) {
        fsi_real *J = fsi_particles_real(ps, fe->f_jrot);
        const fsi_real h = fe->prm.thickness, I = h * h * h / 12.0;
        for (fsi_idx k = 0; k < fe->bm.n; k++) {
            const fsi_idx *c = fe->bm.conn + 2 * (size_t)k;
            const fsi_real dx = X[2 * (size_t)c[1]] - X[2 * (size_t)c[0]];
            const fsi_real dy = X[2 * (size_t)c[1] + 1] - X[2 * (size_t)c[0] + 1];
            const fsi_real L = sqrt(dx * dx + dy * dy);
            fe->bm.L0[k] = L;
            fe->bm.cs0[2 * (size_t)k] = dx / L;
            fe->bm.cs0[2 * (size_t)k + 1] = dy / L;
            for (int a = 0; a < 2; a++) {
                m[c[a]] += 0.5 * rho * h * L;
                J[c[a]] += fe->prm.rot_inertia_scale * 0.5 * rho * I * L;
            }
        }
    }
}

static fsi_err alloc_cells(fsi_fe *fe)
{
    const bool cont = fe->q.n + fe->t.n > 0, beams = fe->bm.n > 0;
    struct {
        const char *name;
        int ncomp;
        const char *unit;
        bool on;
    } list[] = {
        {"stress", 9, "Pa", cont},         {"von_mises", 1, "Pa", cont},
        {"plastic_strain", 1, "1", true},  {"axial_force", 1, "N/m", beams},
        {"bending_moment", 1, "N", beams}, {"shear_force", 1, "N/m", beams},
        {"stress_top", 1, "Pa", beams},    {"stress_bottom", 1, "Pa", beams},
    };
    size_t total = 0;
    for (size_t k = 0; k < sizeof list / sizeof list[0]; k++) {
        total += list[k].on ? (size_t)list[k].ncomp * (size_t)fe->n_elems : 0;
    }
    fe->cell_data = fsi_malloc("fe cell fields", total + 1, sizeof(fsi_real));
    FSI_CHECK(fe->cell_data, FSI_ERR_MEM, "cannot allocate the cell fields");
    size_t off = 0;
    for (size_t k = 0; k < sizeof list / sizeof list[0]; k++) {
        if (list[k].on) {
            fe->cell[fe->n_cell++] = (struct fsi_fe_cell_field){.name = list[k].name,
                                                                .ncomp = list[k].ncomp,
                                                                .unit = list[k].unit,
                                                                .data = fe->cell_data + off};
            off += (size_t)list[k].ncomp * (size_t)fe->n_elems;
        }
    }
    return FSI_OK;
}

fsi_err fsi_fe_create(const struct fsi_fe_params *prm, struct fsi_fe_mesh *mesh,
                      struct fsi_particles *ps, fsi_fe **out)
{
    FSI_CHECK(prm && mesh && ps && out, FSI_ERR_ARG, "NULL argument");
    *out = NULL;
    FSI_CHECK(ps->dim == 2, FSI_ERR_CONFIG,
              "%s: finite elements are 2D (plane strain) only; 3D elements are not supported",
              mesh->source);
    FSI_CHECK(ps->n_owned == 0 && ps->n_ghost == 0, FSI_ERR_ARG,
              "the FE node set must be empty (it has %d particles)", (int)ps->n_owned);
    const int mdim = fsi_fe_mesh_dim(mesh);
    FSI_CALL(check_params(prm, mdim));
    FSI_CALL(fsi_fe_mesh_check(mesh));
    fsi_fe *fe = fsi_malloc("fe", 1, sizeof(*fe));
    FSI_CHECK(fe, FSI_ERR_MEM, "cannot allocate the FE model");
    fe->prm = *prm;
    fe->ps = ps;
    fe->n_fibres = prm->n_fibres > 0 ? prm->n_fibres : 11;
    if (fe->prm.rot_inertia_scale == 0) {
        fe->prm.rot_inertia_scale = 1;
    }
    const fsi_real E = prm->mat.prm.young, nu = prm->mat.prm.poisson;
    fe->lam = prm->mat.lambda;
    fe->mu = prm->mat.mu;
    fe->ep = E / (1.0 - nu * nu);
    section_fibres(fe->n_fibres, fe->fib_eta, fe->fib_w);
    snprintf(fe->source, sizeof fe->source, "%s", mesh->source);
    fe->stats.first_bad = -1;
    fsi_err e;
    /* the elements of the top dimension and the nodes they use, in mesh order */
    fsi_idx *node_of = fsi_malloc("fe create", (size_t)mesh->n_nodes + 1, sizeof(fsi_idx));
    fsi_idx *elem_of = fsi_malloc("fe create", (size_t)mesh->n_elems + 1, sizeof(fsi_idx));
    FSI_CHECK_GOTO(node_of && elem_of, e, FSI_ERR_MEM, fail, "cannot allocate");
    fsi_idx cnt[FSI_FE_NTYPES] = {0}, nused = 0;
    for (fsi_idx k = 0; k < mesh->n_nodes; k++) {
        node_of[k] = -1;
    }
    for (fsi_idx k = 0; k < mesh->n_elems; k++) {
        const int t = mesh->type[k];
        const bool body = (mdim == 2 && (t == FSI_FE_QUAD4 || t == FSI_FE_TRI3)) ||
                          (mdim == 1 && t == FSI_FE_LINE2);
        elem_of[k] = -1;
        if (!body) {
            continue;
        }
        cnt[t]++;
        for (int a = 0; a < FSI_FE_MAXNODES; a++) {
            const fsi_idx nd = mesh->conn[(size_t)k * FSI_FE_MAXNODES + a];
            if (nd >= 0 && node_of[nd] < 0) {
                node_of[nd] = nused++;
            }
        }
    }
    FSI_CALL_GOTO(register_fields(fe, mdim == 1), e, fail);
    FSI_CALL_GOTO(fsi_particles_add(ps, nused, NULL), e, fail);
    FSI_CALL_GOTO(alloc_blocks(fe, cnt[FSI_FE_QUAD4], cnt[FSI_FE_TRI3], cnt[FSI_FE_LINE2], nused),
                  e, fail);
    {
        fsi_real *x = fsi_particles_real(ps, ps->f_x), *X = fsi_particles_real(ps, fe->f_ref);
        fsi_gid *gid = fsi_particles_gid(ps, ps->f_gid);
        for (fsi_idx k = 0; k < mesh->n_nodes; k++) {
            const fsi_idx i = node_of[k];
            if (i >= 0) {
                x[2 * (size_t)i] = X[2 * (size_t)i] = mesh->X[2 * (size_t)k];
                x[2 * (size_t)i + 1] = X[2 * (size_t)i + 1] = mesh->X[2 * (size_t)k + 1];
                gid[i] = mesh->node_tag[k];
            }
        }
        fsi_idx next[3] = {0, 0, 0}; /* slot within the quad, triangle, beam blocks */
        const fsi_idx base[3] = {0, fe->q.n, fe->q.n + fe->t.n};
        fsi_idx *conn[3] = {fe->q.conn, fe->t.conn, fe->bm.conn};
        const int npe[3] = {4, 3, 2};
        for (fsi_idx k = 0; k < mesh->n_elems; k++) {
            const int t = mesh->type[k];
            const int blk = t == FSI_FE_QUAD4 ? 0 : t == FSI_FE_TRI3 ? 1 : 2;
            if (cnt[t] == 0 || (mdim == 2 && t == FSI_FE_LINE2) || t == FSI_FE_POINT) {
                continue;
            }
            const fsi_idx s = next[blk]++, ge = base[blk] + s;
            for (int a = 0; a < npe[blk]; a++) {
                conn[blk][(size_t)s * npe[blk] + a] =
                    node_of[mesh->conn[(size_t)k * FSI_FE_MAXNODES + a]];
            }
            fe->elem_tag[ge] = mesh->elem_tag[k];
            fe->elem_line[ge] = mesh->elem_line[k];
            elem_of[k] = ge;
        }
    }
    build_elements(fe);
    FSI_CALL_GOTO(alloc_cells(fe), e, fail);
    FSI_CALL_GOTO(fe_build_faces(fe), e, fail);
    FSI_CALL_GOTO(fe_build_groups(fe, mesh, node_of, elem_of), e, fail);
    fsi_free(node_of);
    fsi_free(elem_of);
    *out = fe;
    return FSI_OK;
fail:
    fsi_free(node_of);
    fsi_free(elem_of);
    fsi_fe_destroy(&fe);
    return e;
}

void fsi_fe_destroy(fsi_fe **fep)
{
    if (!fep || !*fep) {
        return;
    }
    fsi_fe *fe = *fep;
    void *arrays[] = {fe->q.conn,     fe->q.A0,     fe->q.b,       fe->q.gam,    fe->q.khg,
                      fe->q.m4,       fe->q.hist,   fe->t.conn,    fe->t.A0,     fe->t.b,
                      fe->t.hist,     fe->bm.conn,  fe->bm.L0,     fe->bm.cs0,   fe->bm.sect,
                      fe->bm.hist,    fe->elem_tag, fe->elem_line, fe->e_strain, fe->plastic_work,
                      fe->om2,        fe->fdamp,    fe->fix,       fe->fix_n,    fe->faces,
                      fe->group_name, fe->gn_off,   fe->gn,        fe->gf_off,   fe->gf,
                      fe->cell_data};
    for (size_t k = 0; k < sizeof arrays / sizeof arrays[0]; k++) {
        fsi_free(arrays[k]);
    }
    fsi_free(fe);
    *fep = NULL;
}

const struct fsi_fe_stats *fsi_fe_get_stats(const fsi_fe *fe)
{
    return &fe->stats;
}

bool fsi_fe_has_rotations(const fsi_fe *fe)
{
    return fe->bm.n > 0;
}

fsi_idx fsi_fe_n_elems(const fsi_fe *fe)
{
    return fe->n_elems;
}

const struct fsi_fe_block *fsi_fe_blocks(const fsi_fe *fe, int *n)
{
    *n = fe->n_blocks;
    return fe->blocks;
}

int64_t fsi_fe_elem_tag(const fsi_fe *fe, fsi_idx e)
{
    return e >= 0 && e < fe->n_elems ? fe->elem_tag[e] : -1;
}

const struct fsi_fe_cell_field *fsi_fe_cell_fields(const fsi_fe *fe, int *n)
{
    *n = fe->n_cell;
    return fe->cell;
}

size_t fsi_fe_bytes(const fsi_fe *fe)
{
    const size_t R = sizeof(fsi_real), I = sizeof(fsi_idx), nh = FSI_MAT_NHIST;
    const bool j2 = fe->prm.mat.prm.model == FSI_MAT_J2;
    const size_t nq = (size_t)fe->q.n, nt = (size_t)fe->t.n, nb = (size_t)fe->bm.n;
    const size_t ne = (size_t)fe->n_elems, nn = (size_t)fe->ps->n_owned;
    size_t b = sizeof(*fe);
    b += nq * (4 * I + (1 + 8 + 4 + 3 + 4 + (j2 ? nh : 0)) * R);
    b += nt * (3 * I + (1 + 6 + (j2 ? nh : 0)) * R);
    b += nb * (2 * I + (1 + 2 + FE_SECT + (j2 ? 2 * nh * (size_t)fe->n_fibres : 0)) * R);
    b += ne * (2 * sizeof(int64_t) + 3 * R);
    b += nn * (3 * R + 1 + 2 * R);
    b += (size_t)fe->n_faces * sizeof(struct fsi_fe_face);
    b += (size_t)fe->n_groups * (FSI_FE_NAME + 2 * I);
    if (fe->n_groups > 0) {
        b += ((size_t)fe->gn_off[fe->n_groups] + (size_t)fe->gf_off[fe->n_groups]) * I;
    }
    for (int k = 0; k < fe->n_cell; k++) {
        b += (size_t)fe->cell[k].ncomp * ne * R;
    }
    return b;
}

fsi_err fsi_fe_state(fsi_fe *fe, const char *prefix, const char *set, struct fsi_state *s)
{
    FSI_CHECK(fe && prefix && s, FSI_ERR_ARG, "NULL argument");
    (void)set;
    const bool j2 = fe->prm.mat.prm.model == FSI_MAT_J2;
    const size_t nh = j2 ? FSI_MAT_NHIST : 0;
    FSI_CALL(fsi_state_add(s, prefix, "quad_history", FSI_S_REAL, fe->q.hist, nh * fe->q.n));
    FSI_CALL(fsi_state_add(s, prefix, "tri_history", FSI_S_REAL, fe->t.hist, nh * fe->t.n));
    FSI_CALL(fsi_state_add(s, prefix, "beam_history", FSI_S_REAL, fe->bm.hist,
                           2 * nh * (size_t)fe->n_fibres * fe->bm.n));
    FSI_CALL(fsi_state_add(s, prefix, "plastic_work", FSI_S_REAL, fe->plastic_work,
                           (size_t)fe->n_elems));
    /* what a step reads before its force pass: the beams' axial forces (stable step) and the
     * stiffness-damping forces (the kick's dissipation) */
    FSI_CALL(fsi_state_add(s, prefix, "beam_sections", FSI_S_REAL, fe->bm.sect,
                           FE_SECT * (size_t)fe->bm.n));
    FSI_CALL(fsi_state_add(s, prefix, "damping_forces", FSI_S_REAL, fe->fdamp,
                           3 * (size_t)fe->ps->n_owned));
    FSI_CALL(fsi_state_add(s, prefix, "strain_energy", FSI_S_REAL, &fe->strain, 1));
    FSI_CALL(fsi_state_add(s, prefix, "hourglass_energy", FSI_S_REAL, &fe->hourglass, 1));
    FSI_CALL(fsi_state_add(s, prefix, "damping_work", FSI_S_REAL, &fe->damping_work, 1));
    return FSI_OK;
}
