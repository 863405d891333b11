/* SPDX-License-Identifier: MIT
 * core/mem.h - labelled allocation; labels feed the memory report. */
#ifndef FSI_MEM_H
#define FSI_MEM_H
#include <stddef.h>

/** Allocate n*size zeroed bytes under @p label; NULL on failure or overflow. */
void *fsi_malloc(const char *label, size_t n, size_t size);
/** Resize a block from fsi_malloc, zeroing any new tail; NULL on failure (old block kept). */
void *fsi_realloc(const char *label, void *p, size_t n, size_t size);
/** Free a block from fsi_malloc (NULL-safe). */
void fsi_free(void *p);
/** Bytes currently allocated, in total. */
size_t fsi_mem_current(void);
/** Highest total reached. */
size_t fsi_mem_peak(void);
/** Print the per-label table (current, peak) to @p f. */
void fsi_mem_report(void *f);

#endif /* FSI_MEM_H */
