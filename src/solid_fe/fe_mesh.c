/* SPDX-License-Identifier: MIT
 * solid_fe/fe_mesh.c - meshes of solid_fe/fe.h: structured generation (rectangle -> quadrilaterals
 * or triangles, segment -> beams), the element checks (orientation, degeneracy) and the quality
 * report. The Gmsh reader is fe_msh.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/mem.h"
#include "solid_fe/fe.h"

static const char *const type_name[FSI_FE_NTYPES] = {"point", "line", "triangle", "quadrangle"};
static const int type_nodes[FSI_FE_NTYPES] = {1, 2, 3, 4};
static const int type_dim[FSI_FE_NTYPES] = {0, 1, 2, 2};

void fsi_fe_mesh_free(struct fsi_fe_mesh *m)
{
    if (!m) {
        return;
    }
    fsi_free(m->X);
    fsi_free(m->node_tag);
    fsi_free(m->type);
    fsi_free(m->conn);
    fsi_free(m->entity);
    fsi_free(m->elem_tag);
    fsi_free(m->elem_line);
    for (int k = 0; k < m->n_entities; k++) {
        fsi_free(m->entities[k].phys);
    }
    fsi_free(m->entities);
    fsi_free(m->groups);
    memset(m, 0, sizeof(*m));
}

/* Allocate the arrays of @p m for the given counts (zeroed; conn set to -1). */
static fsi_err mesh_alloc(struct fsi_fe_mesh *m, fsi_idx nn, fsi_idx ne, int nent, int ngrp)
{
    m->n_nodes = nn;
    m->n_elems = ne;
    m->n_entities = nent;
    m->n_groups = ngrp;
    m->X = fsi_malloc("fe mesh", (size_t)nn * 2 + 1, sizeof(fsi_real));
    m->node_tag = fsi_malloc("fe mesh", (size_t)nn + 1, sizeof(int64_t));
    m->type = fsi_malloc("fe mesh", (size_t)ne + 1, sizeof(int));
    m->conn = fsi_malloc("fe mesh", (size_t)ne * FSI_FE_MAXNODES + 1, sizeof(fsi_idx));
    m->entity = fsi_malloc("fe mesh", (size_t)ne + 1, sizeof(int));
    m->elem_tag = fsi_malloc("fe mesh", (size_t)ne + 1, sizeof(int64_t));
    m->elem_line = fsi_malloc("fe mesh", (size_t)ne + 1, sizeof(int64_t));
    m->entities = fsi_malloc("fe mesh", (size_t)nent + 1, sizeof(struct fsi_fe_entity));
    m->groups = fsi_malloc("fe mesh", (size_t)ngrp + 1, sizeof(struct fsi_fe_group));
    FSI_CHECK(m->X && m->node_tag && m->type && m->conn && m->entity && m->elem_tag &&
                  m->elem_line && m->entities && m->groups,
              FSI_ERR_MEM, "cannot allocate a mesh of %d nodes and %d elements", (int)nn, (int)ne);
    for (size_t k = 0; k < (size_t)ne * FSI_FE_MAXNODES; k++) {
        m->conn[k] = -1;
    }
    return FSI_OK;
}

/* Entity k of dimension dim with tag, in the one group g (g < 0: none). */
static fsi_err set_entity(struct fsi_fe_mesh *m, int k, int dim, int tag, int g)
{
    struct fsi_fe_entity *en = &m->entities[k];
    en->dim = dim;
    en->tag = tag;
    en->n_phys = g >= 0;
    en->phys = fsi_malloc("fe mesh", 1, sizeof(int));
    FSI_CHECK(en->phys, FSI_ERR_MEM, "cannot allocate a mesh entity");
    en->phys[0] = g;
    return FSI_OK;
}

static void set_group(struct fsi_fe_mesh *m, int g, const char *name, int dim, int tag)
{
    snprintf(m->groups[g].name, FSI_FE_NAME, "%s", name);
    m->groups[g].dim = dim;
    m->groups[g].tag = tag;
}

static void set_elem(struct fsi_fe_mesh *m, fsi_idx e, int type, int entity, const fsi_idx *nodes)
{
    m->type[e] = type;
    m->entity[e] = entity;
    m->elem_tag[e] = e + 1;
    m->elem_line[e] = 0;
    for (int a = 0; a < type_nodes[type]; a++) {
        m->conn[(size_t)e * FSI_FE_MAXNODES + a] = nodes[a];
    }
}

fsi_err fsi_fe_mesh_rectangle(const fsi_real x0[2], const fsi_real size[2], int nx, int ny,
                              int type, struct fsi_fe_mesh *m)
{
    FSI_CHECK(x0 && size && m, FSI_ERR_ARG, "NULL argument");
    FSI_CHECK(nx >= 1 && ny >= 1 && nx <= 1 << 14 && ny <= 1 << 14, FSI_ERR_ARG,
              "rectangle: %d x %d cells (1 .. 16384 each way)", nx, ny);
    FSI_CHECK(type == FSI_FE_QUAD4 || type == FSI_FE_TRI3, FSI_ERR_ARG,
              "rectangle: element type %d is not a quadrangle or a triangle", type);
    FSI_CHECK(isfinite(x0[0] + x0[1]) && size[0] > 0 && size[1] > 0 && isfinite(size[0] + size[1]),
              FSI_ERR_ARG, "rectangle: size %g x %g must be finite and > 0", size[0], size[1]);
    memset(m, 0, sizeof(*m));
    snprintf(m->source, sizeof m->source, "rectangle");
    const fsi_idx nn = (fsi_idx)(nx + 1) * (ny + 1);
    const fsi_idx ncell = (fsi_idx)nx * ny * (type == FSI_FE_TRI3 ? 2 : 1);
    const fsi_idx ne = ncell + 2 * nx + 2 * ny;
    fsi_err e;
    FSI_CALL_GOTO(mesh_alloc(m, nn, ne, 5, 5), e, fail);
    static const char *const side[4] = {"bottom", "right", "top", "left"};
    set_group(m, 0, "body", 2, 1);
    FSI_CALL_GOTO(set_entity(m, 0, 2, 1, 0), e, fail);
    for (int s = 0; s < 4; s++) {
        set_group(m, 1 + s, side[s], 1, 1 + s);
        FSI_CALL_GOTO(set_entity(m, 1 + s, 1, 1 + s, 1 + s), e, fail);
    }
    for (int j = 0; j <= ny; j++) {
        for (int i = 0; i <= nx; i++) {
            const fsi_idx k = (fsi_idx)j * (nx + 1) + i;
            m->X[2 * (size_t)k] = x0[0] + size[0] * i / nx;
            m->X[2 * (size_t)k + 1] = x0[1] + size[1] * j / ny;
            m->node_tag[k] = k + 1;
        }
    }
#define NODE(i, j) ((fsi_idx)(j) * (nx + 1) + (i))
    fsi_idx el = 0;
    for (int j = 0; j < ny; j++) {
        for (int i = 0; i < nx; i++) {
            const fsi_idx q[4] = {NODE(i, j), NODE(i + 1, j), NODE(i + 1, j + 1), NODE(i, j + 1)};
            if (type == FSI_FE_QUAD4) {
                set_elem(m, el++, FSI_FE_QUAD4, 0, q);
            } else {
                const fsi_idx t0[3] = {q[0], q[1], q[2]}, t1[3] = {q[0], q[2], q[3]};
                set_elem(m, el++, FSI_FE_TRI3, 0, t0);
                set_elem(m, el++, FSI_FE_TRI3, 0, t1);
            }
        }
    }
    /* boundary lines, counter-clockwise around the rectangle */
    for (int i = 0; i < nx; i++) {
        const fsi_idx l[2] = {NODE(i, 0), NODE(i + 1, 0)};
        set_elem(m, el++, FSI_FE_LINE2, 1, l);
    }
    for (int j = 0; j < ny; j++) {
        const fsi_idx l[2] = {NODE(nx, j), NODE(nx, j + 1)};
        set_elem(m, el++, FSI_FE_LINE2, 2, l);
    }
    for (int i = nx; i > 0; i--) {
        const fsi_idx l[2] = {NODE(i, ny), NODE(i - 1, ny)};
        set_elem(m, el++, FSI_FE_LINE2, 3, l);
    }
    for (int j = ny; j > 0; j--) {
        const fsi_idx l[2] = {NODE(0, j), NODE(0, j - 1)};
        set_elem(m, el++, FSI_FE_LINE2, 4, l);
    }
#undef NODE
    return FSI_OK;
fail:
    fsi_fe_mesh_free(m);
    return e;
}

fsi_err fsi_fe_mesh_segment(const fsi_real a[2], const fsi_real b[2], int n, struct fsi_fe_mesh *m)
{
    FSI_CHECK(a && b && m, FSI_ERR_ARG, "NULL argument");
    FSI_CHECK(n >= 1 && n <= 1 << 24, FSI_ERR_ARG, "segment: %d elements (1 .. 2^24)", n);
    const fsi_real dx = b[0] - a[0], dy = b[1] - a[1];
    FSI_CHECK(isfinite(dx + dy) && dx * dx + dy * dy > 0, FSI_ERR_ARG,
              "segment: end points must be finite and distinct");
    memset(m, 0, sizeof(*m));
    snprintf(m->source, sizeof m->source, "segment");
    fsi_err e;
    FSI_CALL_GOTO(mesh_alloc(m, n + 1, n + 2, 3, 3), e, fail);
    set_group(m, 0, "body", 1, 1);
    set_group(m, 1, "start", 0, 1);
    set_group(m, 2, "end", 0, 2);
    FSI_CALL_GOTO(set_entity(m, 0, 1, 1, 0), e, fail);
    FSI_CALL_GOTO(set_entity(m, 1, 0, 1, 1), e, fail);
    FSI_CALL_GOTO(set_entity(m, 2, 0, 2, 2), e, fail);
    for (int k = 0; k <= n; k++) {
        m->X[2 * k] = a[0] + dx * k / n;
        m->X[2 * k + 1] = a[1] + dy * k / n;
        m->node_tag[k] = k + 1;
    }
    for (int k = 0; k < n; k++) {
        const fsi_idx l[2] = {k, k + 1};
        set_elem(m, k, FSI_FE_LINE2, 0, l);
    }
    const fsi_idx p0 = 0, p1 = n;
    set_elem(m, n, FSI_FE_POINT, 1, &p0);
    set_elem(m, n + 1, FSI_FE_POINT, 2, &p1);
    return FSI_OK;
fail:
    fsi_fe_mesh_free(m);
    return e;
}

int fsi_fe_mesh_dim(const struct fsi_fe_mesh *m)
{
    int d = 0;
    for (fsi_idx e = 0; m && e < m->n_elems; e++) {
        d = type_dim[m->type[e]] > d ? type_dim[m->type[e]] : d;
    }
    return d;
}

/* "source:line: element tag (type)" of element e, for messages. */
static const char *elem_where(const struct fsi_fe_mesh *m, fsi_idx e, char *buf, size_t n)
{
    const long long tag = (long long)m->elem_tag[e], line = (long long)m->elem_line[e];
    const char *tn = type_name[m->type[e]];
    if (line <= 0) {
        snprintf(buf, n, "%s: element %lld (%s)", m->source, tag, tn);
    } else if (m->binary) {
        snprintf(buf, n, "%s: byte %lld: element %lld (%s)", m->source, line, tag, tn);
    } else {
        snprintf(buf, n, "%s:%lld: element %lld (%s)", m->source, line, tag, tn);
    }
    return buf;
}

/* Signed area of 2D element e and its corner cross products (x_{I+1} - x_I) x (x_{I-1} - x_I). */
static fsi_real elem_area(const struct fsi_fe_mesh *m, fsi_idx e, fsi_real corner[4])
{
    const int nn = type_nodes[m->type[e]];
    const fsi_idx *c = m->conn + (size_t)e * FSI_FE_MAXNODES;
    fsi_real a = 0;
    for (int I = 0; I < nn; I++) {
        const fsi_real *p = m->X + 2 * (size_t)c[I], *q = m->X + 2 * (size_t)c[(I + 1) % nn];
        const fsi_real *r = m->X + 2 * (size_t)c[(I + nn - 1) % nn];
        a += 0.5 * (p[0] * q[1] - q[0] * p[1]);
        corner[I] = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    }
    return a;
}

/* Largest extent of the node cloud (the tolerance's scale). */
static fsi_real mesh_scale(const struct fsi_fe_mesh *m)
{
    fsi_real lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (fsi_idx k = 0; k < m->n_nodes; k++) {
        for (int d = 0; d < 2; d++) {
            lo[d] = fmin(lo[d], m->X[2 * (size_t)k + d]);
            hi[d] = fmax(hi[d], m->X[2 * (size_t)k + d]);
        }
    }
    return m->n_nodes > 0 ? fmax(hi[0] - lo[0], hi[1] - lo[1]) : 0;
}

fsi_err fsi_fe_mesh_check(struct fsi_fe_mesh *m)
{
    FSI_CHECK(m, FSI_ERR_ARG, "NULL mesh");
    const int dim = fsi_fe_mesh_dim(m);
    FSI_CHECK(dim >= 1, FSI_ERR_CONFIG, "%s: the mesh has no lines, triangles or quadrangles",
              m->source);
    const fsi_real L = mesh_scale(m), tol = 1e-12 * L;
    char w[400];
    fsi_idx npos = 0, nneg = 0, first = -1;
    for (fsi_idx e = 0; e < m->n_elems; e++) {
        const int t = m->type[e], nn = type_nodes[t];
        if (type_dim[t] != dim) {
            continue;
        }
        const fsi_idx *c = m->conn + (size_t)e * FSI_FE_MAXNODES;
        for (int a = 0; a < nn; a++) {
            FSI_CHECK(c[a] >= 0 && c[a] < m->n_nodes, FSI_ERR_CONFIG, "%s: node %d out of range",
                      elem_where(m, e, w, sizeof w), (int)c[a]);
            for (int b = 0; b < a; b++) {
                FSI_CHECK(c[a] != c[b], FSI_ERR_CONFIG, "%s is degenerate: node tag %lld repeated",
                          elem_where(m, e, w, sizeof w), (long long)m->node_tag[c[a]]);
            }
        }
        if (dim == 1) {
            const fsi_real *p = m->X + 2 * (size_t)c[0], *q = m->X + 2 * (size_t)c[1];
            FSI_CHECK(hypot(q[0] - p[0], q[1] - p[1]) > tol, FSI_ERR_CONFIG,
                      "%s is degenerate: zero length", elem_where(m, e, w, sizeof w));
            continue;
        }
        fsi_real corner[4];
        const fsi_real a = elem_area(m, e, corner);
        FSI_CHECK(fabs(a) > tol * L, FSI_ERR_CONFIG, "%s is degenerate: area %g",
                  elem_where(m, e, w, sizeof w), a);
        npos += a > 0;
        nneg += a < 0;
        if (first < 0) {
            first = e;
        }
    }
    if (dim == 1) {
        return FSI_OK;
    }
    /* the mesh's orientation: the majority's (a tie: the first element's) */
    fsi_real c0[4];
    const int sign = npos > nneg ? 1 : nneg > npos ? -1 : (elem_area(m, first, c0) > 0 ? 1 : -1);
    for (fsi_idx e = 0; e < m->n_elems; e++) {
        const int t = m->type[e], nn = type_nodes[t];
        if (type_dim[t] != 2) {
            continue;
        }
        fsi_real corner[4];
        const fsi_real a = elem_area(m, e, corner);
        FSI_CHECK(a * sign > 0, FSI_ERR_CONFIG,
                  "%s is inverted: numbered %s where the mesh runs %s (area %g)",
                  elem_where(m, e, w, sizeof w), a > 0 ? "counter-clockwise" : "clockwise",
                  sign > 0 ? "counter-clockwise" : "clockwise", fabs(a));
        for (int I = 0; I < nn; I++) {
            FSI_CHECK(corner[I] * sign > 0, FSI_ERR_CONFIG,
                      "%s is inverted at its corner node tag %lld (not convex: corner Jacobian "
                      "%g)",
                      elem_where(m, e, w, sizeof w),
                      (long long)m->node_tag[m->conn[(size_t)e * FSI_FE_MAXNODES + I]],
                      corner[I] * sign);
        }
        if (sign < 0) { /* renumber counter-clockwise: reverse the nodes after the first */
            fsi_idx *c = m->conn + (size_t)e * FSI_FE_MAXNODES;
            for (int I = 1, J = nn - 1; I < J; I++, J--) {
                const fsi_idx s = c[I];
                c[I] = c[J];
                c[J] = s;
            }
        }
    }
    return FSI_OK;
}

fsi_err fsi_fe_mesh_quality(const struct fsi_fe_mesh *m, struct fsi_fe_quality *q)
{
    FSI_CHECK(m && q, FSI_ERR_ARG, "NULL argument");
    FSI_CHECK(fsi_fe_mesh_dim(m) == 2, FSI_ERR_ARG, "%s: a quality report needs a 2D mesh",
              m->source);
    q->max_aspect = 0;
    q->worst_aspect = -1;
    q->min_jacobian = INFINITY;
    q->min_scaled_jacobian = INFINITY;
    q->worst_jacobian = -1;
    q->min_area = INFINITY;
    fsi_real total = 0; /* the mesh's orientation: Jacobians count positive along it */
    for (fsi_idx e = 0; e < m->n_elems; e++) {
        fsi_real corner[4];
        total += type_dim[m->type[e]] == 2 ? elem_area(m, e, corner) : 0;
    }
    const fsi_real s = total >= 0 ? 1.0 : -1.0;
    for (fsi_idx e = 0; e < m->n_elems; e++) {
        const int t = m->type[e], nn = type_nodes[t];
        if (type_dim[t] != 2) {
            continue;
        }
        const fsi_idx *c = m->conn + (size_t)e * FSI_FE_MAXNODES;
        fsi_real corner[4], len[4], lmin = INFINITY, lmax = 0;
        const fsi_real a = elem_area(m, e, corner);
        for (int I = 0; I < nn; I++) {
            const fsi_real *p = m->X + 2 * (size_t)c[I], *r = m->X + 2 * (size_t)c[(I + 1) % nn];
            len[I] = hypot(r[0] - p[0], r[1] - p[1]);
            lmin = fmin(lmin, len[I]);
            lmax = fmax(lmax, len[I]);
        }
        const fsi_real asp = lmax / lmin;
        if (asp > q->max_aspect) {
            q->max_aspect = asp;
            q->worst_aspect = e;
        }
        q->min_area = fmin(q->min_area, fabs(a));
        for (int I = 0; I < nn; I++) {
            /* det(dX/dxi) at the corner: quad (xi in [-1, 1]^2) cross / 4, triangle cross */
            const fsi_real jac = s * corner[I] / (nn == 4 ? 4.0 : 1.0);
            const fsi_real sj = s * corner[I] / (len[I] * len[(I + nn - 1) % nn]);
            q->min_jacobian = fmin(q->min_jacobian, jac);
            if (sj < q->min_scaled_jacobian) {
                q->min_scaled_jacobian = sj;
                q->worst_jacobian = e;
            }
        }
    }
    return FSI_OK;
}
