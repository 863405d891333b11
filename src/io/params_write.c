/* SPDX-License-Identifier: MIT
 * io/params_write.c - writing the resolved deck (fsi_params_write) with the libyaml
 * emitter; it re-loads to the same tree. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <yaml.h>

#include "io/params_impl.h"

/* --- writing ------------------------------------------------------------------------------- */

static int emit_node(yaml_emitter_t *em, const fsi_pnode *n)
{
    yaml_event_t ev;
    if (n->kind == PN_SCALAR) {
        const char *s = n->value ? n->value : "";
        return yaml_scalar_event_initialize(&ev, NULL, NULL, (yaml_char_t *)s, (int)strlen(s), 1, 1,
                                            n->plain ? YAML_ANY_SCALAR_STYLE
                                                     : YAML_DOUBLE_QUOTED_SCALAR_STYLE) &&
               yaml_emitter_emit(em, &ev);
    }
    if (n->kind == PN_SEQ) {
        int flow = 1; /* [1, 2, 3] for lists of scalars, block otherwise */
        for (int i = 0; i < n->n; i++) {
            flow = flow && n->child[i]->kind == PN_SCALAR;
        }
        if (!yaml_sequence_start_event_initialize(
                &ev, NULL, NULL, 1, flow ? YAML_FLOW_SEQUENCE_STYLE : YAML_BLOCK_SEQUENCE_STYLE) ||
            !yaml_emitter_emit(em, &ev)) {
            return 0;
        }
        for (int i = 0; i < n->n; i++) {
            if (!emit_node(em, n->child[i])) {
                return 0;
            }
        }
        return yaml_sequence_end_event_initialize(&ev) && yaml_emitter_emit(em, &ev);
    }
    if (!yaml_mapping_start_event_initialize(&ev, NULL, NULL, 1, YAML_BLOCK_MAPPING_STYLE) ||
        !yaml_emitter_emit(em, &ev)) {
        return 0;
    }
    for (int i = 0; i < n->n; i++) {
        const fsi_pnode *c = n->child[i];
        if (!yaml_scalar_event_initialize(&ev, NULL, NULL, (yaml_char_t *)c->key,
                                          (int)strlen(c->key), 1, 1, YAML_ANY_SCALAR_STYLE) ||
            !yaml_emitter_emit(em, &ev) || !emit_node(em, c)) {
            return 0;
        }
    }
    return yaml_mapping_end_event_initialize(&ev) && yaml_emitter_emit(em, &ev);
}

static int emit_all(yaml_emitter_t *em, const fsi_pnode *root)
{
    yaml_event_t ev;
    return yaml_stream_start_event_initialize(&ev, YAML_UTF8_ENCODING) &&
           yaml_emitter_emit(em, &ev) &&
           yaml_document_start_event_initialize(&ev, NULL, NULL, NULL, 1) &&
           yaml_emitter_emit(em, &ev) && emit_node(em, root) &&
           yaml_document_end_event_initialize(&ev, 1) && yaml_emitter_emit(em, &ev) &&
           yaml_stream_end_event_initialize(&ev) && yaml_emitter_emit(em, &ev);
}

fsi_err fsi_params_write(const fsi_params *p, const char *path)
{
    FSI_CHECK(p && path, FSI_ERR_ARG, "fsi_params_write: NULL argument");
    FILE *f = fopen(path, "w");
    FSI_CHECK(f, FSI_ERR_IO, "cannot open '%s' for writing: %s", path, strerror(errno));
    yaml_emitter_t em;
    if (!yaml_emitter_initialize(&em)) {
        fclose(f);
        FSI_CHECK(0, FSI_ERR_MEM, "cannot initialise the YAML emitter");
    }
    if (!strpbrk(p->file, "\r\n")) {
        fprintf(f, "# resolved deck: %s with --set overrides and defaults applied\n", p->file);
    }
    yaml_emitter_set_output_file(&em, f);
    yaml_emitter_set_unicode(&em, 1);
    yaml_emitter_set_indent(&em, 2);
    yaml_emitter_set_width(&em, -1);
    const int ok = emit_all(&em, p->root);
    const char *problem = em.problem;
    yaml_emitter_delete(&em);
    const int bad = ferror(f);
    const int closed = fclose(f) == 0;
    FSI_CHECK(ok, FSI_ERR_IO, "cannot write '%s': %s", path,
              problem ? problem : "YAML emitter failure");
    FSI_CHECK(!bad && closed, FSI_ERR_IO, "cannot write '%s': %s", path, strerror(errno));
    return FSI_OK;
}
