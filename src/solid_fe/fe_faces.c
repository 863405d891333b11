/* SPDX-License-Identifier: MIT
 * solid_fe/fe_faces.c - boundary faces, physical groups, constraints and loads of the FE model:
 * the mechanisms the app drives (which nodes and dofs are held, pressure on faces, forces at face
 * points for the coupling and the contact layer's pinballs).
 *
 * Faces: a continuum edge is a boundary face when one element has it (edges keyed by their sorted
 * node pair); each beam has two faces, one per side, lying h/2 off its axis along the nodes'
 * rotated directors d_I = R(theta_I) (-sin beta0, cos beta0). A point of a face interpolates its
 * two end points linearly with weights (1 - xi, xi); a force there goes to the face nodes with the
 * same weights, plus, on a beam, its moment r_I x F about each node (r_I = side h/2 d_I), so that
 * the force and moment sums of what the nodes receive equal those of the applied force. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/mem.h"
#include "core/particles.h"
#include "solid_fe/fe_impl.h"

fsi_err fe_build_faces(fsi_fe *fe);
fsi_err fe_build_groups(fsi_fe *fe, const struct fsi_fe_mesh *mesh, const fsi_idx *node_of,
                        const fsi_idx *elem_of);

struct edge {
    fsi_idx lo, hi; /* sorted node pair */
    fsi_idx face;   /* index of the face it is (boundary edges), or -1 */
    struct fsi_fe_face f;
};

static int cmp_edge(const void *a, const void *b)
{
    const struct edge *x = a, *y = b;
    if (x->lo != y->lo) {
        return x->lo < y->lo ? -1 : 1;
    }
    return (x->hi > y->hi) - (x->hi < y->hi);
}

static int cmp_face_order(const void *a, const void *b)
{
    const struct edge *x = a, *y = b;
    if (x->f.elem != y->f.elem) {
        return x->f.elem < y->f.elem ? -1 : 1;
    }
    return (x->f.side > y->f.side) - (x->f.side < y->f.side);
}

/* The continuum edges of every element, sorted by node pair (*n of them). */
static struct edge *continuum_edges(const fsi_fe *fe, fsi_idx *n)
{
    const fsi_idx ne = 4 * fe->q.n + 3 * fe->t.n;
    struct edge *ed = fsi_malloc("fe faces", (size_t)ne + 1, sizeof(*ed));
    if (!ed) {
        return NULL;
    }
    fsi_idx k = 0;
    for (fsi_idx e = 0; e < fe->q.n + fe->t.n; e++) {
        const bool quad = e < fe->q.n;
        const int nn = quad ? 4 : 3;
        const fsi_idx *c =
            quad ? fe->q.conn + 4 * (size_t)e : fe->t.conn + 3 * (size_t)(e - fe->q.n);
        for (int s = 0; s < nn; s++) {
            const fsi_idx a = c[s], b = c[(s + 1) % nn];
            ed[k++] = (struct edge){.lo = a < b ? a : b,
                                    .hi = a < b ? b : a,
                                    .face = -1,
                                    .f = {.node = {a, b}, .elem = e, .side = s}};
        }
    }
    qsort(ed, (size_t)k, sizeof *ed, cmp_edge);
    *n = k;
    return ed;
}

fsi_err fe_build_faces(fsi_fe *fe)
{
    fsi_idx ne = 0;
    struct edge *ed = continuum_edges(fe, &ne);
    FSI_CHECK(ed, FSI_ERR_MEM, "cannot allocate the edges");
    fsi_idx nb = 0;
    for (fsi_idx k = 0; k < ne; k++) { /* keep the edges that occur once */
        const bool dup = (k > 0 && cmp_edge(&ed[k], &ed[k - 1]) == 0) ||
                         (k + 1 < ne && cmp_edge(&ed[k], &ed[k + 1]) == 0);
        if (!dup) {
            ed[nb++] = ed[k];
        }
    }
    qsort(ed, (size_t)nb, sizeof *ed, cmp_face_order);
    fe->n_faces = nb + 2 * fe->bm.n;
    fe->faces = fsi_malloc("fe faces", (size_t)fe->n_faces + 1, sizeof(struct fsi_fe_face));
    if (!fe->faces) {
        fsi_free(ed);
        FSI_CHECK(0, FSI_ERR_MEM, "cannot allocate %d faces", (int)fe->n_faces);
    }
    for (fsi_idx k = 0; k < nb; k++) {
        fe->faces[k] = ed[k].f;
    }
    fsi_free(ed);
    const fsi_idx base = fe->q.n + fe->t.n;
    for (fsi_idx k = 0; k < fe->bm.n; k++) {
        const fsi_idx *c = fe->bm.conn + 2 * (size_t)k;
        fe->faces[nb + 2 * k] = (struct fsi_fe_face){{c[1], c[0]}, base + k, +1};
        fe->faces[nb + 2 * k + 1] = (struct fsi_fe_face){{c[0], c[1]}, base + k, -1};
    }
    return FSI_OK;
}

static bool in_group(const struct fsi_fe_mesh *m, fsi_idx k, int g)
{
    const int ent = m->entity[k];
    if (ent < 0) {
        return false;
    }
    for (int p = 0; p < m->entities[ent].n_phys; p++) {
        if (m->entities[ent].phys[p] == g) {
            return true;
        }
    }
    return false;
}

static int cmp_idx(const void *a, const void *b)
{
    const fsi_idx x = *(const fsi_idx *)a, y = *(const fsi_idx *)b;
    return (x > y) - (x < y);
}

/* Sort and deduplicate list[0..n); returns the new count. */
static fsi_idx sort_unique(fsi_idx *list, fsi_idx n)
{
    qsort(list, (size_t)n, sizeof *list, cmp_idx);
    fsi_idx u = 0;
    for (fsi_idx k = 0; k < n; k++) {
        if (u == 0 || list[k] != list[u - 1]) {
            list[u++] = list[k];
        }
    }
    return u;
}

fsi_err fe_build_groups(fsi_fe *fe, const struct fsi_fe_mesh *mesh, const fsi_idx *node_of,
                        const fsi_idx *elem_of)
{
    const int ng = mesh->n_groups;
    fe->n_groups = ng;
    fe->group_name = fsi_malloc("fe groups", (size_t)ng + 1, FSI_FE_NAME);
    fe->gn_off = fsi_malloc("fe groups", (size_t)ng + 1, sizeof(fsi_idx));
    fe->gf_off = fsi_malloc("fe groups", (size_t)ng + 1, sizeof(fsi_idx));
    const size_t cap_n = (size_t)mesh->n_elems * FSI_FE_MAXNODES + 1;
    const size_t cap_f = (size_t)mesh->n_elems + (size_t)fe->n_faces + 1;
    fsi_idx *tn = fsi_malloc("fe groups", cap_n, sizeof(fsi_idx));
    fsi_idx *tf = fsi_malloc("fe groups", cap_f, sizeof(fsi_idx));
    uint8_t *mark = fsi_malloc("fe groups", (size_t)fe->n_elems + 1, 1);
    fsi_idx n_edges = 0;
    struct edge *ed = continuum_edges(fe, &n_edges); /* to find a line's face */
    fsi_err e = FSI_OK;
    FSI_CHECK_GOTO(fe->group_name && fe->gn_off && fe->gf_off && tn && tf && mark && ed, e,
                   FSI_ERR_MEM, out, "cannot allocate the groups");
    /* faces of the boundary edges, found through the sorted edge list */
    for (fsi_idx k = 0; k < fe->n_faces - 2 * fe->bm.n; k++) {
        const struct fsi_fe_face *f = &fe->faces[k];
        struct edge key = {.lo = f->node[0] < f->node[1] ? f->node[0] : f->node[1],
                           .hi = f->node[0] < f->node[1] ? f->node[1] : f->node[0]};
        struct edge *hit = bsearch(&key, ed, (size_t)n_edges, sizeof *ed, cmp_edge);
        if (hit) {
            hit->face = k; /* boundary edges are unique in the list */
        }
    }
    fe->gn_off[0] = fe->gf_off[0] = 0;
    fe->gn = NULL;
    fe->gf = NULL;
    for (int g = 0; g < ng; g++) {
        snprintf(fe->group_name[g], FSI_FE_NAME, "%s", mesh->groups[g].name);
        fsi_idx nn = 0, nf = 0;
        memset(mark, 0, (size_t)fe->n_elems + 1);
        for (fsi_idx k = 0; k < mesh->n_elems; k++) {
            if (!in_group(mesh, k, g)) {
                continue;
            }
            const fsi_idx *c = mesh->conn + (size_t)k * FSI_FE_MAXNODES;
            for (int a = 0; a < FSI_FE_MAXNODES && c[a] >= 0; a++) {
                if (node_of[c[a]] >= 0) {
                    tn[nn++] = node_of[c[a]];
                }
            }
            if (elem_of[k] >= 0) {
                mark[elem_of[k]] = 1;
            } else if (mesh->type[k] == FSI_FE_LINE2 && node_of[c[0]] >= 0 &&
                       node_of[c[1]] >= 0) { /* a boundary line of a 2D mesh */
                const fsi_idx a = node_of[c[0]], b = node_of[c[1]];
                struct edge key = {.lo = a < b ? a : b, .hi = a < b ? b : a};
                struct edge *hit = bsearch(&key, ed, (size_t)n_edges, sizeof *ed, cmp_edge);
                if (hit && hit->face >= 0) {
                    tf[nf++] = hit->face;
                }
            }
        }
        for (fsi_idx f = 0; f < fe->n_faces; f++) {
            if (mark[fe->faces[f].elem]) {
                tf[nf++] = f;
            }
        }
        nn = sort_unique(tn, nn);
        nf = sort_unique(tf, nf);
        fe->gn_off[g + 1] = fe->gn_off[g] + nn;
        fe->gf_off[g + 1] = fe->gf_off[g] + nf;
        fe->gn = fsi_realloc("fe groups", fe->gn, (size_t)fe->gn_off[g + 1] + 1, sizeof(fsi_idx));
        fe->gf = fsi_realloc("fe groups", fe->gf, (size_t)fe->gf_off[g + 1] + 1, sizeof(fsi_idx));
        FSI_CHECK_GOTO(fe->gn && fe->gf, e, FSI_ERR_MEM, out, "cannot allocate the groups");
        memcpy(fe->gn + fe->gn_off[g], tn, (size_t)nn * sizeof(fsi_idx));
        memcpy(fe->gf + fe->gf_off[g], tf, (size_t)nf * sizeof(fsi_idx));
    }
out:
    fsi_free(tn);
    fsi_free(tf);
    fsi_free(mark);
    fsi_free(ed);
    return e;
}

static int find_group(const fsi_fe *fe, const char *name)
{
    for (int g = 0; g < fe->n_groups; g++) {
        if (strcmp(fe->group_name[g], name) == 0) {
            return g;
        }
    }
    return -1;
}

/* A copy of the CSR row g of (off, list). */
static fsi_err copy_row(const fsi_idx *off, const fsi_idx *list, int g, fsi_idx **out, fsi_idx *n)
{
    *n = off[g + 1] - off[g];
    *out = fsi_malloc("fe group list", (size_t)*n + 1, sizeof(fsi_idx));
    FSI_CHECK(*out, FSI_ERR_MEM, "cannot allocate a group list");
    if (*n > 0) {
        memcpy(*out, list + off[g], (size_t)*n * sizeof(fsi_idx));
    }
    return FSI_OK;
}

fsi_err fsi_fe_group_nodes(const fsi_fe *fe, const char *name, fsi_idx **nodes, fsi_idx *n)
{
    FSI_CHECK(fe && name && nodes && n, FSI_ERR_ARG, "NULL argument");
    const int g = find_group(fe, name);
    FSI_CHECK(g >= 0, FSI_ERR_CONFIG, "%s: no physical group '%s'", fe->source, name);
    return copy_row(fe->gn_off, fe->gn, g, nodes, n);
}

fsi_err fsi_fe_group_faces(const fsi_fe *fe, const char *name, fsi_idx **faces, fsi_idx *n)
{
    FSI_CHECK(fe && name && faces && n, FSI_ERR_ARG, "NULL argument");
    const int g = find_group(fe, name);
    FSI_CHECK(g >= 0, FSI_ERR_CONFIG, "%s: no physical group '%s'", fe->source, name);
    return copy_row(fe->gf_off, fe->gf, g, faces, n);
}

const struct fsi_fe_face *fsi_fe_faces(const fsi_fe *fe, fsi_idx *n)
{
    *n = fe->n_faces;
    return fe->faces;
}

/* ---- constraints ----------------------------------------------------------------------------- */

static fsi_err check_nodes(const fsi_fe *fe, fsi_idx n, const fsi_idx *nodes)
{
    FSI_CHECK(n >= 0 && (n == 0 || nodes), FSI_ERR_ARG, "bad node list");
    for (fsi_idx k = 0; k < n; k++) {
        FSI_CHECK(nodes[k] >= 0 && nodes[k] < fe->ps->n_owned, FSI_ERR_ARG,
                  "node %d out of range [0, %d)", (int)nodes[k], (int)fe->ps->n_owned);
    }
    return FSI_OK;
}

fsi_err fsi_fe_set_bc(fsi_fe *fe, fsi_idx n, const fsi_idx *nodes, int bc, const fsi_real *normal)
{
    FSI_CHECK(fe, FSI_ERR_ARG, "NULL model");
    FSI_CALL(check_nodes(fe, n, nodes));
    uint8_t mask = 0;
    fsi_real nrm[2] = {0, 0};
    switch (bc) {
    case FSI_FE_BC_FREE:
        break;
    case FSI_FE_BC_CLAMPED:
        mask = FSI_FE_DOF_X | FSI_FE_DOF_Y | FSI_FE_DOF_ROT;
        break;
    case FSI_FE_BC_PINNED:
        mask = FSI_FE_DOF_X | FSI_FE_DOF_Y;
        break;
    case FSI_FE_BC_ROLLER:
    case FSI_FE_BC_SYMMETRY: {
        FSI_CHECK(normal, FSI_ERR_ARG, "a roller or symmetry condition needs a normal");
        const fsi_real l = hypot(normal[0], normal[1]);
        FSI_CHECK(l > 0 && isfinite(l), FSI_ERR_ARG, "normal (%g, %g) is not a direction",
                  normal[0], normal[1]);
        nrm[0] = normal[0] / l;
        nrm[1] = normal[1] / l;
        mask = FE_FIX_NORMAL | (bc == FSI_FE_BC_SYMMETRY ? FSI_FE_DOF_ROT : 0);
        break;
    }
    default:
        FSI_CHECK(0, FSI_ERR_ARG, "unknown boundary condition %d", bc);
    }
    for (fsi_idx k = 0; k < n; k++) {
        fe->fix[nodes[k]] = mask;
        fe->fix_n[2 * (size_t)nodes[k]] = nrm[0];
        fe->fix_n[2 * (size_t)nodes[k] + 1] = nrm[1];
    }
    return FSI_OK;
}

fsi_err fsi_fe_fix_dofs(fsi_fe *fe, fsi_idx n, const fsi_idx *nodes, unsigned dofs)
{
    FSI_CHECK(fe, FSI_ERR_ARG, "NULL model");
    FSI_CHECK((dofs & ~7u) == 0, FSI_ERR_ARG, "dofs %#x: only X (1), Y (2), ROT (4)", dofs);
    FSI_CALL(check_nodes(fe, n, nodes));
    for (fsi_idx k = 0; k < n; k++) {
        fe->fix[nodes[k]] |= (uint8_t)dofs;
    }
    return FSI_OK;
}

/* ---- face geometry and loads ----------------------------------------------------------------- */

/* End point a (0, 1) of face f: position, velocity, and (beams) the offset r from the node. */
static void face_end(const fsi_fe *fe, const struct fsi_fe_face *f, int a, fsi_real p[2],
                     fsi_real v[2], fsi_real r[2])
{
    const struct fsi_particles *ps = fe->ps;
    const fsi_idx i = f->node[a];
    const fsi_real *x = fsi_particles_real(ps, ps->f_x), *vv = fsi_particles_real(ps, ps->f_v);
    r[0] = r[1] = 0;
    fsi_real om = 0;
    if (f->elem >= fe->q.n + fe->t.n) { /* a beam: the surface, h/2 off the axis */
        const fsi_idx k = f->elem - fe->q.n - fe->t.n;
        const fsi_real th = fsi_particles_real(ps, fe->f_rot)[i];
        const fsi_real c0 = fe->bm.cs0[2 * (size_t)k], s0 = fe->bm.cs0[2 * (size_t)k + 1];
        const fsi_real ct = cos(th), st = sin(th), hs = 0.5 * fe->prm.thickness * f->side;
        r[0] = hs * (ct * -s0 - st * c0);
        r[1] = hs * (st * -s0 + ct * c0);
        om = fsi_particles_real(ps, fe->f_omega)[i];
    }
    p[0] = x[2 * (size_t)i] + r[0];
    p[1] = x[2 * (size_t)i + 1] + r[1];
    v[0] = vv[2 * (size_t)i] - om * r[1];
    v[1] = vv[2 * (size_t)i + 1] + om * r[0];
}

void fsi_fe_face_point(const fsi_fe *fe, fsi_idx f, fsi_real xi, fsi_real x[2], fsi_real v[2],
                       fsi_real n[2])
{
    FSI_ASSERT(f >= 0 && f < fe->n_faces);
    const struct fsi_fe_face *fc = &fe->faces[f];
    fsi_real p[2][2], u[2][2], r[2];
    face_end(fe, fc, 0, p[0], u[0], r);
    face_end(fe, fc, 1, p[1], u[1], r);
    for (int d = 0; d < 2; d++) {
        if (x) {
            x[d] = (1 - xi) * p[0][d] + xi * p[1][d];
        }
        if (v) {
            v[d] = (1 - xi) * u[0][d] + xi * u[1][d];
        }
    }
    if (n) {
        const fsi_real dx = p[1][0] - p[0][0], dy = p[1][1] - p[0][1], l = hypot(dx, dy);
        n[0] = dy / l;
        n[1] = -dx / l;
    }
}

void fsi_fe_face_add_force(fsi_fe *fe, fsi_idx f, fsi_real xi, const fsi_real F[2])
{
    FSI_ASSERT(f >= 0 && f < fe->n_faces);
    const struct fsi_fe_face *fc = &fe->faces[f];
    fsi_real *fext = fsi_particles_real(fe->ps, fe->f_fext);
    fsi_real *mom = fe->f_mom >= 0 ? fsi_particles_real(fe->ps, fe->f_mom) : NULL;
    for (int a = 0; a < 2; a++) {
        const fsi_real wgt = a == 0 ? 1 - xi : xi;
        fsi_real p[2], v[2], r[2];
        face_end(fe, fc, a, p, v, r);
        const fsi_idx i = fc->node[a];
        fext[2 * (size_t)i] += wgt * F[0];
        fext[2 * (size_t)i + 1] += wgt * F[1];
        if (mom) {
            mom[i] += wgt * (r[0] * F[1] - r[1] * F[0]);
        }
    }
}

void fsi_fe_add_pressure(fsi_fe *fe, fsi_idx n, const fsi_idx *faces, const fsi_real *p,
                         bool follower)
{
    struct fsi_particles *ps = fe->ps;
    const fsi_real *x = fsi_particles_real(ps, follower ? ps->f_x : fe->f_ref);
    fsi_real *fext = fsi_particles_real(ps, fe->f_fext);
    fsi_real *mom = fe->f_mom >= 0 ? fsi_particles_real(ps, fe->f_mom) : NULL;
    const fsi_idx nc = fe->q.n + fe->t.n;
    for (fsi_idx k = 0; k < n; k++) {
        FSI_ASSERT(faces[k] >= 0 && faces[k] < fe->n_faces);
        const struct fsi_fe_face *fc = &fe->faces[faces[k]];
        fsi_idx a = fc->node[0], b = fc->node[1];
        fsi_real sgn = 1;
        if (fc->elem >= nc) { /* a beam: along its chord, node 0 -> 1, outward = side x left */
            const fsi_idx *c = fe->bm.conn + 2 * (size_t)(fc->elem - nc);
            a = c[0];
            b = c[1];
            sgn = -fc->side; /* the chord's right normal is outward for side -1 */
        }
        const fsi_real dx = x[2 * (size_t)b] - x[2 * (size_t)a];
        const fsi_real dy = x[2 * (size_t)b + 1] - x[2 * (size_t)a + 1];
        /* -p times the outward normal times the length: the right normal (dy, -dx) signed */
        const fsi_real F[2] = {-p[k] * sgn * dy, p[k] * sgn * dx};
        fext[2 * (size_t)a] += 0.5 * F[0];
        fext[2 * (size_t)a + 1] += 0.5 * F[1];
        fext[2 * (size_t)b] += 0.5 * F[0];
        fext[2 * (size_t)b + 1] += 0.5 * F[1];
        if (mom && fc->elem >= nc) {
            /* the load along the left normal, q = p sgn (it pushes against side x left); the
             * Hermite work-equivalent end moments q L^2 / 12 and -q L^2 / 12 */
            const fsi_real q = p[k] * sgn, l2 = dx * dx + dy * dy;
            mom[a] += q * l2 / 12.0;
            mom[b] -= q * l2 / 12.0;
        }
    }
}
