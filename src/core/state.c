/* SPDX-License-Identifier: MIT
 * core/state.c - lists of model state for checkpoints. */
#include "core/state.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "core/mem.h"

size_t fsi_state_type_size(int type)
{
    switch (type) {
    case FSI_S_REAL:
        return sizeof(fsi_real);
    case FSI_S_I32:
        return sizeof(int32_t);
    case FSI_S_I64:
        return sizeof(int64_t);
    default:
        return 1;
    }
}

fsi_err fsi_state_add(struct fsi_state *s, const char *prefix, const char *name, int type,
                      void *data, size_t count)
{
    FSI_CHECK(s && prefix && name, FSI_ERR_ARG, "NULL argument");
    FSI_CHECK(type >= FSI_S_REAL && type <= FSI_S_U8, FSI_ERR_ARG, "state '%s/%s': type %d",
              prefix, name, type);
    FSI_CHECK(count == 0 || data, FSI_ERR_ARG, "state '%s/%s': %zu values and no data", prefix,
              name, count);
    char full[FSI_STATE_NAME];
    const int k = snprintf(full, sizeof full, "%s/%s", prefix, name);
    FSI_CHECK(k > 0 && k < (int)sizeof full, FSI_ERR_ARG, "state name '%s/%s' too long", prefix,
              name);
    for (int q = 0; q < s->n; q++) {
        FSI_CHECK(strcmp(s->items[q].name, full) != 0, FSI_ERR_ARG, "state '%s' listed twice",
                  full);
    }
    if (s->n == s->cap) {
        const int cap = s->cap ? 2 * s->cap : 32;
        void *p = fsi_realloc("state list", s->items, (size_t)cap, sizeof(*s->items));
        FSI_CHECK(p, FSI_ERR_MEM, "cannot grow the state list to %d items", cap);
        s->items = p;
        s->cap = cap;
    }
    struct fsi_state_item *it = &s->items[s->n++];
    memcpy(it->name, full, (size_t)k + 1);
    it->type = type;
    it->data = data;
    it->count = count;
    return FSI_OK;
}

void fsi_state_free(struct fsi_state *s)
{
    if (!s) {
        return;
    }
    fsi_free(s->items);
    memset(s, 0, sizeof(*s));
}
