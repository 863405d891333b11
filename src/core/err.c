/* SPDX-License-Identifier: MIT
 * core/err.c - error message buffer with file:line traceback. */
#include "core/err.h"

#include <stdarg.h>
#include <string.h>

#define FSI_ERR_BUF 8192

static char err_buf[FSI_ERR_BUF];
static char err_first[1024];
static size_t err_len;

const char *fsi_err_str(fsi_err e)
{
    static const char *names[] = {
#define FSI_ERR_NAME(code, msg) msg,
        FSI_ERR_LIST(FSI_ERR_NAME)
#undef FSI_ERR_NAME
    };
    if ((int)e < 0 || e >= FSI_ERR_COUNT) {
        return "unknown error";
    }
    return names[e];
}

static void append(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void append(const char *fmt, ...)
{
    if (err_len >= FSI_ERR_BUF - 1) {
        return;
    }
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(err_buf + err_len, FSI_ERR_BUF - err_len, fmt, ap);
    va_end(ap);
    if (n > 0) {
        err_len += (size_t)n;
        if (err_len > FSI_ERR_BUF - 1) {
            err_len = FSI_ERR_BUF - 1;
        }
    }
}

void fsi_err_set(fsi_err e, const char *file, int line, const char *func, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (err_len == 0) {
        snprintf(err_first, sizeof err_first, "%s", msg);
    }
    append("%s: %s\n    at %s:%d %s()\n", fsi_err_str(e), msg, file, line, func);
}

void fsi_err_frame(const char *file, int line, const char *func)
{
    append("    at %s:%d %s()\n", file, line, func);
}

const char *fsi_err_message(void)
{
    return err_buf;
}

const char *fsi_err_first(void)
{
    return err_first;
}

void fsi_err_clear(void)
{
    err_len = 0;
    err_buf[0] = '\0';
    err_first[0] = '\0';
}
