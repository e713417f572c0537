#include "util.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static void out_of_memory(size_t size)
{
    fprintf(stderr, "neatm: out of memory (asked for %zu bytes)\n", size);
    abort();
}

void *neatm_xmalloc(size_t size)
{
    void *p = malloc(size ? size : 1);
    if (!p)
        out_of_memory(size);
    return p;
}

void *neatm_xcalloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size ? size : 1);
    if (!p)
        out_of_memory(n * size);
    return p;
}

void *neatm_xrealloc(void *p, size_t size)
{
    void *q = realloc(p, size ? size : 1);
    if (!q)
        out_of_memory(size);
    return q;
}

char *neatm_xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = neatm_xmalloc(n);
    memcpy(d, s, n);
    return d;
}

int neatm_atomic_open(neatm_atomic_file *af, const char *path)
{
    size_t n = strlen(path);
    af->path = neatm_xstrdup(path);
    af->tmp_path = neatm_xmalloc(n + 32);
    snprintf(af->tmp_path, n + 32, "%s.tmp.%ld", path, (long)getpid());
    af->fp = fopen(af->tmp_path, "w");
    if (!af->fp) {
        free(af->path);
        free(af->tmp_path);
        af->path = af->tmp_path = NULL;
        return -1;
    }
    return 0;
}

static void atomic_free(neatm_atomic_file *af)
{
    free(af->path);
    free(af->tmp_path);
    af->path = af->tmp_path = NULL;
    af->fp = NULL;
}

int neatm_atomic_commit(neatm_atomic_file *af)
{
    int failed = ferror(af->fp) != 0;
    failed |= fflush(af->fp) != 0;
    failed |= fsync(fileno(af->fp)) != 0;
    failed |= fclose(af->fp) != 0;
    if (!failed)
        failed = rename(af->tmp_path, af->path) != 0;
    if (failed)
        remove(af->tmp_path);
    atomic_free(af);
    return failed ? -1 : 0;
}

void neatm_atomic_abort(neatm_atomic_file *af)
{
    if (af->fp)
        fclose(af->fp);
    if (af->tmp_path)
        remove(af->tmp_path);
    atomic_free(af);
}

char *neatm_path_join(const char *a, const char *b)
{
    size_t n = strlen(a) + strlen(b) + 2;
    char *p = neatm_xmalloc(n);
    snprintf(p, n, "%s/%s", a, b);
    return p;
}

int neatm_mkdirs(const char *path)
{
    char *p = neatm_xstrdup(path);
    int rc = 0;
    for (char *c = p + 1; ; c++) {
        if (*c == '/' || *c == '\0') {
            char saved = *c;
            *c = '\0';
            if (mkdir(p, 0777) != 0 && errno != EEXIST) {
                rc = -1;
                break;
            }
            *c = saved;
            if (saved == '\0')
                break;
        }
    }
    free(p);
    return rc;
}

uint64_t neatm_fnv1a(uint64_t h, const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; i++) {
        h ^= c[i];
        h *= 0x100000001B3ull;
    }
    return h;
}

int neatm_error(char *err, size_t err_size, const char *fmt, ...)
{
    if (err && err_size) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, err_size, fmt, ap);
        va_end(ap);
    }
    return -1;
}

double neatm_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
