/* Small helpers shared inside the library: allocation that never returns NULL, atomic files. */
#ifndef NEATM_UTIL_H
#define NEATM_UTIL_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

void *neatm_xmalloc(size_t size);
void *neatm_xcalloc(size_t n, size_t size);
void *neatm_xrealloc(void *p, size_t size);
char *neatm_xstrdup(const char *s);

/* A file written under a temporary name and renamed into place on commit, so a reader (or a
 * crash) only ever sees the old complete file or the new complete one. */
typedef struct neatm_atomic_file {
    FILE *fp;
    char *path;
    char *tmp_path;
} neatm_atomic_file;

int neatm_atomic_open(neatm_atomic_file *af, const char *path);
/* Flush, fsync, rename. Returns 0 on success; on failure the target is untouched. */
int neatm_atomic_commit(neatm_atomic_file *af);
void neatm_atomic_abort(neatm_atomic_file *af);

/* "a/b", newly allocated. */
char *neatm_path_join(const char *a, const char *b);

/* mkdir -p. Returns 0 on success. */
int neatm_mkdirs(const char *path);

/* FNV-1a over n bytes, continuing from h (start from NEATM_FNV_OFFSET): the checksums of
 * genome and checkpoint files, and the world hash. */
#define NEATM_FNV_OFFSET 0xCBF29CE484222325ull
uint64_t neatm_fnv1a(uint64_t h, const void *p, size_t n);

/* printf into err (when err is not NULL and err_size not 0); returns -1, for
 * `return neatm_error(err, size, "...", ...);` in checks that explain a refusal. */
int neatm_error(char *err, size_t err_size, const char *fmt, ...);

/* Monotonic wall clock in seconds. */
double neatm_now(void);

#endif
