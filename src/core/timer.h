/* SPDX-License-Identifier: MIT
 * core/timer.h - wall-clock timers for the time split report. */
#ifndef FSI_TIMER_H
#define FSI_TIMER_H

#define FSI_TIMER_LIST(X)                                                                          \
    X(FSI_TIMER_SETUP, "setup")                                                                    \
    X(FSI_TIMER_DEFGRAD, "F and stress")                                                           \
    X(FSI_TIMER_FORCES, "forces")                                                                  \
    X(FSI_TIMER_CONTACT, "contact")                                                                \
    X(FSI_TIMER_INTEGRATE, "integrate")                                                            \
    X(FSI_TIMER_OUTPUT, "output")                                                                  \
    X(FSI_TIMER_OTHER, "other")                                                                    \
    X(FSI_TIMER_HALO, "halo exchange") /* inside the others: not part of the split */

enum fsi_timer_id {
#define FSI_TIMER_ENUM(id, name) id,
    FSI_TIMER_LIST(FSI_TIMER_ENUM)
#undef FSI_TIMER_ENUM
        FSI_TIMER_COUNT
};

/** Seconds since an arbitrary origin (monotonic clock). */
double fsi_wtime(void);
void fsi_timer_start(int id);
void fsi_timer_stop(int id);
/** Accumulated seconds of timer @p id. */
double fsi_timer_get(int id);
const char *fsi_timer_name(int id);
void fsi_timer_reset(void);

#endif /* FSI_TIMER_H */
