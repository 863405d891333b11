/* SPDX-License-Identifier: MIT
 * tests/unit/io/test_params.c - the YAML deck layer (io/params.h): typed getters, error
 * locations (exact "<file>:<line>:<col>: " prefixes, counted by hand from the decks below),
 * unknown-key detection, --set overrides, inserted defaults and the write/re-load round trip. */
#define _POSIX_C_SOURCE 200809L /* mkstemp, close, unlink */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/err.h"
#include "core/mem.h"
#include "io/params.h"

/* ---- helpers ------------------------------------------------------------------------------ */

/* Check that @p got is @p want and that the first error line starts with @p prefix and
 * contains @p sub (either may be NULL); then forget the error. */
static void check_err(fsi_err got, fsi_err want, const char *prefix, const char *sub,
                      const char *expr, const char *file, int line)
{
    const char *msg = fsi_err_first();
    if (got != want || (prefix && strncmp(msg, prefix, strlen(prefix)) != 0) ||
        (sub && !strstr(msg, sub))) {
        print_error("%s returned %d (%s), expected %d\n  message: %s\n  want prefix: %s\n"
                    "  want substring: %s\n",
                    expr, (int)got, fsi_err_str(got), (int)want, msg, prefix ? prefix : "-",
                    sub ? sub : "-");
        _fail(file, line);
    }
    fsi_err_clear();
}
#define ERR(call, code, prefix, sub)                                                               \
    do {                                                                                           \
        fsi_err_clear();                                                                           \
        check_err((call), (code), (prefix), (sub), #call, __FILE__, __LINE__);                     \
    } while (0)

static void check_ok(fsi_err got, const char *expr, const char *file, int line)
{
    if (got != FSI_OK) {
        print_error("%s failed: %s\n", expr, fsi_err_message());
        _fail(file, line);
    }
}
#define OK(call) check_ok((call), #call, __FILE__, __LINE__)

static fsi_params *load(const char *text)
{
    fsi_params *p = NULL;
    fsi_err_clear();
    OK(fsi_params_load_string("deck.yml", text, &p));
    assert_non_null(p);
    return p;
}

/* Structural equality: same kinds, keys in the same order, same scalar text. */
static int tree_equal(const fsi_pnode *a, const fsi_pnode *b)
{
    if (fsi_pnode_is_scalar(a)) {
        return fsi_pnode_is_scalar(b) && strcmp(fsi_pnode_scalar(a), fsi_pnode_scalar(b)) == 0;
    }
    if (fsi_pnode_is_seq(a)) {
        if (!fsi_pnode_is_seq(b) || fsi_pnode_seq_len(a) != fsi_pnode_seq_len(b)) {
            return 0;
        }
        for (int i = 0; i < fsi_pnode_seq_len(a); i++) {
            if (!tree_equal(fsi_pnode_seq_at(a, i), fsi_pnode_seq_at(b, i))) {
                return 0;
            }
        }
        return 1;
    }
    if (!fsi_pnode_is_map(b) || fsi_pnode_map_len(a) != fsi_pnode_map_len(b)) {
        return 0;
    }
    for (int i = 0; i < fsi_pnode_map_len(a); i++) {
        if (strcmp(fsi_pnode_map_key(a, i), fsi_pnode_map_key(b, i)) != 0 ||
            !tree_equal(fsi_pnode_map_value(a, i), fsi_pnode_map_value(b, i))) {
            return 0;
        }
    }
    return 1;
}

static void temp_path(char *buf, size_t sz)
{
    snprintf(buf, sz, "/tmp/test_params_XXXXXX");
    const int fd = mkstemp(buf);
    assert_true(fd >= 0);
    close(fd);
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

static const char *const schemes[] = {"euler", "rk2", "rk4"};

/* ---- getters ------------------------------------------------------------------------------ */

static void test_getters(void **state)
{
    (void)state;
    fsi_params *p = load("solver:\n"
                         "  dt: 1.0e-5\n"
                         "  steps: 1000\n"
                         "  adaptive: yes\n"
                         "  scheme: rk2\n"
                         "  title: \"beam test\"\n"
                         "gravity: [0, -9.81, 0]\n"
                         "times: [0.1, 0.2]\n"
                         "empty_list: []\n"
                         "material: {E: 2e11, nu: 0.3}\n"
                         "bodies:\n"
                         "  - name: a\n");
    const fsi_pnode *root = fsi_params_root(p), *solver, *mat, *bodies;
    assert_string_equal(fsi_params_file(p), "deck.yml");
    OK(fsi_params_map(p, root, "solver", &solver));
    double dt = 0, g[3] = {0}, t[4] = {0};
    int steps = 0, scheme = -1, nt = -1;
    bool adaptive = false;
    const char *title = NULL;
    OK(fsi_params_real(p, solver, "dt", &dt));
    assert_true(dt == 1.0e-5);
    OK(fsi_params_int(p, solver, "steps", &steps));
    assert_int_equal(steps, 1000);
    OK(fsi_params_bool(p, solver, "adaptive", &adaptive));
    assert_true(adaptive);
    OK(fsi_params_enum(p, solver, "scheme", schemes, 3, &scheme));
    assert_int_equal(scheme, 1);
    OK(fsi_params_string(p, solver, "title", &title));
    assert_string_equal(title, "beam test");
    OK(fsi_params_vec(p, root, "gravity", 3, g));
    assert_true(g[0] == 0 && g[1] == -9.81 && g[2] == 0);
    OK(fsi_params_realseq(p, root, "times", 4, t, &nt));
    assert_int_equal(nt, 2);
    assert_true(t[0] == 0.1 && t[1] == 0.2);
    OK(fsi_params_realseq(p, root, "empty_list", 4, t, &nt));
    assert_int_equal(nt, 0);
    OK(fsi_params_map(p, root, "material", &mat));
    double E = 0, nu = 0;
    OK(fsi_params_real(p, mat, "E", &E));
    OK(fsi_params_real(p, mat, "nu", &nu));
    assert_true(E == 2e11 && nu == 0.3);
    OK(fsi_params_seq(p, root, "bodies", &bodies));
    assert_int_equal(fsi_pnode_seq_len(bodies), 1);
    const char *name = NULL;
    OK(fsi_params_string(p, fsi_pnode_seq_at(bodies, 0), "name", &name));
    assert_string_equal(name, "a");

    /* optional getters with the key present: the file wins over the default */
    double dt2 = 0, gd[3] = {7, 7, 7}, g2[3], t2[4];
    int steps2 = 0, scheme2 = 0, nt2 = 0;
    bool ad2 = false;
    const char *title2 = NULL;
    const fsi_pnode *m2 = NULL, *b2 = NULL;
    OK(fsi_params_real_opt(p, solver, "dt", 9.0, &dt2));
    OK(fsi_params_int_opt(p, solver, "steps", 9, &steps2));
    OK(fsi_params_bool_opt(p, solver, "adaptive", false, &ad2));
    OK(fsi_params_enum_opt(p, solver, "scheme", schemes, 3, 0, &scheme2));
    OK(fsi_params_string_opt(p, solver, "title", "x", &title2));
    OK(fsi_params_vec_opt(p, root, "gravity", 3, gd, g2));
    OK(fsi_params_realseq_opt(p, root, "times", 4, 1, gd, t2, &nt2));
    OK(fsi_params_map_opt(p, root, "material", &m2));
    OK(fsi_params_seq_opt(p, root, "bodies", &b2));
    assert_true(dt2 == dt && steps2 == 1000 && ad2 && scheme2 == 1);
    assert_string_equal(title2, "beam test");
    assert_true(g2[1] == -9.81 && nt2 == 2 && t2[1] == 0.2);
    assert_ptr_equal(m2, mat);
    assert_ptr_equal(b2, bodies);
    OK(fsi_params_check_unused(p));
    fsi_params_destroy(&p);
    assert_null(p);
    fsi_params_destroy(&p); /* NULL-safe */
    fsi_params_destroy(NULL);
}

static void test_number_forms(void **state)
{
    (void)state;
    fsi_params *p = load("a: 2e11\nb: 2.0E+11\nc: -1\nd: .5\ne: +3\nf: \"4.5\"\ng: 1e-320\n"
                         "i1: -7\ni2: 1e6\ni3: 2.0\ni4: 2147483647\ni5: -2147483648\n"
                         "b1: true\nb2: False\nb3: NO\nb4: on\nb5: Off\nb6: YES\n");
    const fsi_pnode *r = fsi_params_root(p);
    double v;
    OK(fsi_params_real(p, r, "a", &v));
    assert_true(v == 2e11);
    OK(fsi_params_real(p, r, "b", &v));
    assert_true(v == 2e11);
    OK(fsi_params_real(p, r, "c", &v));
    assert_true(v == -1);
    OK(fsi_params_real(p, r, "d", &v));
    assert_true(v == 0.5);
    OK(fsi_params_real(p, r, "e", &v));
    assert_true(v == 3);
    OK(fsi_params_real(p, r, "f", &v)); /* quoted numbers are accepted */
    assert_true(v == 4.5);
    OK(fsi_params_real(p, r, "g", &v)); /* underflow to a subnormal is still a number */
    assert_true(v > 0 && v < 1e-300);
    int i;
    OK(fsi_params_int(p, r, "i1", &i));
    assert_int_equal(i, -7);
    OK(fsi_params_int(p, r, "i2", &i));
    assert_int_equal(i, 1000000);
    OK(fsi_params_int(p, r, "i3", &i));
    assert_int_equal(i, 2);
    OK(fsi_params_int(p, r, "i4", &i));
    assert_int_equal(i, 2147483647);
    OK(fsi_params_int(p, r, "i5", &i));
    assert_int_equal(i, -2147483647 - 1);
    const char *keys[] = {"b1", "b2", "b3", "b4", "b5", "b6"};
    const bool want[] = {true, false, false, true, false, true};
    for (int k = 0; k < 6; k++) {
        bool b = !want[k];
        OK(fsi_params_bool(p, r, keys[k], &b));
        assert_true(b == want[k]);
    }
    OK(fsi_params_check_unused(p));
    fsi_params_destroy(&p);
}

static void test_wrong_types(void **state)
{
    (void)state;
    fsi_params *p = load("material:\n"         /* 1 */
                         "  E: abc\n"          /* 2 */
                         "  n: 2.5\n"          /* 3 */
                         "  big: 3000000000\n" /* 4 */
                         "  big2: -1e10\n"     /* 5 */
                         "  flag: maybe\n"     /* 6 */
                         "  list: [1, 2]\n"    /* 7 */
                         "  sub: {a: 1}\n"     /* 8 */
                         "  none:\n"           /* 9 */
                         "  x: 1 2\n"          /* 10 */
                         "  ws: \" 1\"\n");    /* 11 */
    const fsi_pnode *m = fsi_pnode_child(fsi_params_root(p), "material");
    double v;
    int i;
    bool b;
    const char *s;
    ERR(fsi_params_real(p, m, "E", &v), FSI_ERR_CONFIG,
        "deck.yml:2:6: key 'material.E': expected a number, got 'abc'", NULL);
    ERR(fsi_params_int(p, m, "n", &i), FSI_ERR_CONFIG,
        "deck.yml:3:6: key 'material.n': expected an integer, got '2.5'", NULL);
    ERR(fsi_params_int(p, m, "big", &i), FSI_ERR_CONFIG,
        "deck.yml:4:8: key 'material.big': integer out of range", NULL);
    ERR(fsi_params_int(p, m, "big2", &i), FSI_ERR_CONFIG, "deck.yml:5:9: ", "out of range");
    ERR(fsi_params_bool(p, m, "flag", &b), FSI_ERR_CONFIG,
        "deck.yml:6:9: key 'material.flag': expected a boolean", "got 'maybe'");
    ERR(fsi_params_real(p, m, "list", &v), FSI_ERR_CONFIG,
        "deck.yml:7:9: key 'material.list': expected a number, got a sequence", NULL);
    ERR(fsi_params_string(p, m, "sub", &s), FSI_ERR_CONFIG,
        "deck.yml:8:8: key 'material.sub': expected a string, got a mapping", NULL);
    ERR(fsi_params_real(p, m, "none", &v), FSI_ERR_CONFIG, "deck.yml:9:", "got an empty value");
    ERR(fsi_params_real(p, m, "x", &v), FSI_ERR_CONFIG, "deck.yml:10:6: ", "got '1 2'");
    ERR(fsi_params_real(p, m, "ws", &v), FSI_ERR_CONFIG, "deck.yml:11:7: ", "got ' 1'");
    /* a scalar used as a mapping; a sequence asked for as a mapping */
    const fsi_pnode *e = fsi_pnode_child(m, "E"), *out;
    ERR(fsi_params_real(p, e, "x", &v), FSI_ERR_CONFIG,
        "deck.yml:2:6: key 'material.E': expected a mapping (holding 'x'), got 'abc'", NULL);
    ERR(fsi_params_map(p, m, "list", &out), FSI_ERR_CONFIG,
        "deck.yml:7:9: key 'material.list': expected a mapping, got a sequence", NULL);
    ERR(fsi_params_seq(p, m, "sub", &out), FSI_ERR_CONFIG,
        "deck.yml:8:8: key 'material.sub': expected a sequence", NULL);
    ERR(fsi_params_map_opt(p, m, "E", &out), FSI_ERR_CONFIG, "deck.yml:2:6: ", "a mapping");
    ERR(fsi_params_seq_opt(p, m, "E", &out), FSI_ERR_CONFIG, "deck.yml:2:6: ", "a sequence");
    /* optional getters are as strict as required ones when the key is present */
    ERR(fsi_params_real_opt(p, m, "E", 1.0, &v), FSI_ERR_CONFIG, "deck.yml:2:6: ", NULL);
    ERR(fsi_params_int_opt(p, m, "n", 1, &i), FSI_ERR_CONFIG, "deck.yml:3:6: ", NULL);
    ERR(fsi_params_bool_opt(p, m, "flag", true, &b), FSI_ERR_CONFIG, "deck.yml:6:9: ", NULL);
    ERR(fsi_params_string_opt(p, m, "list", "d", &s), FSI_ERR_CONFIG, "deck.yml:7:9: ", NULL);
    fsi_params_destroy(&p);
}

static void test_nonfinite(void **state)
{
    (void)state;
    fsi_params *p = load("a: .nan\nb: .inf\nc: -.Inf\nd: nan\ne: inf\nf: 1e400\ng: [1, .nan]\n");
    const fsi_pnode *r = fsi_params_root(p);
    const char *keys[] = {"a", "b", "c", "d", "e", "f"};
    char prefix[64];
    double v, g[2];
    for (int k = 0; k < 6; k++) {
        snprintf(prefix, sizeof prefix, "deck.yml:%d:4: key '%s': must be finite", k + 1, keys[k]);
        ERR(fsi_params_real(p, r, keys[k], &v), FSI_ERR_CONFIG, prefix, NULL);
    }
    ERR(fsi_params_vec(p, r, "g", 2, g), FSI_ERR_CONFIG,
        "deck.yml:7:8: key 'g[1]': must be finite, got '.nan'", NULL);
    fsi_params_destroy(&p);
}

static void test_missing_required(void **state)
{
    (void)state;
    fsi_params *p = load("# a comment\n"
                         "output:\n"
                         "  dir: out\n"
                         "solver:\n"
                         "  steps: 3\n");
    const fsi_pnode *r = fsi_params_root(p), *solver = fsi_pnode_child(r, "solver"), *m;
    double v, g[3];
    int i, n;
    bool b;
    const char *s;
    ERR(fsi_params_real(p, solver, "dt", &v), FSI_ERR_CONFIG,
        "deck.yml:5:3: missing required key 'solver.dt' (expected a number)", NULL);
    ERR(fsi_params_int(p, solver, "n", &i), FSI_ERR_CONFIG,
        "deck.yml:5:3: missing required key 'solver.n'", NULL);
    ERR(fsi_params_bool(p, solver, "b", &b), FSI_ERR_CONFIG, "deck.yml:5:3: missing", NULL);
    ERR(fsi_params_string(p, solver, "s", &s), FSI_ERR_CONFIG, "deck.yml:5:3: missing", NULL);
    ERR(fsi_params_enum(p, solver, "scheme", schemes, 3, &i), FSI_ERR_CONFIG,
        "deck.yml:5:3: missing required key 'solver.scheme'", NULL);
    ERR(fsi_params_vec(p, solver, "g", 3, g), FSI_ERR_CONFIG, "deck.yml:5:3: missing",
        "a sequence of 3 numbers");
    ERR(fsi_params_realseq(p, solver, "t", 3, g, &n), FSI_ERR_CONFIG, "deck.yml:5:3: missing",
        NULL);
    ERR(fsi_params_map(p, r, "fluid", &m), FSI_ERR_CONFIG,
        "deck.yml:2:1: missing required key 'fluid' (expected a mapping)", NULL);
    ERR(fsi_params_seq(p, r, "bodies", &m), FSI_ERR_CONFIG,
        "deck.yml:2:1: missing required key 'bodies'", NULL);
    fsi_params_destroy(&p);
}

static void test_enum_vec_realseq_errors(void **state)
{
    (void)state;
    fsi_params *p = load("scheme: rk5\n"
                         "method: zzz\n"
                         "g: [0, 1]\n"
                         "h: 5\n"
                         "k: [1, x, 3]\n"
                         "t: [1, 2, 3, 4]\n");
    const fsi_pnode *r = fsi_params_root(p);
    int i;
    double v[4];
    int n;
    ERR(fsi_params_enum(p, r, "scheme", schemes, 3, &i), FSI_ERR_CONFIG,
        "deck.yml:1:9: key 'scheme': unknown value 'rk5' (allowed: 'euler', 'rk2', 'rk4'); "
        "did you mean 'rk2'?",
        NULL);
    ERR(fsi_params_enum_opt(p, r, "method", schemes, 3, 0, &i), FSI_ERR_CONFIG,
        "deck.yml:2:9: key 'method': unknown value 'zzz' (allowed: 'euler', 'rk2', 'rk4')", NULL);
    ERR(fsi_params_vec(p, r, "g", 3, v), FSI_ERR_CONFIG,
        "deck.yml:3:4: key 'g': expected 3 numbers, got 2", NULL);
    ERR(fsi_params_vec(p, r, "h", 3, v), FSI_ERR_CONFIG,
        "deck.yml:4:4: key 'h': expected a sequence of 3 numbers, got '5'", NULL);
    ERR(fsi_params_vec(p, r, "k", 3, v), FSI_ERR_CONFIG,
        "deck.yml:5:8: key 'k[1]': expected a number, got 'x'", NULL);
    ERR(fsi_params_realseq(p, r, "t", 3, v, &n), FSI_ERR_CONFIG,
        "deck.yml:6:4: key 't': expected at most 3 numbers, got 4", NULL);
    ERR(fsi_params_realseq_opt(p, r, "h", 3, 0, NULL, v, &n), FSI_ERR_CONFIG,
        "deck.yml:4:4: key 'h': expected a sequence of at most 3 numbers", NULL);
    ERR(fsi_params_vec_opt(p, r, "g", 3, v, v), FSI_ERR_CONFIG, "deck.yml:3:4: ", NULL);
    fsi_params_destroy(&p);
}

/* ---- bodies: sequences of mappings, paths and range checks -------------------------------- */

static void test_bodies_paths(void **state)
{
    (void)state;
    fsi_params *p = load("bodies:\n"         /* 1 */
                         "  - name: a\n"     /* 2 */
                         "    material:\n"   /* 3 */
                         "      E: 1e9\n"    /* 4 */
                         "  - name: b\n"     /* 5 */
                         "    material:\n"   /* 6 */
                         "      E: -1\n"     /* 7 */
                         "      nu: 0.3\n"); /* 8 */
    const fsi_pnode *bodies;
    OK(fsi_params_seq(p, fsi_params_root(p), "bodies", &bodies));
    assert_int_equal(fsi_pnode_seq_len(bodies), 2);
    assert_string_equal(fsi_pnode_path(bodies), "bodies");
    assert_int_equal(fsi_pnode_line(bodies), 2);
    assert_int_equal(fsi_pnode_col(bodies), 3);
    const fsi_pnode *b1 = fsi_pnode_seq_at(bodies, 1), *mat;
    assert_null(fsi_pnode_seq_at(bodies, 2));
    assert_null(fsi_pnode_seq_at(bodies, -1));
    assert_string_equal(fsi_pnode_path(b1), "bodies[1]");
    assert_int_equal(fsi_pnode_line(b1), 5);
    assert_int_equal(fsi_pnode_col(b1), 5);
    OK(fsi_params_map(p, b1, "material", &mat));
    assert_string_equal(fsi_pnode_path(mat), "bodies[1].material");
    const fsi_pnode *E = fsi_pnode_child(mat, "E");
    assert_string_equal(fsi_pnode_path(E), "bodies[1].material.E");
    assert_int_equal(fsi_pnode_line(E), 7);
    assert_int_equal(fsi_pnode_col(E), 10);
    assert_string_equal(fsi_pnode_file(E), "deck.yml");
    assert_string_equal(fsi_pnode_scalar(E), "-1");
    assert_null(fsi_pnode_scalar(mat));
    double e = 0;
    OK(fsi_params_real(p, mat, "E", &e));
    OK(fsi_params_require(p, mat, "E", e < 0, "never shown"));
    ERR(fsi_params_require(p, mat, "E", e > 0, "must be > 0, got %g", e), FSI_ERR_CONFIG,
        "deck.yml:7:10: key 'bodies[1].material.E': must be > 0, got -1", NULL);
    /* absent key: located at the mapping; NULL key: at the mapping itself */
    ERR(fsi_params_require(p, mat, "G", 0, "needs E or G"), FSI_ERR_CONFIG,
        "deck.yml:7:7: key 'bodies[1].material.G': needs E or G", NULL);
    ERR(fsi_params_require(p, mat, NULL, 0, "inconsistent"), FSI_ERR_CONFIG,
        "deck.yml:7:7: key 'bodies[1].material': inconsistent", NULL);
    ERR(fsi_params_require(p, fsi_params_root(p), NULL, 0, "bad"), FSI_ERR_CONFIG,
        "deck.yml:1:1: top level: bad", NULL);
    ERR(fsi_params_require(NULL, mat, "E", 0, "x"), FSI_ERR_ARG, NULL, NULL);
    /* the first body was never read */
    ERR(fsi_params_check_unused(p), FSI_ERR_CONFIG,
        "deck.yml:2:5: unknown key 'bodies[0].name'\n"
        "deck.yml:3:5: unknown key 'bodies[0].material'\n"
        "deck.yml:5:5: unknown key 'bodies[1].name'\n"
        "deck.yml:8:7: unknown key 'bodies[1].material.nu'",
        NULL);
    fsi_params_destroy(&p);
}

/* ---- navigation and used flags ------------------------------------------------------------ */

static void test_navigation(void **state)
{
    (void)state;
    fsi_params *p = load("a: 1\nmaterials:\n  steel: {E: 2e11}\n  alu: {E: 7e10}\nraw: {x: [1]}\n");
    const fsi_pnode *r = fsi_params_root(p);
    assert_true(fsi_pnode_is_map(r));
    assert_false(fsi_pnode_is_seq(r));
    assert_false(fsi_pnode_is_scalar(r));
    assert_string_equal(fsi_pnode_path(r), "");
    assert_int_equal(fsi_pnode_map_len(r), 3);
    assert_string_equal(fsi_pnode_map_key(r, 0), "a");
    assert_true(fsi_pnode_is_scalar(fsi_pnode_map_value(r, 0)));
    assert_null(fsi_pnode_map_key(r, 3));
    assert_null(fsi_pnode_map_value(r, -1));
    assert_int_equal(fsi_pnode_seq_len(r), 0);
    assert_int_equal(fsi_pnode_map_len(fsi_pnode_map_value(r, 0)), 0);
    assert_null(fsi_pnode_child(fsi_pnode_map_value(r, 0), "x")); /* not a mapping */
    assert_null(fsi_pnode_child(r, "missing"));
    assert_null(fsi_pnode_child(NULL, "a"));
    assert_false(fsi_pnode_is_map(NULL));
    assert_null(fsi_pnode_path(NULL));
    assert_int_equal(fsi_pnode_line(NULL), 0);
    /* iterating marks nothing */
    ERR(fsi_params_check_unused(p), FSI_ERR_CONFIG, "deck.yml:1:1: unknown key 'a'\n", NULL);
    assert_non_null(fsi_pnode_child(r, "a"));
    /* a user-named map: iterate, mark each entry, read inside */
    const fsi_pnode *mats = fsi_pnode_child(r, "materials");
    for (int i = 0; i < fsi_pnode_map_len(mats); i++) {
        const fsi_pnode *m = fsi_pnode_map_value(mats, i);
        fsi_pnode_mark_used(m);
        double E;
        OK(fsi_params_real(p, m, "E", &E));
    }
    ERR(fsi_params_check_unused(p), FSI_ERR_CONFIG, "deck.yml:5:1: unknown key 'raw'", NULL);
    fsi_pnode_mark_tree_used(fsi_pnode_child(r, "raw"));
    OK(fsi_params_check_unused(p));
    fsi_pnode_mark_used(NULL);
    fsi_pnode_mark_tree_used(NULL);
    fsi_params_destroy(&p);
}

/* ---- unknown keys ------------------------------------------------------------------------- */

static void test_unknown_keys(void **state)
{
    (void)state;
    fsi_params *p = load("solver:\n"    /* 1 */
                         "  dt: 1\n"    /* 2 */
                         "  dtt: 2\n"   /* 3 */
                         "  stpes: 3\n" /* 4 */
                         "outptu:\n"    /* 5 */
                         "  x: 1\n"     /* 6 */
                         "zzz: 1\n");   /* 7 */
    const fsi_pnode *r = fsi_params_root(p), *solver;
    OK(fsi_params_map(p, r, "solver", &solver));
    double dt;
    int steps;
    OK(fsi_params_real(p, solver, "dt", &dt));
    OK(fsi_params_int_opt(p, solver, "steps", 5, &steps)); /* inserted: a used sibling */
    assert_null(fsi_pnode_child(r, "output"));             /* asked for, absent */
    ERR(fsi_params_check_unused(p), FSI_ERR_CONFIG,
        "deck.yml:3:3: unknown key 'solver.dtt' (did you mean 'dt'?)\n"
        "deck.yml:4:3: unknown key 'solver.stpes' (did you mean 'steps'?)\n"
        "deck.yml:5:1: unknown key 'outptu' (did you mean 'output'?)\n"
        "deck.yml:7:1: unknown key 'zzz'",
        NULL);
    fsi_params_destroy(&p);

    /* many unknown keys: one error, the message stays bounded */
    char deck[8192] = "";
    for (int k = 0; k < 100; k++) {
        char line[64];
        snprintf(line, sizeof line, "unknown_key_number_%03d: %d\n", k, k);
        strcat(deck, line);
    }
    p = load(deck);
    ERR(fsi_params_check_unused(p), FSI_ERR_CONFIG,
        "deck.yml:1:1: unknown key 'unknown_key_number_000'\n", "more unknown keys)");
    fsi_params_destroy(&p);
}

/* ---- --set -------------------------------------------------------------------------------- */

/* A misspelt required key is reported as the unknown key it is, at the typo, with the missing
 * key as its did-you-mean - but only once the reading is complete: until then the close entry
 * might be a key read later (min/max), so it stands in for the missing key meanwhile. */
static void test_misspelt_required(void **state)
{
    (void)state;
    fsi_params *p = load("material:\n"       /* 1 */
                         "  density: 1000\n" /* 2 */
                         "  youngs: 2.0e9\n" /* 3 */
                         "  poisson: 0.3\n"  /* 4 */
                         "  pisson: 1\n");   /* 5 */
    const fsi_pnode *r = fsi_params_root(p), *m;
    double rho, E, nu;
    OK(fsi_params_map(p, r, "material", &m));
    OK(fsi_params_real(p, m, "density", &rho));
    OK(fsi_params_real(p, m, "young", &E)); /* the typo stands in: the reading goes on */
    assert_true(E == 2.0e9);
    const fsi_pnode *y = fsi_pnode_child(m, "young");
    assert_non_null(y);
    assert_string_equal(fsi_pnode_path(y), "material.youngs");
    OK(fsi_params_real(p, m, "young", &E)); /* read twice: the same stand-in */
    OK(fsi_params_require(p, m, "young", E > 0, "must be > 0"));
    OK(fsi_params_real(p, m, "poisson", &nu));
    ERR(fsi_params_check_unused(p), FSI_ERR_CONFIG,
        "deck.yml:3:3: unknown key 'material.youngs' (did you mean 'young'?)\n"
        "deck.yml:5:3: unknown key 'material.pisson' (did you mean 'poisson'?)",
        NULL);
    fsi_params_destroy(&p);

    /* the close entry is a key read later: then the required key is missing after all */
    p = load("box:\n"            /* 1 */
             "  max: [1, 2]\n"); /* 2 */
    r = fsi_params_root(p);
    double lo[2], hi[2];
    OK(fsi_params_map(p, r, "box", &m));
    OK(fsi_params_vec(p, m, "min", 2, lo));
    ERR(fsi_params_vec(p, m, "max", 2, hi), FSI_ERR_CONFIG,
        "deck.yml:2:3: missing required key 'box.min' (expected a sequence of 2 numbers)", NULL);
    ERR(fsi_params_check_unused(p), FSI_ERR_CONFIG,
        "deck.yml:2:3: missing required key 'box.min' (expected a sequence of 2 numbers)", NULL);
    fsi_params_destroy(&p);

    /* read by name without a getter (fsi_pnode_child): the check reports the missing key */
    p = load("solver:\n"    /* 1 */
             "  dtt: 1\n"); /* 2 */
    const fsi_pnode *sv = fsi_pnode_child(fsi_params_root(p), "solver");
    double dt;
    OK(fsi_params_real(p, sv, "dt", &dt));
    assert_non_null(fsi_pnode_child(sv, "dtt"));
    ERR(fsi_params_check_unused(p), FSI_ERR_CONFIG,
        "deck.yml:2:3: missing required key 'solver.dt' (expected a number)", NULL);
    fsi_params_destroy(&p);

    /* another deck error while a stand-in is in use: the missing key, as without stand-ins */
    p = load("m:\n"               /* 1 */
             "  densty: 1000\n"   /* 2 */
             "  yuong: stiff\n"   /* 3 */
             "  poisson: 0.7\n"); /* 4 */
    m = fsi_pnode_child(fsi_params_root(p), "m");
    OK(fsi_params_real(p, m, "density", &rho));
    ERR(fsi_params_real(p, m, "young", &E), FSI_ERR_CONFIG,
        "deck.yml:2:3: missing required key 'm.density' (expected a number)", NULL);
    OK(fsi_params_real(p, m, "poisson", &nu));
    ERR(fsi_params_require(p, m, "poisson", nu < 0.5, "must be < 0.5"), FSI_ERR_CONFIG,
        "deck.yml:2:3: missing required key 'm.density' (expected a number)", NULL);
    ERR(fsi_params_int(p, m, "n", &(int){0}), FSI_ERR_CONFIG,
        "deck.yml:2:3: missing required key 'm.density'", NULL);
    fsi_params_destroy(&p);

    /* nothing close (and a one-letter key is never a typo of another): missing at once */
    p = load("a:\n"       /* 1 */
             "  m: 1\n"); /* 2 */
    int n;
    ERR(fsi_params_int(p, fsi_pnode_child(fsi_params_root(p), "a"), "n", &n), FSI_ERR_CONFIG,
        "deck.yml:2:3: missing required key 'a.n' (expected an integer)", NULL);
    fsi_params_destroy(&p);
}

static void test_set(void **state)
{
    (void)state;
    fsi_params *p = load("solver:\n"
                         "  dt: 1e-5\n"
                         "material:\n"
                         "  E: 1\n"
                         "bodies:\n"
                         "  - name: a\n"
                         "    material: {E: 1}\n"
                         "  - name: b\n"
                         "    material: {E: 2}\n");
    OK(fsi_params_set(p, "solver.dt=2e-5"));                       /* existing scalar */
    OK(fsi_params_set(p, "output.dir.sub='my dir'"));              /* new nested key */
    OK(fsi_params_set(p, "bodies.1.material.E=3"));                /* sequence index */
    OK(fsi_params_set(p, "bodies.2={name: c, material: {E: 4}}")); /* append */
    OK(fsi_params_set(p, "gravity=[0, -9.81, 0]"));                /* flow sequence */
    OK(fsi_params_set(p, "material.E=abc"));                       /* bad value, found on read */
    OK(fsi_params_set(p, "solver.dtx=1"));                         /* typo, found by check_unused */
    const fsi_pnode *r = fsi_params_root(p), *solver = fsi_pnode_child(r, "solver");
    double dt, g[3], E;
    OK(fsi_params_real(p, solver, "dt", &dt));
    assert_true(dt == 2e-5);
    const fsi_pnode *n = fsi_pnode_child(solver, "dt");
    assert_string_equal(fsi_pnode_file(n), "--set");
    assert_int_equal(fsi_pnode_line(n), 1);
    assert_int_equal(fsi_pnode_col(n), 11);
    assert_string_equal(fsi_pnode_path(n), "solver.dt");
    const fsi_pnode *out, *dir;
    const char *sub;
    OK(fsi_params_map(p, r, "output", &out));
    OK(fsi_params_map(p, out, "dir", &dir));
    assert_string_equal(fsi_pnode_path(dir), "output.dir");
    OK(fsi_params_string(p, dir, "sub", &sub));
    assert_string_equal(sub, "my dir");
    const fsi_pnode *bodies;
    OK(fsi_params_seq(p, r, "bodies", &bodies));
    assert_int_equal(fsi_pnode_seq_len(bodies), 3);
    for (int i = 0; i < 3; i++) {
        const fsi_pnode *b = fsi_pnode_seq_at(bodies, i), *m;
        const char *name;
        OK(fsi_params_string(p, b, "name", &name));
        OK(fsi_params_map(p, b, "material", &m));
        OK(fsi_params_real(p, m, "E", &E));
        assert_true(E == (i == 0 ? 1 : i + 2));
        if (i == 2) {
            assert_string_equal(name, "c");
            assert_string_equal(fsi_pnode_path(fsi_pnode_child(m, "E")), "bodies[2].material.E");
            assert_string_equal(fsi_pnode_file(m), "--set");
        }
    }
    OK(fsi_params_vec(p, r, "gravity", 3, g));
    assert_true(g[1] == -9.81);
    const fsi_pnode *mat = fsi_pnode_child(r, "material");
    ERR(fsi_params_real(p, mat, "E", &E), FSI_ERR_CONFIG,
        "--set:6:12: key 'material.E': expected a number, got 'abc'", NULL);
    ERR(fsi_params_check_unused(p), FSI_ERR_CONFIG,
        "--set:7:8: unknown key 'solver.dtx' (did you mean 'dt'?)", NULL);

    /* errors name the assignment and leave the tree alone */
    ERR(fsi_params_set(p, "abc"), FSI_ERR_CONFIG, "--set abc: expected key.path=value", NULL);
    ERR(fsi_params_set(p, "a.b="), FSI_ERR_CONFIG, "--set a.b=: empty value", NULL);
    ERR(fsi_params_set(p, "a.b=  "), FSI_ERR_CONFIG, "--set a.b=  : empty value", NULL);
    ERR(fsi_params_set(p, "a.b=# note"), FSI_ERR_CONFIG, "--set a.b=# note: empty value", NULL);
    ERR(fsi_params_set(p, "=3"), FSI_ERR_CONFIG, "--set =3: empty key", NULL);
    ERR(fsi_params_set(p, "a..b=1"), FSI_ERR_CONFIG, "--set a..b=1: empty key segment at column 3",
        NULL);
    ERR(fsi_params_set(p, "gravity=[1, 2"), FSI_ERR_CONFIG, "--set gravity=[1, 2: column ", NULL);
    ERR(fsi_params_set(p, "title=a: b"), FSI_ERR_CONFIG, "--set title=a: b: the value must be",
        NULL);
    ERR(fsi_params_set(p, "bodies.5.name=x"), FSI_ERR_CONFIG,
        "--set bodies.5.name=x: index 5 is out of range, 'bodies' has 3 elements", NULL);
    ERR(fsi_params_set(p, "bodies.x.name=x"), FSI_ERR_CONFIG,
        "--set bodies.x.name=x: 'bodies' is a sequence; 'x' is not an index", NULL);
    ERR(fsi_params_set(p, "solver.dt.x=1"), FSI_ERR_CONFIG,
        "--set solver.dt.x=1: 'solver.dt' is a scalar, it has no key 'x'", NULL);
    ERR(fsi_params_set(p, "x=*a"), FSI_ERR_CONFIG, "--set x=*a: column 3: ", "alias");
    ERR(fsi_params_set(NULL, "a=1"), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_set(p, NULL), FSI_ERR_ARG, NULL, NULL);
    assert_null(fsi_pnode_child(r, "a"));
    assert_null(fsi_pnode_child(r, "x"));
    assert_null(fsi_pnode_child(r, "title"));
    /* the line of --set nodes is the ordinal of the call, failed calls included (7 + 12) */
    OK(fsi_params_set(p, "solver.dt=3"));
    assert_int_equal(fsi_pnode_line(fsi_pnode_child(solver, "dt")), 20);
    fsi_params_destroy(&p);
}

/* ---- defaults, write, re-load ------------------------------------------------------------- */

static void test_defaults_write_reload(void **state)
{
    (void)state;
    fsi_params *p = load("solver:\n"
                         "  dt: 1e-5\n"
                         "text:\n"
                         "  quoted_yes: \"yes\"\n"
                         "  colon: 'a: b'\n"
                         "  hash: \"x # y\"\n"
                         "  empty:\n"
                         "  unicode: \"\xc3\xa9t\xc3\xa9\"\n"
                         "  block: |\n"
                         "    line one\n"
                         "    line two\n"
                         "  nested: [[1, 2], [3]]\n"
                         "  bodies:\n"
                         "    - {name: a, v: [1, 2]}\n");
    OK(fsi_params_set(p, "solver.cfl=0.25"));
    const fsi_pnode *r = fsi_params_root(p), *solver = fsi_pnode_child(r, "solver"), *out;
    double dt, cfl, tend, g[3], t[4];
    const double gdef[3] = {0, -9.81, 0}, tdef[2] = {0.5, 1.0 / 3.0};
    int steps, scheme, nt;
    bool restart;
    const char *name, *nothing;
    OK(fsi_params_real(p, solver, "dt", &dt));
    OK(fsi_params_real_opt(p, solver, "cfl", 0.3, &cfl));
    assert_true(cfl == 0.25);
    OK(fsi_params_real_opt(p, solver, "t_end", 0.1, &tend));
    assert_true(tend == 0.1);
    const fsi_pnode *ins = fsi_pnode_child(solver, "t_end");
    assert_non_null(ins); /* inserted, located at the parent mapping */
    assert_int_equal(fsi_pnode_line(ins), 2);
    assert_int_equal(fsi_pnode_col(ins), 3);
    assert_string_equal(fsi_pnode_path(ins), "solver.t_end");
    OK(fsi_params_real_opt(p, solver, "sentinel", NAN, &tend)); /* not inserted */
    assert_true(isnan(tend));
    assert_null(fsi_pnode_child(solver, "sentinel"));
    OK(fsi_params_int_opt(p, solver, "steps", 100, &steps));
    assert_int_equal(steps, 100);
    OK(fsi_params_bool_opt(p, solver, "restart", false, &restart));
    assert_false(restart);
    OK(fsi_params_enum_opt(p, solver, "scheme", schemes, 3, 2, &scheme));
    assert_int_equal(scheme, 2);
    OK(fsi_params_vec_opt(p, solver, "gravity", 3, gdef, g));
    assert_true(g[1] == -9.81);
    OK(fsi_params_realseq_opt(p, solver, "times", 4, 2, tdef, t, &nt));
    assert_int_equal(nt, 2);
    assert_true(t[1] == 1.0 / 3.0);
    OK(fsi_params_map_opt(p, r, "output", &out));
    assert_non_null(out);
    assert_true(fsi_pnode_is_map(out));
    OK(fsi_params_string_opt(p, out, "name", "run one", &name));
    assert_string_equal(name, "run one");
    OK(fsi_params_string_opt(p, out, "restart_file", NULL, &nothing));
    assert_null(nothing);
    const fsi_pnode *probes;
    OK(fsi_params_seq_opt(p, out, "probes", &probes));
    assert_int_equal(fsi_pnode_seq_len(probes), 0);
    const fsi_pnode *text = fsi_pnode_child(r, "text");
    const char *s;
    OK(fsi_params_string(p, text, "block", &s));
    assert_string_equal(s, "line one\nline two\n");
    OK(fsi_params_string(p, text, "empty", &s));
    assert_string_equal(s, "");
    fsi_pnode_mark_tree_used(text);
    OK(fsi_params_check_unused(p)); /* inserted defaults are used */

    char path[64];
    temp_path(path, sizeof path);
    OK(fsi_params_write(p, path));
    fsi_params *q = NULL;
    OK(fsi_params_load(path, &q));
    assert_string_equal(fsi_params_file(q), path);
    assert_true(tree_equal(fsi_params_root(p), fsi_params_root(q)));
    /* the written deck reads back to the same values */
    const fsi_pnode *qs = fsi_pnode_child(fsi_params_root(q), "solver");
    double t_end2, t2[4];
    int nt2;
    OK(fsi_params_real(q, qs, "t_end", &t_end2));
    assert_true(t_end2 == 0.1);
    OK(fsi_params_realseq(q, qs, "times", 4, t2, &nt2));
    assert_true(nt2 == 2 && t2[1] == 1.0 / 3.0);
    OK(fsi_params_string(q, fsi_pnode_child(fsi_params_root(q), "output"), "name", &s));
    assert_string_equal(s, "run one");
    /* writing the reloaded tree again gives the same tree once more */
    char path2[64];
    temp_path(path2, sizeof path2);
    OK(fsi_params_write(q, path2));
    fsi_params *q2 = NULL;
    OK(fsi_params_load(path2, &q2));
    assert_true(tree_equal(fsi_params_root(q), fsi_params_root(q2)));
    fsi_params_destroy(&q2);
    fsi_params_destroy(&q);
    unlink(path);
    unlink(path2);
    ERR(fsi_params_write(p, "/nonexistent-dir/deck.yml"), FSI_ERR_IO, NULL,
        "/nonexistent-dir/deck.yml");
    ERR(fsi_params_write(NULL, path), FSI_ERR_ARG, NULL, NULL);
    fsi_params_destroy(&p);
}

/* ---- malformed decks ---------------------------------------------------------------------- */

static void load_fails(const char *text, fsi_err code, const char *prefix, const char *sub,
                       int line)
{
    fsi_params *p = (fsi_params *)&line; /* must be reset to NULL on failure */
    fsi_err_clear();
    check_err(fsi_params_load_string("deck.yml", text, &p), code, prefix, sub, text, __FILE__,
              line);
    assert_null(p);
}
#define LOAD_FAILS(text, code, prefix, sub) load_fails((text), (code), (prefix), (sub), __LINE__)

static void test_malformed(void **state)
{
    (void)state;
    /* unclosed bracket: reported where the scanner gave up, with the opening position */
    LOAD_FAILS("a: 1\nb: [1, 2\nc: 3\n", FSI_ERR_CONFIG,
               "deck.yml:3:", "flow sequence at line 2, column 4");
    /* bad indentation */
    LOAD_FAILS("solver:\n  dt: 1\n    steps: 2\n", FSI_ERR_CONFIG,
               "deck.yml:3:10: ", "mapping values are not allowed");
    LOAD_FAILS("solver:\n  dt: 1\n steps: 2\n", FSI_ERR_CONFIG, "deck.yml:3:", NULL);
    LOAD_FAILS("a:\n\tb: 1\n", FSI_ERR_CONFIG, "deck.yml:2:1: ", "a tab; YAML indents with spaces");
    LOAD_FAILS("a: \"unterminated\n", FSI_ERR_CONFIG, "deck.yml:", "quoted scalar");
    LOAD_FAILS("a: \xff\xfe\n", FSI_ERR_CONFIG, "deck.yml:1:4: ", "byte 0xff");
    LOAD_FAILS("solver:\n  dt: 1\n  dt: 2\n", FSI_ERR_CONFIG,
               "deck.yml:3:3: duplicate key 'solver.dt' (first at line 2, column 3)", NULL);
    LOAD_FAILS("a: 1\na: 2\n", FSI_ERR_CONFIG, "deck.yml:2:1: duplicate key 'a'", NULL);
    LOAD_FAILS("", FSI_ERR_CONFIG, "deck.yml:1:1: the deck is empty", NULL);
    LOAD_FAILS("# only a comment\n\n", FSI_ERR_CONFIG, "deck.yml:1:1: the deck is empty", NULL);
    LOAD_FAILS("---\n", FSI_ERR_CONFIG, "deck.yml:", "must be a mapping");
    LOAD_FAILS("42\n", FSI_ERR_CONFIG, "deck.yml:1:1: the top level of the deck must be a mapping",
               "got '42'");
    LOAD_FAILS("- a\n- b\n", FSI_ERR_CONFIG, "deck.yml:1:1: ", "got a sequence");
    LOAD_FAILS("a: 1\n---\nb: 2\n", FSI_ERR_CONFIG, "deck.yml:2:1: a second YAML document", NULL);
    LOAD_FAILS("a: &x 1\nb: *x\n", FSI_ERR_CONFIG, "deck.yml:2:4: YAML alias '*x'", NULL);
    LOAD_FAILS("? [1, 2]\n: x\n", FSI_ERR_CONFIG, "deck.yml:1:3: a mapping key must be a scalar",
               NULL);
    LOAD_FAILS("a: \"x\\0y\"\n", FSI_ERR_CONFIG, "deck.yml:1:4: value contains a NUL", NULL);
    char deep[1024] = "a: ";
    for (int k = 0; k < 300; k++) {
        strcat(deep, "[");
    }
    LOAD_FAILS(deep, FSI_ERR_CONFIG, "deck.yml:1:", "nesting deeper than");
    fsi_params *p = NULL;
    ERR(fsi_params_load_string(NULL, "a: 1", &p), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_load_string("x", NULL, &p), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_load_string("x", "a: 1", NULL), FSI_ERR_ARG, NULL, NULL);
}

static void test_load_file(void **state)
{
    (void)state;
    char path[64];
    temp_path(path, sizeof path);
    write_text(path, "solver:\n  dt: 0.5\n  bad: [\n");
    fsi_params *p = NULL;
    char prefix[128];
    snprintf(prefix, sizeof prefix, "%s:4:1: ", path);
    ERR(fsi_params_load(path, &p), FSI_ERR_CONFIG, prefix, NULL);
    assert_null(p);
    write_text(path, "solver:\n  dt: 0.5\n");
    OK(fsi_params_load(path, &p));
    double dt;
    OK(fsi_params_real(p, fsi_pnode_child(fsi_params_root(p), "solver"), "dt", &dt));
    assert_true(dt == 0.5);
    snprintf(prefix, sizeof prefix, "%s:2:3: missing required key 'solver.x'", path);
    ERR(fsi_params_real(p, fsi_pnode_child(fsi_params_root(p), "solver"), "x", &dt), FSI_ERR_CONFIG,
        prefix, NULL);
    fsi_params_destroy(&p);
    write_text(path, "");
    ERR(fsi_params_load(path, &p), FSI_ERR_CONFIG, NULL, "the deck is empty");
    unlink(path);
    ERR(fsi_params_load("/nonexistent-dir/deck.yml", &p), FSI_ERR_IO,
        "/nonexistent-dir/deck.yml: cannot open deck", NULL);
    assert_null(p);
    ERR(fsi_params_load("/tmp", &p), FSI_ERR_IO, "/tmp: cannot read deck", NULL);
    ERR(fsi_params_load(NULL, &p), FSI_ERR_ARG, NULL, NULL);
}

static void test_bad_arguments(void **state)
{
    (void)state;
    fsi_params *p = load("a: 1\n");
    const fsi_pnode *r = fsi_params_root(p), *n;
    double v;
    int i;
    bool b;
    const char *s;
    const double d3[3] = {0};
    ERR(fsi_params_real(NULL, r, "a", &v), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_real(p, NULL, "a", &v), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_real(p, r, NULL, &v), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_real(p, r, "a", NULL), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_real_opt(p, NULL, "a", 1, &v), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_int(p, r, "a", NULL), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_int_opt(NULL, r, "a", 1, &i), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_bool(p, r, "a", NULL), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_bool_opt(p, r, NULL, true, &b), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_string(p, r, "a", NULL), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_string_opt(p, NULL, "a", "x", &s), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_enum(p, r, "a", schemes, 0, &i), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_enum(p, r, "a", NULL, 3, &i), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_enum_opt(p, r, "a", schemes, 3, 3, &i), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_vec(p, r, "a", 0, &v), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_vec_opt(p, r, "a", 3, NULL, &v), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_vec_opt(p, r, "zz", 3, d3, NULL), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_realseq(p, r, "a", 3, &v, NULL), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_realseq_opt(p, r, "a", 1, 2, d3, &v, &i), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_map(p, r, "a", NULL), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_map_opt(NULL, r, "a", &n), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_seq(p, NULL, "a", &n), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_seq_opt(p, r, "a", NULL), FSI_ERR_ARG, NULL, NULL);
    ERR(fsi_params_check_unused(NULL), FSI_ERR_ARG, NULL, NULL);
    assert_null(fsi_params_root(NULL));
    assert_null(fsi_params_file(NULL));
    fsi_params_destroy(&p);
}

static void test_no_leak(void **state)
{
    (void)state;
    /* every test above destroyed its decks: the "params" label is back to zero */
    const size_t before = fsi_mem_current();
    fsi_params *p = load("a: {b: [1, {c: 2}]}\n");
    OK(fsi_params_set(p, "a.b.1.c=[3, 4]"));
    OK(fsi_params_set(p, "x.y.z=1"));
    assert_true(fsi_mem_current() > before);
    fsi_params_destroy(&p);
    assert_int_equal(fsi_mem_current(), before);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_getters),
        cmocka_unit_test(test_number_forms),
        cmocka_unit_test(test_wrong_types),
        cmocka_unit_test(test_nonfinite),
        cmocka_unit_test(test_missing_required),
        cmocka_unit_test(test_enum_vec_realseq_errors),
        cmocka_unit_test(test_bodies_paths),
        cmocka_unit_test(test_navigation),
        cmocka_unit_test(test_unknown_keys),
        cmocka_unit_test(test_misspelt_required),
        cmocka_unit_test(test_set),
        cmocka_unit_test(test_defaults_write_reload),
        cmocka_unit_test(test_malformed),
        cmocka_unit_test(test_load_file),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_no_leak),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
