/* SPDX-License-Identifier: MIT
 * core/timer.c - accumulating wall-clock timers. */
#define _POSIX_C_SOURCE 200809L
#include "core/timer.h"

#include <time.h>

static double acc[FSI_TIMER_COUNT], t0[FSI_TIMER_COUNT];

double fsi_wtime(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void fsi_timer_start(int id)
{
    t0[id] = fsi_wtime();
}

void fsi_timer_stop(int id)
{
    acc[id] += fsi_wtime() - t0[id];
}

double fsi_timer_get(int id)
{
    return acc[id];
}

const char *fsi_timer_name(int id)
{
    static const char *names[] = {
#define FSI_TIMER_NAME(id, name) name,
        FSI_TIMER_LIST(FSI_TIMER_NAME)
#undef FSI_TIMER_NAME
    };
    return id >= 0 && id < FSI_TIMER_COUNT ? names[id] : "?";
}

void fsi_timer_reset(void)
{
    for (int k = 0; k < FSI_TIMER_COUNT; k++) {
        acc[k] = 0;
    }
}
