/* One error record for the whole library, as libyaml keeps one: a code, a message, and where
 * it applies (file, line, column) when it is about a file's contents. Every function that can
 * fail takes a neatm_status *status last: on failure it fills *status and says so by its
 * return value (-1, NULL or a nonzero code, as the function's comment says); on success it
 * leaves *status as it was. status may be NULL: the caller then learns only that it failed.
 * The one exception: a function that only writes to a stream the caller gave (a genome's
 * text, an SVG picture, a spec) returns -1 on a write error, and the stream's error flag and
 * errno say why, as for fprintf. The library never prints: the message is the caller's to
 * show. */
#ifndef NEATM_STATUS_H
#define NEATM_STATUS_H

#include "neatm/export.h"

#include <stddef.h>
#include <stdio.h>

/* What kind of failure. The numbers are stable: neatm_experiment_run returns them and the
 * command `neatm` maps them to its exit statuses in one table (cli/exit_status.c). */
typedef enum neatm_status_code {
    NEATM_STATUS_OK = 0,
    NEATM_STATUS_IO = 1,            /* a file could not be opened, read or written: the message
                                     * names it and the reason */
    NEATM_STATUS_INVALID = 2,       /* bad input refused: a spec, genome, checkpoint, results
                                     * folder, definition or argument */
    NEATM_STATUS_BUSY = 3,          /* another neatm process is writing the results folder */
    NEATM_STATUS_UNSUPPORTED = 4,   /* not in this build (MPI) or not for this task */
    NEATM_STATUS_OUT_OF_MEMORY = 5, /* for a caller's out-of-memory hook (neatm/memory.h) to
                                     * record; the library itself calls the hook instead */
    NEATM_STATUS_INTERNAL = 6,      /* a bug: something the library made itself was refused */
    NEATM_STATUS_INTERRUPTED = 130  /* the run was asked to stop (neatm_run_options.stop) */
} neatm_status_code;

#if defined(__GNUC__) || defined(__clang__)
#define NEATM_STATUS_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define NEATM_STATUS_PRINTF(f, a)
#endif

#define NEATM_STATUS_FILE_SIZE 512
#define NEATM_STATUS_MESSAGE_SIZE 1024

typedef struct neatm_status {
    int code;                            /* a neatm_status_code; 0 (OK) when zeroed */
    char message[NEATM_STATUS_MESSAGE_SIZE]; /* the problem, without the place */
    char file[NEATM_STATUS_FILE_SIZE];   /* the file it is in, "" when not about a file's text */
    int line, column;                    /* 1-based; 0 when not known */
} neatm_status;

/* "ok", "io", "invalid", "busy", "unsupported", "out-of-memory", "internal", "interrupted";
 * "unknown" for another number. */
NEATM_API const char *neatm_status_code_name(int code);

/* Fill status (if not NULL) with code and the printf-formatted message, no place. Returns -1,
 * for `return neatm_status_set(status, NEATM_STATUS_INVALID, "...", ...);` in code that
 * refuses (plugins and tasks outside the library fill their statuses with it too). */
NEATM_API int neatm_status_set(neatm_status *status, int code, const char *fmt, ...)
    NEATM_STATUS_PRINTF(3, 4);
/* Say where the status applies: file (NULL or "" for none), line and column (0: unknown). */
NEATM_API void neatm_status_locate(neatm_status *status, const char *file, int line,
                                   int column);

/* The status as one line, without a newline: "FILE:LINE:COL: message" with what of the place
 * is known ("FILE: message", "FILE:LINE: message"), "line LINE: message" for a line of an
 * unnamed stream, the message alone otherwise. Into buf (truncated to size); returns buf. */
NEATM_API char *neatm_status_format(const neatm_status *status, char *buf, size_t size);
/* The same line, then a newline, to out. Returns 0, or -1 if the write failed. */
NEATM_API int neatm_status_print(const neatm_status *status, FILE *out);

#endif
