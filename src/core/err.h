/* SPDX-License-Identifier: MIT
 * core/err.h - error codes and the only macros allowed to return them.
 *
 * Every fallible function returns fsi_err. FSI_CHECK records a message with file:line and
 * returns; FSI_CALL propagates a failure and appends one traceback frame. The messages are kept
 * in a per-process buffer that app/main.c prints; library code never prints errors itself. */
#ifndef FSI_ERR_H
#define FSI_ERR_H
#include <stdio.h>

#define FSI_ERR_LIST(X)                                                                            \
    X(FSI_OK, "success")                                                                           \
    X(FSI_ERR_ARG, "invalid argument")                                                             \
    X(FSI_ERR_MEM, "out of memory")                                                                \
    X(FSI_ERR_MPI, "MPI failure")                                                                  \
    X(FSI_ERR_HDF5, "HDF5 failure")                                                                \
    X(FSI_ERR_SUNDIALS, "SUNDIALS failure")                                                        \
    X(FSI_ERR_IO, "input/output failure")                                                          \
    X(FSI_ERR_CONFIG, "invalid input deck")                                                        \
    X(FSI_ERR_NUMERIC, "numerical failure")                                                        \
    X(FSI_ERR_INTERNAL, "internal error")                                                          \
    X(FSI_ERR_INTERRUPTED, "stopped by a signal")

typedef enum {
#define FSI_ERR_ENUM(code, msg) code,
    FSI_ERR_LIST(FSI_ERR_ENUM)
#undef FSI_ERR_ENUM
        FSI_ERR_COUNT
} fsi_err;

/** Human-readable name of @p e (static string). */
const char *fsi_err_str(fsi_err e);

/** Record an error message (first line of the traceback); printf-style. */
void fsi_err_set(fsi_err e, const char *file, int line, const char *func, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
/** Append a traceback frame for a propagated error. */
void fsi_err_frame(const char *file, int line, const char *func);
/** The recorded message and traceback (empty string if none). */
const char *fsi_err_message(void);
/** The message of the first recorded error only, without traceback. */
const char *fsi_err_first(void);
/** Forget the recorded error (after it has been reported or handled). */
void fsi_err_clear(void);

#define FSI_CHECK(cond, code, ...)                                                                 \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fsi_err_set((code), __FILE__, __LINE__, __func__, __VA_ARGS__);                        \
            return (code);                                                                         \
        }                                                                                          \
    } while (0)

/* Like FSI_CHECK, but jumps to a cleanup label with the code stored in @p var. */
#define FSI_CHECK_GOTO(cond, var, code, label, ...)                                                \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fsi_err_set((code), __FILE__, __LINE__, __func__, __VA_ARGS__);                        \
            (var) = (code);                                                                        \
            goto label;                                                                            \
        }                                                                                          \
    } while (0)

#define FSI_CALL(expr)                                                                             \
    do {                                                                                           \
        fsi_err fsi_call_e_ = (expr);                                                              \
        if (fsi_call_e_ != FSI_OK) {                                                               \
            fsi_err_frame(__FILE__, __LINE__, __func__);                                           \
            return fsi_call_e_;                                                                    \
        }                                                                                          \
    } while (0)

#define FSI_CALL_GOTO(expr, var, label)                                                            \
    do {                                                                                           \
        (var) = (expr);                                                                            \
        if ((var) != FSI_OK) {                                                                     \
            fsi_err_frame(__FILE__, __LINE__, __func__);                                           \
            goto label;                                                                            \
        }                                                                                          \
    } while (0)

#ifndef NDEBUG
#include <assert.h>
#define FSI_ASSERT(cond) assert(cond)
#else
#define FSI_ASSERT(cond) ((void)0)
#endif

#endif /* FSI_ERR_H */
