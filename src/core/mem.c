/* SPDX-License-Identifier: MIT
 * core/mem.c - labelled allocator. Each block carries a small header with its size and label
 * slot so that frees are accounted without a lookup. */
#include "core/mem.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_LABELS 128

struct label_stat {
    char label[32]; /* a copy: callers' label strings may not outlive their blocks */
    size_t current, peak;
};

struct header {
    size_t size;
    int slot;
    int pad;
    double align_; /* keeps the payload 16-byte aligned */
};

static struct label_stat labels[MAX_LABELS];
static int n_labels;
static size_t total_current, total_peak;

static int slot_of(const char *label)
{
    for (int s = 0; s < n_labels; s++) {
        if (strncmp(labels[s].label, label, sizeof labels[s].label - 1) == 0) {
            return s;
        }
    }
    if (n_labels < MAX_LABELS) {
        snprintf(labels[n_labels].label, sizeof labels[n_labels].label, "%s", label);
        return n_labels++;
    }
    return MAX_LABELS - 1;
}

static void account(int slot, size_t add, size_t sub)
{
    labels[slot].current += add;
    labels[slot].current -= sub;
    if (labels[slot].current > labels[slot].peak) {
        labels[slot].peak = labels[slot].current;
    }
    total_current += add;
    total_current -= sub;
    if (total_current > total_peak) {
        total_peak = total_current;
    }
}

void *fsi_malloc(const char *label, size_t n, size_t size)
{
    if (size != 0 && n > (SIZE_MAX - sizeof(struct header)) / size) {
        return NULL;
    }
    size_t bytes = n * size;
    struct header *h = calloc(1, sizeof(*h) + bytes);
    if (!h) {
        return NULL;
    }
    h->size = bytes;
    h->slot = slot_of(label ? label : "unlabelled");
    account(h->slot, bytes, 0);
    return h + 1;
}

void *fsi_realloc(const char *label, void *p, size_t n, size_t size)
{
    if (!p) {
        return fsi_malloc(label, n, size);
    }
    if (size != 0 && n > (SIZE_MAX - sizeof(struct header)) / size) {
        return NULL;
    }
    struct header *old = (struct header *)p - 1;
    size_t old_bytes = old->size;
    int slot = old->slot;
    size_t bytes = n * size;
    struct header *h = realloc(old, sizeof(*h) + bytes);
    if (!h) {
        return NULL;
    }
    if (bytes > old_bytes) {
        memset((char *)(h + 1) + old_bytes, 0, bytes - old_bytes);
    }
    h->size = bytes;
    account(slot, bytes, old_bytes);
    return h + 1;
}

void fsi_free(void *p)
{
    if (!p) {
        return;
    }
    struct header *h = (struct header *)p - 1;
    account(h->slot, 0, h->size);
    free(h);
}

size_t fsi_mem_current(void)
{
    return total_current;
}

size_t fsi_mem_peak(void)
{
    return total_peak;
}

void fsi_mem_report(void *fp)
{
    FILE *f = fp;
    fprintf(f, "memory: label, current [MiB], peak [MiB]\n");
    for (int s = 0; s < n_labels; s++) {
        fprintf(f, "  %-24s %10.3f %10.3f\n", labels[s].label, labels[s].current / 1048576.0,
                labels[s].peak / 1048576.0);
    }
    fprintf(f, "  %-24s %10.3f %10.3f\n", "total", total_current / 1048576.0,
            total_peak / 1048576.0);
}
