/* SPDX-License-Identifier: MIT
 * core/state.h - a module's private state beyond its particle fields, listed for checkpoints.
 *
 * A restart is exact only if everything a step reads is restored: the registered fields of every
 * particle set (io/checkpoint.h writes them all) and the arrays and counters a model keeps for
 * itself (TLSPH broken bonds, stress-point history, a fluid's re-sort counter, the coupling's
 * held force, ...). Each model lists the latter here as named arrays it owns; the checkpoint
 * writes them and, on restart, reads them back into the same memory, checking that the deck built
 * arrays of the same length. Items point into the model: list them again after anything that
 * reallocates. */
#ifndef FSI_STATE_H
#define FSI_STATE_H
#include <stddef.h>

#include "core/err.h"
#include "core/types.h"

#define FSI_STATE_NAME 64

/* Element types: the three particle-field types plus bytes (flags). */
enum fsi_state_type { FSI_S_REAL = 0, FSI_S_I32 = 1, FSI_S_I64 = 2, FSI_S_U8 = 3 };

struct fsi_state_item {
    char name[FSI_STATE_NAME]; /* "<model>/<array>", unique within the list */
    int type;                  /* enum fsi_state_type */
    void *data;                /* count values, owned by the model */
    size_t count;
};

struct fsi_state {
    int n, cap;
    struct fsi_state_item *items;
};

/** Append an item named "<prefix>/<name>" (@p count may be 0; @p data may then be NULL). */
fsi_err fsi_state_add(struct fsi_state *s, const char *prefix, const char *name, int type,
                      void *data, size_t count);
/** Bytes of one element of @p type. */
size_t fsi_state_type_size(int type);
/** Free the list (not the arrays it points to); NULL-safe. */
void fsi_state_free(struct fsi_state *s);

#endif /* FSI_STATE_H */
