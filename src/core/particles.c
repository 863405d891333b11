/* SPDX-License-Identifier: MIT
 * core/particles.c - particle set and its field registry. */
#include "core/particles.h"

#include <string.h>

#include "core/mem.h"

static size_t type_size(int type)
{
    switch (type) {
    case FSI_T_INT:
        return sizeof(int32_t);
    case FSI_T_GID:
        return sizeof(fsi_gid);
    default:
        return sizeof(fsi_real);
    }
}

fsi_err fsi_particles_create(int dim, fsi_idx capacity, struct fsi_particles **out)
{
    FSI_CHECK(out, FSI_ERR_ARG, "output pointer is NULL");
    FSI_CHECK(dim == 2 || dim == 3, FSI_ERR_ARG, "dimension must be 2 or 3, got %d", dim);
    FSI_CHECK(capacity >= 0, FSI_ERR_ARG, "negative capacity %d", (int)capacity);
    struct fsi_particles *ps = fsi_malloc("particles", 1, sizeof(*ps));
    FSI_CHECK(ps, FSI_ERR_MEM, "cannot allocate a particle set");
    ps->dim = dim;
    ps->capacity = capacity;
    fsi_err e;
    FSI_CALL_GOTO(fsi_particles_register(ps, "gid", FSI_T_GID, 1, "1",
                                         FSI_F_HALO | FSI_F_OUTPUT | FSI_F_RESTART, &ps->f_gid),
                  e, fail);
    FSI_CALL_GOTO(fsi_particles_register(ps, "position", FSI_T_REAL, dim, "m",
                                         FSI_F_HALO | FSI_F_OUTPUT | FSI_F_RESTART, &ps->f_x),
                  e, fail);
    FSI_CALL_GOTO(fsi_particles_register(ps, "velocity", FSI_T_REAL, dim, "m/s",
                                         FSI_F_HALO | FSI_F_OUTPUT | FSI_F_RESTART, &ps->f_v),
                  e, fail);
    FSI_CALL_GOTO(fsi_particles_register(ps, "mass", FSI_T_REAL, 1, "kg",
                                         FSI_F_HALO | FSI_F_RESTART, &ps->f_m),
                  e, fail);
    *out = ps;
    return FSI_OK;
fail:
    fsi_particles_destroy(&ps);
    return e;
}

void fsi_particles_destroy(struct fsi_particles **ps)
{
    if (!ps || !*ps) {
        return;
    }
    for (int f = 0; f < (*ps)->n_fields; f++) {
        fsi_free((*ps)->fields[f].data);
    }
    fsi_free(*ps);
    *ps = NULL;
}

fsi_err fsi_particles_register(struct fsi_particles *ps, const char *name, int type, int ncomp,
                               const char *unit, int flags, int *id)
{
    FSI_CHECK(ps && name, FSI_ERR_ARG, "NULL argument");
    FSI_CHECK(ps->n_fields < FSI_MAX_FIELDS, FSI_ERR_ARG, "too many fields (max %d)",
              FSI_MAX_FIELDS);
    FSI_CHECK(strlen(name) > 0 && strlen(name) < FSI_FIELD_NAME, FSI_ERR_ARG,
              "bad field name length '%s'", name);
    FSI_CHECK(ncomp >= 1 && ncomp <= 9, FSI_ERR_ARG, "field '%s': ncomp %d out of [1, 9]", name,
              ncomp);
    FSI_CHECK(type == FSI_T_REAL || type == FSI_T_INT || type == FSI_T_GID, FSI_ERR_ARG,
              "field '%s': unknown type %d", name, type);
    FSI_CHECK(fsi_particles_find(ps, name) < 0, FSI_ERR_ARG, "field '%s' registered twice", name);
    struct fsi_field *f = &ps->fields[ps->n_fields];
    memset(f, 0, sizeof(*f));
    snprintf(f->name, sizeof f->name, "%s", name);
    f->type = type;
    f->ncomp = ncomp;
    f->flags = flags;
    f->unit = unit ? unit : "1";
    if (ps->capacity > 0) {
        f->data = fsi_malloc(name, (size_t)ps->capacity * (size_t)ncomp, type_size(type));
        FSI_CHECK(f->data, FSI_ERR_MEM, "cannot allocate field '%s'", name);
    }
    if (id) {
        *id = ps->n_fields;
    }
    ps->n_fields++;
    return FSI_OK;
}

int fsi_particles_find(const struct fsi_particles *ps, const char *name)
{
    for (int f = 0; f < ps->n_fields; f++) {
        if (strcmp(ps->fields[f].name, name) == 0) {
            return f;
        }
    }
    return -1;
}

fsi_err fsi_particles_reserve(struct fsi_particles *ps, fsi_idx capacity)
{
    FSI_CHECK(ps, FSI_ERR_ARG, "NULL particle set");
    FSI_CHECK(capacity >= 0, FSI_ERR_ARG, "negative capacity");
    if (capacity <= ps->capacity) {
        return FSI_OK;
    }
    for (int k = 0; k < ps->n_fields; k++) {
        struct fsi_field *f = &ps->fields[k];
        void *p =
            fsi_realloc(f->name, f->data, (size_t)capacity * (size_t)f->ncomp, type_size(f->type));
        FSI_CHECK(p, FSI_ERR_MEM, "cannot grow field '%s' to %d particles", f->name, (int)capacity);
        f->data = p;
    }
    ps->capacity = capacity;
    return FSI_OK;
}

fsi_err fsi_particles_add(struct fsi_particles *ps, fsi_idx n, fsi_idx *first)
{
    FSI_CHECK(ps && n >= 0, FSI_ERR_ARG, "bad arguments");
    fsi_idx start = ps->n_owned;
    ps->n_ghost = 0;
    if (start + n > ps->capacity) {
        fsi_idx cap = ps->capacity > 0 ? ps->capacity : 64;
        while (cap < start + n) {
            cap *= 2;
        }
        FSI_CALL(fsi_particles_reserve(ps, cap));
    }
    for (int k = 0; k < ps->n_fields && n > 0; k++) {
        struct fsi_field *f = &ps->fields[k];
        size_t sz = type_size(f->type) * (size_t)f->ncomp;
        memset((char *)f->data + sz * (size_t)start, 0, sz * (size_t)n);
    }
    ps->n_owned = start + n;
    if (first) {
        *first = start;
    }
    return FSI_OK;
}

fsi_err fsi_particles_permute(struct fsi_particles *ps, const fsi_idx *perm)
{
    FSI_CHECK(ps && perm, FSI_ERR_ARG, "NULL argument");
    return fsi_particles_select(ps, perm, ps->n_owned, 0);
}

fsi_err fsi_particles_select(struct fsi_particles *ps, const fsi_idx *keep, fsi_idx n_owned,
                             fsi_idx n_ghost)
{
    FSI_CHECK(ps && (keep || n_owned + n_ghost == 0) && n_owned >= 0 && n_ghost >= 0,
              FSI_ERR_ARG, "bad arguments");
    const fsi_idx n = n_owned + n_ghost, have = ps->n_owned + ps->n_ghost;
    for (fsi_idx i = 0; i < n; i++) {
        FSI_CHECK(keep[i] >= 0 && keep[i] < have, FSI_ERR_ARG, "keep[%d] = %d outside [0, %d)",
                  (int)i, (int)keep[i], (int)have);
    }
    size_t max_sz = 0;
    for (int k = 0; k < ps->n_fields; k++) {
        size_t sz = type_size(ps->fields[k].type) * (size_t)ps->fields[k].ncomp;
        max_sz = sz > max_sz ? sz : max_sz;
    }
    char *tmp = fsi_malloc("select", (size_t)n + 1, max_sz);
    FSI_CHECK(tmp, FSI_ERR_MEM, "cannot allocate the selection buffer");
    if (n > ps->capacity) {
        fsi_err e = fsi_particles_reserve(ps, n);
        if (e != FSI_OK) {
            fsi_free(tmp);
            return e;
        }
    }
    for (int k = 0; k < ps->n_fields; k++) {
        struct fsi_field *f = &ps->fields[k];
        size_t sz = type_size(f->type) * (size_t)f->ncomp;
        const char *src = f->data;
        for (fsi_idx i = 0; i < n; i++) {
            memcpy(tmp + sz * (size_t)i, src + sz * (size_t)keep[i], sz);
        }
        memcpy(f->data, tmp, sz * (size_t)n);
    }
    fsi_free(tmp);
    ps->n_owned = n_owned;
    ps->n_ghost = n_ghost;
    return FSI_OK;
}

size_t fsi_field_bytes(const struct fsi_field *f)
{
    return type_size(f->type) * (size_t)f->ncomp;
}

size_t fsi_particles_bytes(const struct fsi_particles *ps)
{
    size_t b = 0;
    for (int k = 0; k < ps->n_fields; k++) {
        b += type_size(ps->fields[k].type) * (size_t)ps->fields[k].ncomp * (size_t)ps->capacity;
    }
    return b;
}
