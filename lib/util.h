/* Small helpers shared inside the library: allocation that never returns NULL, atomic files. */
#ifndef NEATM_UTIL_H
#define NEATM_UTIL_H

#include "neatm/status.h"

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Memory ran out: the caller's hook (neatm/memory.h), else a trap. Never returns. */
void neatm_out_of_memory(size_t size) __attribute__((noreturn));
void *neatm_xmalloc(size_t size);
void *neatm_xcalloc(size_t n, size_t size);
void *neatm_xrealloc(void *p, size_t size);
char *neatm_xstrdup(const char *s);

/* A file written under a temporary name and renamed into place on commit, so a reader (or a
 * crash) only ever sees the old complete file or the new complete one. The temporary is
 * DIR/.NAME.neatm-tmp.HOST.PID.COUNTER: recognisably neatm's, and whose. */
typedef struct neatm_atomic_file {
    FILE *fp;
    char *path;
    char *tmp_path;
} neatm_atomic_file;

/* On failure these return -1 with errno saying why (EFBIG, ENOSPC, ...). */
int neatm_atomic_open(neatm_atomic_file *af, const char *path);
/* Flush, fsync, rename, fsync the folder (so that the rename survives a crash). On failure
 * the target is untouched and the temporary removed. */
int neatm_atomic_commit(neatm_atomic_file *af);
void neatm_atomic_abort(neatm_atomic_file *af);
/* len bytes, atomically. */
int neatm_atomic_write(const char *path, const void *data, size_t len);

/* Remove the temporaries in dir that neatm processes provably left dead: named by this host
 * and a process that no longer exists. Live ones, other hosts' and any other file stay. */
void neatm_remove_dead_temporaries(const char *dir);

/* Readers open regular files only: a FIFO or a device would block or never end. fopen with
 * the reason in status on failure (NEATM_STATUS_IO; no file: the caller names it). */
FILE *neatm_fopen_regular(const char *path, neatm_status *status);
/* The whole regular file, NUL-terminated, refused above max_bytes; NULL with the reason. */
char *neatm_read_regular(const char *path, size_t max_bytes, size_t *len, neatm_status *status);

/* Files that end in a line "checksum HEX", the FNV-1a of everything before it (checkpoints,
 * run records): body then that line, atomically. */
int neatm_write_checksummed(const char *path, const char *body, size_t len);
/* Read one back, checked: a regular file of at most max_bytes, its first line magic, its
 * checksum. Returns the body (NUL-terminated after body_len bytes) or NULL with the reason in
 * status, its file the path; `what` names the kind of file in messages. */
char *neatm_read_checksummed(const char *path, const char *magic, const char *what,
                             size_t max_bytes, size_t *body_len, neatm_status *status);

/* An advisory lock (flock) on the file at path, created if missing: shared or exclusive,
 * never waiting for it. An exclusive holder writes its pid and host into the file. Returns
 * the descriptor to keep, -1 if another process holds a conflicting lock (holder then
 * receives what the exclusive holder wrote, waiting up to a second for it to be written, or
 * "" when only shared holders hold it), or -2 with errno if the file cannot be opened. */
int neatm_lock_file(const char *path, int exclusive, char *holder, size_t holder_size);
void neatm_unlock_file(int fd);

/* "a/b", newly allocated. */
char *neatm_path_join(const char *a, const char *b);

/* mkdir -p. Returns 0 if path is a folder now, else -1 with errno (ENOENT for "", ENOTDIR for
 * a file of that name). */
int neatm_mkdirs(const char *path);

/* FNV-1a over n bytes, continuing from h (start from NEATM_FNV_OFFSET): the checksums of
 * genome and checkpoint files, and the world hash. */
#define NEATM_FNV_OFFSET 0xCBF29CE484222325ull
uint64_t neatm_fnv1a(uint64_t h, const void *p, size_t n);

/* neatm_status_set(status, NEATM_STATUS_INVALID, ...): returns -1, for
 * `return neatm_error(status, "...", ...);` in checks that explain a refusal. */
int neatm_error(neatm_status *status, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
int neatm_status_vset(neatm_status *status, int code, const char *fmt, va_list ap);
/* Put the printf-formatted text before status's message, keeping its code and place: the
 * caller's context ("genome 2 of the team: ") around a callee's refusal. */
void neatm_status_prefix(neatm_status *status, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Put status's place into its message ("line 3: ..."), leaving no place: for a part read
 * from inside a larger file, whose line numbers count from the part's start. */
void neatm_status_fold_place(neatm_status *status);
/* Say status is about the file at path, keeping the line and column it has. */
void neatm_status_in_file(neatm_status *status, const char *path);

/* Every formatted write of the library (genome files, SVG, JSON, spec text) goes through this
 * one vfprintf, to the stream its caller gave: the library writes nowhere else, and
 * `nm -u libneatm.so` shows no printf family but vfprintf (tests/test_exports.sh). */
int neatm_fprintf(FILE *out, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Monotonic wall clock in seconds. */
double neatm_now(void);

#endif
