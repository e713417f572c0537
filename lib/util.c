#include "util.h"
#include "neatm/memory.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static neatm_out_of_memory_fn oom_hook;
static void *oom_ctx;

void neatm_set_out_of_memory(neatm_out_of_memory_fn fn, void *ctx)
{
    oom_hook = fn;
    oom_ctx = ctx;
}

void neatm_out_of_memory(size_t size)
{
    if (oom_hook)
        oom_hook(oom_ctx, size);
    /* No hook, or it returned: nothing can go on without the memory, and the library neither
     * prints nor calls abort() or exit() (neatm/memory.h). The trap ends the process with
     * SIGILL, as a failed assertion would, without pulling either into the library. */
    __builtin_trap();
}

static void out_of_memory(size_t size)
{
    neatm_out_of_memory(size);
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

/* This host's name as it goes into temporary names and lock files: no '/' or spaces. */
static void this_host(char *host, size_t size)
{
    if (gethostname(host, size) != 0)
        host[0] = '\0';
    host[size - 1] = '\0';
    for (char *c = host; *c; c++)
        if (!isalnum((unsigned char)*c) && *c != '-' && *c != '_' && *c != '.')
            *c = '_';
    if (!host[0])
        snprintf(host, size, "localhost");
}

#define TEMPORARY_MARK ".neatm-tmp."

/* DIR/.NAME.neatm-tmp.HOST.PID.COUNTER, newly allocated. */
static char *temporary_name(const char *path)
{
    static unsigned long counter; /* atomic: files may be saved from several threads */
    char host[64];
    this_host(host, sizeof host);
    const char *slash = strrchr(path, '/');
    int dir_len = slash ? (int)(slash - path) + 1 : 0;
    size_t n = strlen(path) + strlen(host) + 64;
    char *tmp = neatm_xmalloc(n);
    snprintf(tmp, n, "%.*s.%s" TEMPORARY_MARK "%s.%ld.%lu", dir_len, path, path + dir_len, host,
             (long)getpid(), __atomic_add_fetch(&counter, 1, __ATOMIC_RELAXED));
    return tmp;
}

int neatm_atomic_open(neatm_atomic_file *af, const char *path)
{
    af->path = neatm_xstrdup(path);
    af->fp = NULL;
    /* O_EXCL: never write into something already there; a name left by a dead process with
     * this PID (or taken by another thread) just moves the counter on. */
    int reason = EEXIST;
    for (int attempt = 0; attempt < 100 && reason == EEXIST; attempt++) {
        af->tmp_path = temporary_name(path);
        int fd = open(af->tmp_path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0 && (af->fp = fdopen(fd, "w")) != NULL)
            return 0;
        reason = errno; /* EEXIST: a name clash, try the next */
        if (fd >= 0) {
            close(fd);
            remove(af->tmp_path);
        }
        free(af->tmp_path);
        af->tmp_path = NULL;
    }
    free(af->path);
    af->path = NULL;
    errno = reason;
    return -1;
}

static void atomic_free(neatm_atomic_file *af)
{
    free(af->path);
    free(af->tmp_path);
    af->path = af->tmp_path = NULL;
    af->fp = NULL;
}

/* A rename is only durable once the folder holding it is synced. */
static int sync_folder_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    char *dir = slash ? neatm_xstrdup(path) : neatm_xstrdup(".");
    if (slash)
        dir[slash == path ? 1 : slash - path] = '\0';
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    free(dir);
    if (fd < 0)
        return -1;
    /* Some file systems cannot sync a folder (EINVAL): nothing more can be done there. */
    int rc = fsync(fd) != 0 && errno != EINVAL ? -1 : 0;
    int e = errno;
    close(fd);
    errno = e;
    return rc;
}

int neatm_atomic_commit(neatm_atomic_file *af)
{
    errno = 0;
    int failed = fflush(af->fp) != 0 || ferror(af->fp) != 0 || fsync(fileno(af->fp)) != 0;
    int reason = failed ? (errno ? errno : EIO) : 0;
    if (fclose(af->fp) != 0 && !failed) {
        failed = 1;
        reason = errno;
    }
    if (!failed && rename(af->tmp_path, af->path) != 0) {
        failed = 1;
        reason = errno;
    }
    if (failed) {
        remove(af->tmp_path);
    } else if (sync_folder_of(af->path) != 0) {
        failed = 1;
        reason = errno;
    }
    atomic_free(af);
    errno = reason;
    return failed ? -1 : 0;
}

void neatm_atomic_abort(neatm_atomic_file *af)
{
    int e = errno;
    if (af->fp)
        fclose(af->fp);
    if (af->tmp_path)
        remove(af->tmp_path);
    atomic_free(af);
    errno = e;
}

int neatm_atomic_write(const char *path, const void *data, size_t len)
{
    neatm_atomic_file af;
    if (neatm_atomic_open(&af, path))
        return -1;
    fwrite(data, 1, len, af.fp);
    return neatm_atomic_commit(&af);
}

static int all_digits(const char *s, size_t max_len)
{
    size_t n = strlen(s);
    if (n == 0 || n > max_len)
        return 0;
    for (; *s; s++)
        if (!isdigit((unsigned char)*s))
            return 0;
    return 1;
}

/* Is name a temporary of this host's whose process is gone? */
static int dead_temporary(const char *name, const char *host)
{
    const char *mark = NULL;
    for (const char *m = strstr(name, TEMPORARY_MARK); m; m = strstr(m + 1, TEMPORARY_MARK))
        mark = m;
    if (name[0] != '.' || !mark)
        return 0;
    char tail[256]; /* HOST.PID.COUNTER */
    snprintf(tail, sizeof tail, "%s", mark + strlen(TEMPORARY_MARK));
    char *counter = strrchr(tail, '.');
    if (!counter || !all_digits(counter + 1, 20))
        return 0;
    *counter = '\0';
    char *pid_text = strrchr(tail, '.');
    if (!pid_text || !all_digits(pid_text + 1, 9))
        return 0;
    *pid_text = '\0';
    long pid = strtol(pid_text + 1, NULL, 10);
    if (strcmp(tail, host) != 0 || pid <= 0 || pid == (long)getpid())
        return 0;
    return kill((pid_t)pid, 0) != 0 && errno == ESRCH;
}

void neatm_remove_dead_temporaries(const char *dir)
{
    char host[64];
    this_host(host, sizeof host);
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (dead_temporary(e->d_name, host)) {
            char *path = neatm_path_join(dir, e->d_name);
            remove(path);
            free(path);
        }
    }
    closedir(d);
}

/* O_NONBLOCK: opening a FIFO must not wait for a writer; then only a regular file is kept. */
static int open_regular(const char *path, neatm_status *status)
{
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        neatm_status_set(status, NEATM_STATUS_IO, "cannot open: %s", strerror(errno));
        return -1;
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        neatm_status_set(status, NEATM_STATUS_IO, "not a regular file");
        close(fd);
        errno = EINVAL;
        return -1;
    }
    int flags = fcntl(fd, F_GETFL);
    if (flags >= 0)
        fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    return fd;
}

FILE *neatm_fopen_regular(const char *path, neatm_status *status)
{
    int fd = open_regular(path, status);
    if (fd < 0)
        return NULL;
    FILE *in = fdopen(fd, "r");
    if (!in) {
        neatm_status_set(status, NEATM_STATUS_IO, "cannot open: %s", strerror(errno));
        close(fd);
    }
    return in;
}

char *neatm_read_regular(const char *path, size_t max_bytes, size_t *len, neatm_status *status)
{
    int fd = open_regular(path, status);
    if (fd < 0)
        return NULL;
    size_t cap = 4096, n = 0;
    char *data = neatm_xmalloc(cap + 1);
    for (;;) {
        if (n == cap) {
            if (cap > max_bytes)
                break;
            cap *= 2;
            data = neatm_xrealloc(data, cap + 1);
        }
        ssize_t got = read(fd, data + n, cap - n);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            neatm_status_set(status, NEATM_STATUS_IO, "cannot read: %s", strerror(errno));
            close(fd);
            free(data);
            return NULL;
        }
        if (got == 0)
            break;
        n += (size_t)got;
    }
    close(fd);
    if (n > max_bytes) {
        neatm_error(status, "larger than %zu bytes", max_bytes);
        free(data);
        return NULL;
    }
    data[n] = '\0';
    *len = n;
    return data;
}

#define CHECKSUM_LINE_BYTES 26 /* "checksum " + 16 hex digits + "\n" */

int neatm_write_checksummed(const char *path, const char *body, size_t len)
{
    neatm_atomic_file af;
    if (neatm_atomic_open(&af, path))
        return -1;
    fwrite(body, 1, len, af.fp);
    neatm_fprintf(af.fp, "checksum %016llx\n",
                  (unsigned long long)neatm_fnv1a(NEATM_FNV_OFFSET, body, len));
    return neatm_atomic_commit(&af);
}

char *neatm_read_checksummed(const char *path, const char *magic, const char *what,
                             size_t max_bytes, size_t *body_len, neatm_status *status)
{
    size_t got;
    char *data = neatm_read_regular(path, max_bytes, &got, status);
    if (!data) {
        neatm_status_in_file(status, path);
        return NULL;
    }
    size_t magic_len = strlen(magic);
    if (got == 0) {
        neatm_error(status, "empty (not a neatm %s)", what);
    } else if (got <= magic_len || strncmp(data, magic, magic_len) != 0 ||
               data[magic_len] != '\n') {
        neatm_error(status, "not a neatm %s of this version (expected '%s')", what, magic);
    } else {
        /* The checksum is the last line; everything before it is what it covers. */
        char *line = got >= CHECKSUM_LINE_BYTES ? data + got - CHECKSUM_LINE_BYTES : NULL;
        unsigned long long want;
        char tail;
        if (!line || (line > data && line[-1] != '\n') ||
            sscanf(line, "checksum %16llx%c", &want, &tail) != 2 || tail != '\n') {
            neatm_error(status, "truncated (no checksum at the end)");
        } else if (neatm_fnv1a(NEATM_FNV_OFFSET, data, (size_t)(line - data)) != want) {
            neatm_error(status, "corrupted (checksum mismatch)");
        } else {
            *body_len = (size_t)(line - data);
            *line = '\0';
            return data;
        }
    }
    neatm_status_in_file(status, path);
    free(data);
    return NULL;
}

/* Who holds the lock we could not take: "" when only shared holders do (a shared lock is
 * still free), else what the exclusive holder wrote. An exclusive holder writes after it has
 * taken the lock, so for a moment the file may still be empty: wait up to a second for it. */
static void read_holder(int fd, int exclusive, char *holder, size_t holder_size)
{
    if (exclusive && flock(fd, LOCK_SH | LOCK_NB) == 0)
        return; /* closing fd lets go of this shared lock */
    for (int tries = 0; tries < 100; tries++) {
        ssize_t n = pread(fd, holder, holder_size - 1, 0);
        holder[n > 0 ? n : 0] = '\0';
        holder[strcspn(holder, "\n")] = '\0';
        if (holder[0])
            return;
        struct timespec pause = {0, 10 * 1000 * 1000};
        nanosleep(&pause, NULL);
    }
    snprintf(holder, holder_size, "a run of the whole spec, which has not written its pid");
}

int neatm_lock_file(const char *path, int exclusive, char *holder, size_t holder_size)
{
    int fd = open(path, O_RDWR | O_CREAT | O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0666);
    if (fd < 0)
        return -2;
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        errno = EINVAL;
        return -2;
    }
    if (flock(fd, (exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
        int e = errno;
        holder[0] = '\0';
        if (e == EWOULDBLOCK)
            read_holder(fd, exclusive, holder, holder_size);
        close(fd);
        errno = e;
        return e == EWOULDBLOCK ? -1 : -2;
    }
    /* Who holds it: an exclusive holder says; a shared one clears what an earlier one said. */
    if (ftruncate(fd, 0) == 0 && exclusive) {
        char host[64], line[128];
        this_host(host, sizeof host);
        int n = snprintf(line, sizeof line, "pid %ld on %s\n", (long)getpid(), host);
        if (pwrite(fd, line, (size_t)n, 0) != n) {
            /* Only the message of a refused process would lack the holder. */
        }
    }
    return fd;
}

void neatm_unlock_file(int fd)
{
    if (fd < 0)
        return;
    /* The holder's pid and host would be stale once it lets go. */
    if (ftruncate(fd, 0) != 0) {
        /* Harmless: only a refused process reads them, and only while someone holds it. */
    }
    close(fd);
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
    if (path[0] == '\0') {
        errno = ENOENT; /* as mkdir("") says */
        return -1;
    }
    char *p = neatm_xstrdup(path);
    int rc = 0;
    /* Each prefix ending before a '/' (the root itself is not made), then the whole path. */
    for (char *c = p + 1; rc == 0; c++) {
        if (*c == '/' || *c == '\0') {
            char saved = *c;
            *c = '\0';
            if (mkdir(p, 0777) != 0 && errno != EEXIST)
                rc = -1;
            *c = saved;
            if (saved == '\0')
                break;
        }
    }
    struct stat st;
    if (rc == 0 && (stat(path, &st) != 0 || !S_ISDIR(st.st_mode))) {
        errno = ENOTDIR; /* mkdir said EEXIST for a file of that name */
        rc = -1;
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

int neatm_fprintf(FILE *out, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vfprintf(out, fmt, ap);
    va_end(ap);
    return n;
}

double neatm_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
