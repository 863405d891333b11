/* SPDX-License-Identifier: MIT
 * tests/unit/solid_fe/test_fe_mesh.c - meshes: structured generation, the Gmsh MSH 4.1 reader
 * (ASCII and binary versions of one mesh, physical groups, refusals with file and line), the
 * element checks and the quality report. The meshes are in meshes/ (make_meshes.py regenerates
 * them with gmsh; each refusal fixture names the message it expects in its $Comments). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/mem.h"
#include "fe_test.h"
#include "fe_tests.h"
#include "testutil.h"

static const char *mesh_path(const char *name)
{
    static char p[512];
    snprintf(p, sizeof p, "%s/%s", FE_MESH_DIR, name);
    return p;
}

static void read_ok(const char *name, struct fsi_fe_mesh *m)
{
    fsi_err e = fsi_fe_mesh_read_msh(mesh_path(name), m);
    if (e != FSI_OK) {
        fprintf(stderr, "%s\n", fsi_err_message());
    }
    assert_int_equal(e, FSI_OK);
}

/* The rectangle: counts, node positions, counter-clockwise cells, the boundary groups. */
void test_mesh_rectangle_counts_and_groups(void **state)
{
    (void)state;
    const fsi_real x0[2] = {1, 2}, size[2] = {3, 2};
    for (int type = FSI_FE_TRI3; type <= FSI_FE_QUAD4; type++) {
        struct fsi_fe_mesh m;
        assert_int_equal(fsi_fe_mesh_rectangle(x0, size, 3, 2, type, &m), FSI_OK);
        assert_int_equal(m.n_nodes, 12);
        const int ncell = type == FSI_FE_QUAD4 ? 6 : 12;
        assert_int_equal(m.n_elems, ncell + 10); /* + 2 (3 + 2) boundary lines */
        assert_int_equal(fsi_fe_mesh_dim(&m), 2);
        assert_close(m.X[2 * 11], 4.0, 1e-15);
        assert_close(m.X[2 * 11 + 1], 4.0, 1e-15);
        assert_int_equal(fsi_fe_mesh_check(&m), FSI_OK);
        struct fsi_fe_quality q;
        assert_int_equal(fsi_fe_mesh_quality(&m, &q), FSI_OK);
        /* cells of 1 x 1: quads aspect 1, scaled Jacobian 1; triangles 1-1-sqrt2, 45 degrees */
        assert_close(q.max_aspect, type == FSI_FE_QUAD4 ? 1.0 : sqrt(2.0), 1e-12);
        assert_close(q.min_scaled_jacobian, type == FSI_FE_QUAD4 ? 1.0 : sqrt(0.5), 1e-12);
        assert_close(q.min_jacobian, type == FSI_FE_QUAD4 ? 0.25 : 1.0, 1e-12);
        assert_close(q.min_area, type == FSI_FE_QUAD4 ? 1.0 : 0.5, 1e-12);
        int lines[4] = {0, 0, 0, 0};
        for (fsi_idx e = 0; e < m.n_elems; e++) {
            if (m.type[e] == FSI_FE_LINE2) {
                const struct fsi_fe_entity *en = &m.entities[m.entity[e]];
                assert_int_equal(en->n_phys, 1);
                lines[en->phys[0] - 1]++;
            }
        }
        assert_int_equal(lines[0], 3); /* bottom, right, top, left */
        assert_int_equal(lines[1], 2);
        assert_int_equal(lines[2], 3);
        assert_int_equal(lines[3], 2);
        assert_string_equal(m.groups[3].name, "top");
        fsi_fe_mesh_free(&m);
        fsi_fe_mesh_free(&m); /* zeroed: safe twice */
    }
    struct fsi_fe_mesh m;
    assert_int_equal(fsi_fe_mesh_rectangle(x0, size, 0, 2, FSI_FE_QUAD4, &m), FSI_ERR_ARG);
    assert_int_equal(fsi_fe_mesh_rectangle(x0, size, 2, 2, FSI_FE_LINE2, &m), FSI_ERR_ARG);
    const fsi_real a[2] = {0, 0};
    assert_int_equal(fsi_fe_mesh_segment(a, a, 3, &m), FSI_ERR_ARG);
    fsi_err_clear();
}

/* ASCII and binary files of the same mesh read identically: nodes (to the 16 digits of the
 * ASCII file), tags, elements, entities and physical groups; the values are those of the file
 * (plate.geo). */
void test_msh_ascii_binary_identical(void **state)
{
    (void)state;
    struct fsi_fe_mesh a, b;
    read_ok("plate_ascii.msh", &a);
    read_ok("plate_bin.msh", &b);
    assert_false(a.binary);
    assert_true(b.binary);
    assert_int_equal(a.n_nodes, 15);
    assert_int_equal(a.n_elems, 13); /* 1 point, 2 + 2 lines, 8 quadrangles */
    assert_int_equal(a.n_nodes, b.n_nodes);
    assert_int_equal(a.n_elems, b.n_elems);
    /* gmsh writes 16 significant digits in ASCII (the binary file has the exact doubles) */
    for (fsi_idx k = 0; k < 2 * a.n_nodes; k++) {
        assert_close(a.X[k], b.X[k], 1e-15 * fabs(b.X[k]));
    }
    assert_memory_equal(a.node_tag, b.node_tag, sizeof(int64_t) * (size_t)a.n_nodes);
    assert_memory_equal(a.type, b.type, sizeof(int) * (size_t)a.n_elems);
    assert_memory_equal(a.conn, b.conn, sizeof(fsi_idx) * FSI_FE_MAXNODES * (size_t)a.n_elems);
    assert_memory_equal(a.elem_tag, b.elem_tag, sizeof(int64_t) * (size_t)a.n_elems);
    assert_memory_equal(a.entity, b.entity, sizeof(int) * (size_t)a.n_elems);
    assert_int_equal(a.n_entities, b.n_entities);
    assert_int_equal(a.n_groups, 4);
    assert_int_equal(b.n_groups, 4);
    for (int g = 0; g < a.n_groups; g++) {
        assert_string_equal(a.groups[g].name, b.groups[g].name);
        assert_int_equal(a.groups[g].dim, b.groups[g].dim);
    }
    /* node tag 5 is (0.3232584472467723, 0) (the file's line); element 6 is 1 5 13 12 */
    assert_int_equal(a.node_tag[4], 5);
    assert_close(a.X[8], 0.3232584472467723, 1e-16);
    fsi_idx e6 = -1;
    for (fsi_idx k = 0; k < a.n_elems; k++) {
        e6 = a.elem_tag[k] == 6 ? k : e6;
    }
    assert_true(e6 >= 0);
    assert_int_equal(a.type[e6], FSI_FE_QUAD4);
    const int64_t want[4] = {1, 5, 13, 12};
    for (int k = 0; k < 4; k++) {
        assert_int_equal(a.node_tag[a.conn[(size_t)e6 * FSI_FE_MAXNODES + k]], want[k]);
    }
    assert_int_equal(a.elem_line[e6], 76); /* the line of "6 1 5 13 12" */
    fsi_fe_mesh_free(&a);
    fsi_fe_mesh_free(&b);
}

/* Physical groups through the model: "clamp" (x = 0) holds the 3 nodes at x = 0 and 2 faces
 * with outward normal -x; "load" the 3 at x = 2; "tip" the node (2, 1); "plate" every node. */
void test_msh_physical_groups(void **state)
{
    (void)state;
    struct fe_body b;
    memset(&b, 0, sizeof b);
    read_ok("plate_bin.msh", &b.mesh);
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    fe_body_make(&b, &prm);
    const fsi_real *X = fe_fld(&b, FSI_FE_F_REF);
    fsi_idx n;
    fsi_idx *nodes = fe_group(&b, "clamp", &n);
    assert_int_equal(n, 3);
    for (fsi_idx k = 0; k < n; k++) {
        assert_close(X[2 * nodes[k]], 0.0, 1e-15);
    }
    fsi_free(nodes);
    nodes = fe_group(&b, "load", &n);
    assert_int_equal(n, 3);
    fsi_free(nodes);
    nodes = fe_group(&b, "tip", &n);
    assert_int_equal(n, 1);
    assert_close(X[2 * nodes[0]], 2.0, 1e-15);
    assert_close(X[2 * nodes[0] + 1], 1.0, 1e-15);
    fsi_free(nodes);
    nodes = fe_group(&b, "plate", &n);
    assert_int_equal(n, 15);
    fsi_free(nodes);
    fsi_idx *faces, nf;
    assert_int_equal(fsi_fe_group_faces(b.fe, "clamp", &faces, &nf), FSI_OK);
    assert_int_equal(nf, 2);
    for (fsi_idx k = 0; k < nf; k++) {
        fsi_real nrm[2], x[2];
        fsi_fe_face_point(b.fe, faces[k], 0.5, x, NULL, nrm);
        assert_close(x[0], 0.0, 1e-15);
        assert_close(nrm[0], -1.0, 1e-15);
        assert_close(nrm[1], 0.0, 1e-15);
    }
    fsi_free(faces);
    assert_int_equal(fsi_fe_group_faces(b.fe, "plate", &faces, &nf), FSI_OK);
    assert_int_equal(nf, 12); /* the whole boundary: 4 + 2 + 4 + 2 edges */
    fsi_free(faces);
    const fsi_gid *gid = fsi_particles_gid(b.ps, b.ps->f_gid);
    fsi_idx tag_sum = 0;
    for (fsi_idx i = 0; i < b.ps->n_owned; i++) {
        tag_sum += (fsi_idx)gid[i];
    }
    assert_int_equal(tag_sum, 15 * 16 / 2); /* gids are the file's node tags 1..15 */
    assert_int_equal(fsi_fe_group_nodes(b.fe, "nothing", &nodes, &n), FSI_ERR_CONFIG);
    fsi_err_clear();
    fe_body_free(&b);
}

/* The "expect:" line of a fixture's $Comments section. */
static void fixture_expect(const char *name, char *out, size_t n)
{
    FILE *f = fopen(mesh_path(name), "rb");
    assert_non_null(f);
    char line[512];
    out[0] = 0;
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "expect: ", 8) == 0) {
            const size_t len = strcspn(line + 8, "\n");
            memcpy(out, line + 8, len < n ? len : n - 1);
            out[len < n ? len : n - 1] = 0;
            break;
        }
    }
    fclose(f);
}

/* Refusals: an inverted element (at create, through the check), 3D and unknown element types,
 * a truncated ASCII file and a truncated binary one; each message names the file and line (or
 * byte) and what is wrong, as the fixture's comment says. */
void test_msh_refusals_name_file_and_line(void **state)
{
    (void)state;
    const char *refused[] = {"hex.msh", "unknown_type.msh", "truncated.msh"};
    for (int k = 0; k < 3; k++) {
        char want[400];
        fixture_expect(refused[k], want, sizeof want);
        assert_true(want[0] != 0);
        struct fsi_fe_mesh m;
        fsi_err_clear();
        const fsi_err e = fsi_fe_mesh_read_msh(mesh_path(refused[k]), &m);
        assert_true(e == FSI_ERR_CONFIG || e == FSI_ERR_IO);
        printf("# %s: %s\n", refused[k], fsi_err_first());
        assert_non_null(strstr(fsi_err_first(), want));
        assert_int_equal(m.n_nodes, 0); /* nothing left allocated */
    }
    struct fsi_fe_mesh m;
    fsi_err_clear();
    assert_int_equal(fsi_fe_mesh_read_msh(mesh_path("truncated_bin.msh"), &m), FSI_ERR_IO);
    printf("# truncated_bin.msh: %s\n", fsi_err_first());
    assert_non_null(strstr(fsi_err_first(), "truncated_bin.msh: byte "));
    assert_non_null(strstr(fsi_err_first(), "truncated file: unexpected end in $Elements"));
    fsi_err_clear();
    assert_int_equal(fsi_fe_mesh_read_msh(mesh_path("no_such.msh"), &m), FSI_ERR_IO);
    assert_non_null(strstr(fsi_err_first(), "no_such.msh: cannot open"));
    /* the inverted element: read fine, refused by the check (and so by create) */
    char want[400];
    fixture_expect("inverted.msh", want, sizeof want);
    fsi_err_clear();
    assert_int_equal(fsi_fe_mesh_read_msh(mesh_path("inverted.msh"), &m), FSI_OK);
    struct fsi_particles *ps;
    assert_int_equal(fsi_particles_create(2, 16, &ps), FSI_OK);
    struct fsi_fe_params prm = fe_params(FSI_MAT_SVK);
    fsi_fe *fe = NULL;
    assert_int_equal(fsi_fe_create(&prm, &m, ps, &fe), FSI_ERR_CONFIG);
    printf("# inverted.msh: %s\n", fsi_err_first());
    assert_non_null(strstr(fsi_err_first(), want));
    assert_null(fe);
    fsi_particles_destroy(&ps);
    fsi_fe_mesh_free(&m);
    fsi_err_clear();
}

/* The element checks on hand-made meshes: a mesh numbered clockwise throughout is renumbered
 * (not refused); a bow-tie quadrangle, a zero-area triangle and a zero-length beam are refused
 * naming the element; the quality report of a skewed cell (a parallelogram at 45 degrees). */
void test_mesh_check_and_quality(void **state)
{
    (void)state;
    const fsi_real x0[2] = {0, 0}, size[2] = {2, 1};
    struct fsi_fe_mesh m;
    assert_int_equal(fsi_fe_mesh_rectangle(x0, size, 2, 1, FSI_FE_QUAD4, &m), FSI_OK);
    for (int e = 0; e < 2; e++) { /* both cells clockwise */
        fsi_idx *c = m.conn + e * FSI_FE_MAXNODES, t = c[1];
        c[1] = c[3];
        c[3] = t;
    }
    assert_int_equal(fsi_fe_mesh_check(&m), FSI_OK);
    const fsi_idx want0[4] = {0, 1, 4, 3};
    assert_memory_equal(m.conn, want0, sizeof want0);
    /* one cell a bow-tie: swap two adjacent corners */
    fsi_idx t = m.conn[FSI_FE_MAXNODES + 1];
    m.conn[FSI_FE_MAXNODES + 1] = m.conn[FSI_FE_MAXNODES + 2];
    m.conn[FSI_FE_MAXNODES + 2] = t;
    fsi_err_clear();
    assert_int_equal(fsi_fe_mesh_check(&m), FSI_ERR_CONFIG);
    printf("# bow-tie: %s\n", fsi_err_first());
    assert_non_null(strstr(fsi_err_first(), "rectangle: element 2 (quadrangle) is"));
    fsi_fe_mesh_free(&m);
    assert_int_equal(fsi_fe_mesh_rectangle(x0, size, 1, 1, FSI_FE_TRI3, &m), FSI_OK);
    m.X[2 * 2] = 1; /* node (0, 1) -> (1, 0.5), on the line (0,0)-(2,1): the second triangle */
    m.X[2 * 2 + 1] = 0.5; /* (0, 3, 2) collapses */
    fsi_err_clear();
    assert_int_equal(fsi_fe_mesh_check(&m), FSI_ERR_CONFIG);
    assert_non_null(strstr(fsi_err_first(), "element 2 (triangle) is degenerate"));
    fsi_fe_mesh_free(&m);
    const fsi_real a[2] = {0, 0}, b[2] = {1, 0};
    assert_int_equal(fsi_fe_mesh_segment(a, b, 2, &m), FSI_OK);
    assert_int_equal(fsi_fe_mesh_dim(&m), 1);
    m.X[2] = 0; /* node 1 onto node 0 */
    fsi_err_clear();
    assert_int_equal(fsi_fe_mesh_check(&m), FSI_ERR_CONFIG);
    assert_non_null(strstr(fsi_err_first(), "segment: element 1 (line) is degenerate"));
    fsi_fe_mesh_free(&m);
    /* a parallelogram: corners (0,0), (1,0), (2,1), (1,1): edges 1 and sqrt 2, 45 degrees */
    assert_int_equal(fsi_fe_mesh_rectangle(x0, size, 1, 1, FSI_FE_QUAD4, &m), FSI_OK);
    const fsi_real P[8] = {0, 0, 1, 0, 1, 1, 2, 1}; /* nodes 0 1 2 3; the cell is 0 1 3 2 */
    memcpy(m.X, P, sizeof P);
    struct fsi_fe_quality q;
    assert_int_equal(fsi_fe_mesh_quality(&m, &q), FSI_OK);
    assert_close(q.max_aspect, sqrt(2.0), 1e-12);
    assert_close(q.min_scaled_jacobian, sin(PI / 4), 1e-12);
    assert_close(q.min_jacobian, 0.25, 1e-12); /* cross = 1 at every corner, over 4 */
    assert_close(q.min_area, 1.0, 1e-12);
    assert_int_equal(q.worst_jacobian, 0);
    fsi_fe_mesh_free(&m);
    fsi_err_clear();
}
