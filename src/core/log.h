/* SPDX-License-Identifier: MIT
 * core/log.h - levelled logging; arguments are evaluated only when the level is enabled. */
#ifndef FSI_LOG_H
#define FSI_LOG_H

enum fsi_log_level { FSI_LOG_ERROR = 0, FSI_LOG_WARN, FSI_LOG_INFO, FSI_LOG_DEBUG };

/** Current threshold (messages above it are dropped). */
extern int fsi_log_threshold;
/** Set the threshold; returns the previous one. */
int fsi_log_set_level(int level);
/** Set this process's rank; INFO and below print on rank 0 only. */
void fsi_log_set_rank(int rank);
void fsi_log_write(int level, int all_ranks, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#define FSI_LOG(level, ...)                                                                        \
    do {                                                                                           \
        if ((level) <= fsi_log_threshold) {                                                        \
            fsi_log_write((level), 0, __VA_ARGS__);                                                \
        }                                                                                          \
    } while (0)
#define FSI_LOG_ALL(level, ...)                                                                    \
    do {                                                                                           \
        if ((level) <= fsi_log_threshold) {                                                        \
            fsi_log_write((level), 1, __VA_ARGS__);                                                \
        }                                                                                          \
    } while (0)
#define FSI_WARN_ONCE(...)                                                                         \
    do {                                                                                           \
        static int fsi_warned_;                                                                    \
        if (!fsi_warned_) {                                                                        \
            fsi_warned_ = 1;                                                                       \
            FSI_LOG(FSI_LOG_WARN, __VA_ARGS__);                                                    \
        }                                                                                          \
    } while (0)

#endif /* FSI_LOG_H */
