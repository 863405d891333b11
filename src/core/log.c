/* SPDX-License-Identifier: MIT
 * core/log.c - log sink: stderr for warnings and errors, stdout for info. */
#include "core/log.h"

#include <stdarg.h>
#include <stdio.h>

int fsi_log_threshold = FSI_LOG_INFO;
static int log_rank;

int fsi_log_set_level(int level)
{
    int old = fsi_log_threshold;
    fsi_log_threshold = level;
    return old;
}

void fsi_log_set_rank(int rank)
{
    log_rank = rank;
}

void fsi_log_write(int level, int all_ranks, const char *fmt, ...)
{
    static const char *tag[] = {"error", "warning", "info", "debug"};
    if (!all_ranks && log_rank != 0 && level > FSI_LOG_WARN) {
        return;
    }
    FILE *f = level <= FSI_LOG_WARN ? stderr : stdout;
    if (level <= FSI_LOG_WARN) {
        fprintf(f, "sphfsi: %s: ", tag[level]);
    }
    va_list ap;
    va_start(ap, fmt);
    vfprintf(f, fmt, ap);
    va_end(ap);
    fputc('\n', f);
}
