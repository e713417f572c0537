#include "neatm/status.h"
#include "util.h"

#include <stdarg.h>
#include <string.h>

/* By code, 0 to NEATM_STATUS_INTERNAL. */
static const char *const code_names[] = {"ok",          "io",            "invalid", "busy",
                                         "unsupported", "out-of-memory", "internal"};

const char *neatm_status_code_name(int code)
{
    if (code >= 0 && code < (int)(sizeof code_names / sizeof code_names[0]))
        return code_names[code];
    return code == NEATM_STATUS_INTERRUPTED ? "interrupted" : "unknown";
}

int neatm_status_vset(neatm_status *status, int code, const char *fmt, va_list ap)
{
    if (status) {
        status->code = code;
        vsnprintf(status->message, sizeof status->message, fmt, ap);
        status->file[0] = '\0';
        status->line = status->column = 0;
    }
    return -1;
}

int neatm_status_set(neatm_status *status, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    neatm_status_vset(status, code, fmt, ap);
    va_end(ap);
    return -1;
}

int neatm_error(neatm_status *status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    neatm_status_vset(status, NEATM_STATUS_INVALID, fmt, ap);
    va_end(ap);
    return -1;
}

void neatm_status_locate(neatm_status *status, const char *file, int line, int column)
{
    if (!status)
        return;
    snprintf(status->file, sizeof status->file, "%s", file ? file : "");
    status->line = line;
    status->column = column;
}

void neatm_status_in_file(neatm_status *status, const char *path)
{
    if (status)
        neatm_status_locate(status, path, status->line, status->column);
}

void neatm_status_fold_place(neatm_status *status)
{
    if (!status)
        return;
    char text[sizeof status->message];
    neatm_status_format(status, text, sizeof text);
    memcpy(status->message, text, sizeof text);
    neatm_status_locate(status, NULL, 0, 0);
}

void neatm_status_prefix(neatm_status *status, const char *fmt, ...)
{
    if (!status)
        return;
    char rest[sizeof status->message];
    memcpy(rest, status->message, sizeof rest);
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(status->message, sizeof status->message, fmt, ap);
    va_end(ap);
    if (n >= 0 && (size_t)n < sizeof status->message)
        snprintf(status->message + n, sizeof status->message - (size_t)n, "%s", rest);
}

char *neatm_status_format(const neatm_status *status, char *buf, size_t size)
{
    if (!buf || !size)
        return buf;
    if (!status) {
        buf[0] = '\0';
        return buf;
    }
    const char *msg = status->message;
    if (status->file[0] && status->line > 0 && status->column > 0)
        snprintf(buf, size, "%s:%d:%d: %s", status->file, status->line, status->column, msg);
    else if (status->file[0] && status->line > 0)
        snprintf(buf, size, "%s:%d: %s", status->file, status->line, msg);
    else if (status->file[0])
        snprintf(buf, size, "%s: %s", status->file, msg);
    else if (status->line > 0)
        snprintf(buf, size, "line %d: %s", status->line, msg);
    else
        snprintf(buf, size, "%s", msg);
    return buf;
}

int neatm_status_print(const neatm_status *status, FILE *out)
{
    char line[NEATM_STATUS_FILE_SIZE + NEATM_STATUS_MESSAGE_SIZE + 32];
    neatm_status_format(status, line, sizeof line);
    return neatm_fprintf(out, "%s\n", line) < 0 ? -1 : 0;
}
