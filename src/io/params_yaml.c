/* SPDX-License-Identifier: MIT
 * io/params_yaml.c - parsing a deck or a --set value with the libyaml event parser into
 * the tree: locations, syntax errors worded for the user, duplicate keys, aliases, nesting. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <string.h>
#include <yaml.h>

#include "core/mem.h"
#include "io/params_impl.h"

/* --- parsing ------------------------------------------------------------------------------- */

static void mark_loc(const struct prm_builder *b, yaml_mark_t m, int *line, int *col)
{
    if (b->assign) {
        *line = b->line0;
        *col = (int)m.column + 1 + b->col0;
    } else {
        *line = (int)m.line + 1;
        *col = (int)m.column + 1;
    }
}

static fsi_err berr_(int sline, const char *func, const struct prm_builder *b, yaml_mark_t m,
                     const char *fmt, ...) __attribute__((format(printf, 5, 6)));
static fsi_err berr_(int sline, const char *func, const struct prm_builder *b, yaml_mark_t m,
                     const char *fmt, ...)
{
    char prefix[PARAMS_MSG / 2];
    int line, col;
    mark_loc(b, m, &line, &col);
    if (b->assign) {
        snprintf(prefix, sizeof prefix, "--set %s: column %d: ", b->assign, col);
    } else {
        snprintf(prefix, sizeof prefix, "%s:%d:%d: ", b->file, line, col);
    }
    va_list ap;
    va_start(ap, fmt);
    const fsi_err e = prm_report(__FILE__, sline, func, prefix, fmt, ap);
    va_end(ap);
    return e;
}

#define BERR(b, mark, ...) berr_(__LINE__, __func__, (b), (mark), __VA_ARGS__)

static fsi_err syntax_error(const struct prm_builder *b)
{
    const yaml_parser_t *y = &b->y;
    FSI_CHECK(y->error != YAML_MEMORY_ERROR, FSI_ERR_MEM, "%s: out of memory parsing YAML",
              b->assign ? b->assign : b->file);
    yaml_mark_t m = y->problem_mark;
    char extra[PARAMS_PATH] = "";
    if (y->error == YAML_READER_ERROR) {
        /* reader errors carry a byte offset, not a mark */
        memset(&m, 0, sizeof m);
        for (size_t i = 0; i < y->problem_offset && i < b->len; i++) {
            if (b->text[i] == '\n') {
                m.line++;
                m.column = 0;
            } else {
                m.column++;
            }
        }
        if (y->problem_value != -1) {
            snprintf(extra, sizeof extra, " (byte 0x%02x)", (unsigned)y->problem_value & 0xffu);
        }
    } else if (y->error == YAML_SCANNER_ERROR && m.index < b->len && b->text[m.index] == '\t') {
        snprintf(extra, sizeof extra, " (a tab; YAML indents with spaces only)");
    } else if (y->context) {
        int cl, cc;
        mark_loc(b, y->context_mark, &cl, &cc);
        if (b->assign) {
            snprintf(extra, sizeof extra, " (%s at column %d)", y->context, cc);
        } else {
            snprintf(extra, sizeof extra, " (%s at line %d, column %d)", y->context, cl, cc);
        }
    }
    return BERR(b, m, "%s%s", y->problem ? y->problem : "invalid YAML", extra);
}

static fsi_err next_event(struct prm_builder *b, yaml_event_t *ev)
{
    if (!yaml_parser_parse(&b->y, ev)) {
        return syntax_error(b);
    }
    return FSI_OK;
}

/* Fill @p n from the node whose first event is *ev (consumed; *ev is reused as scratch). */
static fsi_err build(struct prm_builder *b, yaml_event_t *ev, fsi_pnode *n, int depth)
{
    fsi_err e = FSI_OK;
    const yaml_mark_t start = ev->start_mark;
    mark_loc(b, start, &n->line, &n->col);
    n->file = b->file;
    if (ev->type == YAML_ALIAS_EVENT) {
        e = BERR(b, start, "YAML alias '*%s' is not supported; write the value out",
                 (const char *)ev->data.alias.anchor);
        yaml_event_delete(ev);
        return e;
    }
    if (ev->type == YAML_SCALAR_EVENT) {
        const char *s = (const char *)ev->data.scalar.value;
        const size_t len = ev->data.scalar.length;
        if (memchr(s, '\0', len)) {
            yaml_event_delete(ev);
            return BERR(b, start, "value contains a NUL character");
        }
        n->kind = PN_SCALAR;
        n->plain = ev->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
        n->value = prm_dup_n(s, len);
        yaml_event_delete(ev);
        FSI_CHECK(n->value, FSI_ERR_MEM, "cannot allocate deck value");
        return FSI_OK;
    }
    const int is_map = ev->type == YAML_MAPPING_START_EVENT;
    if (!is_map && ev->type != YAML_SEQUENCE_START_EVENT) {
        yaml_event_delete(ev);
        return BERR(b, start, "unexpected YAML event");
    }
    if (depth == 0) {
        b->block_root = is_map ? ev->data.mapping_start.style == YAML_BLOCK_MAPPING_STYLE
                               : ev->data.sequence_start.style == YAML_BLOCK_SEQUENCE_STYLE;
    }
    yaml_event_delete(ev);
    n->kind = is_map ? PN_MAP : PN_SEQ;
    if (depth >= PARAMS_MAX_DEPTH) {
        return BERR(b, start, "nesting deeper than %d levels", PARAMS_MAX_DEPTH);
    }
    for (;;) {
        FSI_CALL(next_event(b, ev));
        if (ev->type == YAML_SEQUENCE_END_EVENT || ev->type == YAML_MAPPING_END_EVENT) {
            yaml_event_delete(ev);
            return FSI_OK;
        }
        int line, col;
        mark_loc(b, ev->start_mark, &line, &col);
        if (!is_map) {
            fsi_pnode *c = prm_node_add(n, NULL, b->file, line, col);
            if (!c) {
                yaml_event_delete(ev);
                FSI_CHECK(0, FSI_ERR_MEM, "cannot allocate deck node");
            }
            FSI_CALL(build(b, ev, c, depth + 1));
            continue;
        }
        const yaml_mark_t km = ev->start_mark;
        if (ev->type != YAML_SCALAR_EVENT) {
            e = ev->type == YAML_ALIAS_EVENT
                    ? BERR(b, km, "YAML alias '*%s' is not supported; write the value out",
                           (const char *)ev->data.alias.anchor)
                    : BERR(b, km, "a mapping key must be a scalar");
            yaml_event_delete(ev);
            return e;
        }
        const char *key = (const char *)ev->data.scalar.value;
        const fsi_pnode *dup = prm_find_key(n, key);
        if (dup || memchr(key, '\0', ev->data.scalar.length)) {
            char path[PARAMS_PATH];
            prm_keypath(path, sizeof path, n, key);
            e = dup ? BERR(b, km, "duplicate key '%s' (first at line %d, column %d)", path,
                           dup->kline, dup->kcol)
                    : BERR(b, km, "key contains a NUL character");
            yaml_event_delete(ev);
            return e;
        }
        fsi_pnode *c = prm_node_add(n, key, b->file, line, col);
        yaml_event_delete(ev);
        FSI_CHECK(c, FSI_ERR_MEM, "cannot allocate deck node");
        FSI_CALL(next_event(b, ev));
        FSI_CALL(build(b, ev, c, depth + 1));
    }
}

/* Parse the whole input into @p root; *empty = 1 if the stream holds no document. */
static fsi_err parse_stream(struct prm_builder *b, fsi_pnode *root, int *empty)
{
    yaml_event_t ev;
    *empty = 0;
    FSI_CALL(next_event(b, &ev)); /* stream start */
    yaml_event_delete(&ev);
    FSI_CALL(next_event(b, &ev)); /* document start or stream end */
    if (ev.type == YAML_STREAM_END_EVENT) {
        yaml_event_delete(&ev);
        *empty = 1;
        return FSI_OK;
    }
    yaml_event_delete(&ev);
    FSI_CALL(next_event(b, &ev));
    FSI_CALL(build(b, &ev, root, 0));
    FSI_CALL(next_event(b, &ev)); /* document end */
    yaml_event_delete(&ev);
    FSI_CALL(next_event(b, &ev));
    if (ev.type != YAML_STREAM_END_EVENT) {
        const yaml_mark_t m = ev.start_mark;
        yaml_event_delete(&ev);
        return BERR(b, m, "a second YAML document; %s holds exactly one",
                    b->assign ? "a value" : "the deck");
    }
    yaml_event_delete(&ev);
    return FSI_OK;
}

fsi_err prm_parse_into(struct prm_builder *b, fsi_pnode *root, int *empty)
{
    FSI_CHECK(yaml_parser_initialize(&b->y), FSI_ERR_MEM, "cannot initialise the YAML parser");
    yaml_parser_set_input_string(&b->y, (const unsigned char *)b->text, b->len);
    const fsi_err e = parse_stream(b, root, empty);
    yaml_parser_delete(&b->y);
    FSI_CALL(e);
    return FSI_OK;
}

static fsi_err load_mem(const char *name, const char *text, size_t len, fsi_params **out)
{
    fsi_params *p = fsi_malloc("params", 1, sizeof(*p));
    FSI_CHECK(p, FSI_ERR_MEM, "cannot allocate deck");
    p->file = prm_dup(name);
    p->root = p->file ? prm_node_add(NULL, NULL, p->file, 1, 1) : NULL;
    if (!p->root) {
        fsi_params_destroy(&p);
        FSI_CHECK(0, FSI_ERR_MEM, "cannot allocate deck");
    }
    struct prm_builder b = {.file = p->file, .text = text, .len = len};
    int empty = 0;
    fsi_err e = prm_parse_into(&b, p->root, &empty);
    char d[PARAMS_DESC];
    if (e == FSI_OK && empty) {
        e = PERR(p->file, 1, 1, "the deck is empty; expected a mapping of keys");
    } else if (e == FSI_OK && p->root->kind != PN_MAP) {
        e = NERR(p->root, "the top level of the deck must be a mapping of keys, got %s",
                 prm_describe(p->root, d, sizeof d));
    }
    if (e != FSI_OK) {
        fsi_params_destroy(&p);
        FSI_CALL(e);
    }
    *out = p;
    return FSI_OK;
}

fsi_err fsi_params_load_string(const char *name, const char *text, fsi_params **out)
{
    FSI_CHECK(name && text && out, FSI_ERR_ARG, "fsi_params_load_string: NULL argument");
    *out = NULL;
    FSI_CALL(load_mem(name, text, strlen(text), out));
    return FSI_OK;
}

fsi_err fsi_params_load(const char *path, fsi_params **out)
{
    FSI_CHECK(path && out, FSI_ERR_ARG, "fsi_params_load: NULL argument");
    *out = NULL;
    FILE *f = fopen(path, "rb");
    FSI_CHECK(f, FSI_ERR_IO, "%s: cannot open deck: %s", path, strerror(errno));
    char *buf = NULL;
    int cap = 0;
    size_t len = 0;
    for (;;) {
        char *nb = prm_grow(buf, &cap, (int)len + 4097, 1);
        if (!nb || cap > INT_MAX / 4) {
            fsi_free(nb ? nb : buf);
            fclose(f);
            FSI_CHECK(0, FSI_ERR_MEM, "%s: cannot allocate the deck text", path);
        }
        buf = nb;
        const size_t got = fread(buf + len, 1, (size_t)cap - len - 1, f);
        len += got;
        if (got == 0) {
            break;
        }
    }
    const int bad = ferror(f);
    const int saved = errno;
    fclose(f);
    if (bad) {
        fsi_free(buf);
        FSI_CHECK(0, FSI_ERR_IO, "%s: cannot read deck: %s", path, strerror(saved));
    }
    const fsi_err e = load_mem(path, buf, len, out);
    fsi_free(buf);
    FSI_CALL(e);
    return FSI_OK;
}
