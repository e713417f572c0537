/* The genome text format. Every number a reader takes is range-checked, so a truncated or
 * hostile file gets a message naming its line, never a crash or a huge allocation. */
#include "neatm/genome.h"
#include "neat_extension.h"
#include "util.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* "neatm-genome VERSION": 1, the body's numbers by position; 2, every body parameter named
 * (docs/model.md 3.12). A genome is written in the oldest version that holds it, so that the
 * files of the paper's two sensor types stay as they always were. */
#define GENOME_MAGIC "neatm-genome"
#define GENOME_NEWEST 2
#define MAX_GENES 1000000

static const char *kind_names[] = {"bias", "input", "hidden", "output"};

static int write_body(const neatm_genome *g, int version, FILE *out);

static int oldest_version(const neatm_genome *g)
{
    int version = 1;
    for (int k = 0; k < neat_n_extensions; k++) {
        int v = neat_extensions[k]->oldest_version(g);
        version = v > version ? v : version;
    }
    return version;
}

int neatm_genome_write(const neatm_genome *g, FILE *out)
{
    return neatm_genome_write_version(g, oldest_version(g), out);
}

/* The genome, then a checksum line over everything before it. */
int neatm_genome_write_version(const neatm_genome *g, int version, FILE *out)
{
    if (!g || !out || version < oldest_version(g) || version > GENOME_NEWEST)
        return -1;
    char *body = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&body, &len);
    if (!mem)
        return -1;
    int failed = write_body(g, version, mem) != 0;
    failed |= fclose(mem) != 0;
    if (!failed) {
        fwrite(body, 1, len, out);
        neatm_fprintf(out, "checksum %016llx\n", (unsigned long long)neatm_fnv1a(NEATM_FNV_OFFSET,
                                                                                 body, len));
    }
    free(body);
    return failed || ferror(out) ? -1 : 0;
}

static int write_body(const neatm_genome *g, int version, FILE *out)
{
    neatm_fprintf(out, "%s %d\n", GENOME_MAGIC, version);
    neatm_fprintf(out, "fitness %a\nscore %a\nsolved %d\n", g->fitness, g->score, g->solved);
    neatm_fprintf(out, "nodes %d\n", g->n_nodes);
    for (int i = 0; i < g->n_nodes; i++)
        neatm_fprintf(out, "%d %s\n", g->node_id[i], kind_names[g->node_kind[i]]);
    neatm_fprintf(out, "conns %d\n", g->n_conns);
    for (int i = 0; i < g->n_conns; i++)
        neatm_fprintf(out, "%lld %d %d %a %d %d\n", (long long)g->innov[i], g->src[i], g->dst[i],
                      g->weight[i], g->enabled[i], g->frozen[i]);
    for (int k = 0; k < neat_n_extensions; k++)
        neat_extensions[k]->write(g, version, out); /* the genes of the extensions: NEAT-M's
                                                     * body */
    neatm_fprintf(out, "end\n");
    return ferror(out) ? -1 : 0;
}

typedef struct genome_reader {
    FILE *in;
    int line;
    char buf[512];
    neatm_status *status;
    int failed;              /* a refusal is in status (which may be NULL) */
    uint64_t hash;           /* FNV-1a of every line read so far, newlines included */
    int version;             /* of the file's format */
} reader;

int genome_reader_version(const genome_reader *r)
{
    return r->version;
}

int genome_reader_fail(genome_reader *r, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    neatm_status_vset(r->status, NEATM_STATUS_INVALID, fmt, ap);
    va_end(ap);
    neatm_status_locate(r->status, NULL, r->line, 0);
    r->failed = 1;
    return -1;
}

static int next_line(reader *r)
{
    r->line++;
    if (!fgets(r->buf, sizeof r->buf, r->in))
        return genome_reader_fail(r, "unexpected end of file (truncated genome?)");
    size_t n = strlen(r->buf);
    if (n == sizeof r->buf - 1 && r->buf[n - 1] != '\n')
        return genome_reader_fail(r, "line too long");
    r->hash = neatm_fnv1a(r->hash, r->buf, n);
    if (n && r->buf[n - 1] == '\n')
        r->buf[--n] = '\0';
    return 0;
}

static int parse_long(const char *s, char **end, long long lo, long long hi, long long *out)
{
    errno = 0;
    long long v = strtoll(s, end, 10);
    if (*end == s || errno || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

static int parse_double(const char *s, char **end, double *out)
{
    errno = 0;
    double v = strtod(s, end);
    if (*end == s || errno || !isfinite(v))
        return -1;
    *out = v;
    return 0;
}

static int only_space(const char *s)
{
    while (*s == ' ' || *s == '\t' || *s == '\r')
        s++;
    return *s == '\0';
}

static int read_keyed_double(reader *r, const char *key, double *out)
{
    size_t k = strlen(key);
    char *end;
    if (next_line(r) || strncmp(r->buf, key, k) || r->buf[k] != ' ')
        return r->failed ? -1 : genome_reader_fail(r, "expected '%s <number>'", key);
    if (parse_double(r->buf + k + 1, &end, out) || !only_space(end))
        return genome_reader_fail(r, "bad number after '%s'", key);
    return 0;
}

static int read_keyed_count(reader *r, const char *key, long long hi, long long *out)
{
    size_t k = strlen(key);
    char *end;
    if (next_line(r) || strncmp(r->buf, key, k) || r->buf[k] != ' ')
        return r->failed ? -1 : genome_reader_fail(r, "expected '%s <count>'", key);
    if (parse_long(r->buf + k + 1, &end, 0, hi, out) || !only_space(end))
        return genome_reader_fail(r, "bad count after '%s' (0 to %lld)", key, hi);
    return 0;
}

static int read_nodes(reader *r, neatm_genome *g)
{
    long long n;
    if (read_keyed_count(r, "nodes", MAX_GENES, &n))
        return -1;
    for (long long i = 0; i < n; i++) {
        long long id;
        char *end;
        if (next_line(r))
            return -1;
        if (parse_long(r->buf, &end, 0, INT32_MAX, &id) || *end != ' ')
            return genome_reader_fail(r, "expected 'ID KIND'");
        int kind = -1;
        for (int k = 0; k < 4; k++)
            if (strcmp(end + 1, kind_names[k]) == 0)
                kind = k;
        if (kind < 0)
            return genome_reader_fail(r, "unknown node kind '%s'", end + 1);
        if (g->n_nodes && g->node_id[g->n_nodes - 1] >= id)
            return genome_reader_fail(r, "node ids must be increasing");
        neatm_genome_add_node(g, (int)id, (neatm_node_kind)kind);
    }
    return 0;
}

static int read_conns(reader *r, neatm_genome *g)
{
    long long n;
    if (read_keyed_count(r, "conns", MAX_GENES, &n))
        return -1;
    for (long long i = 0; i < n; i++) {
        long long innov, src, dst, enabled, frozen;
        double w;
        char *p, *end;
        if (next_line(r))
            return -1;
        p = r->buf;
        if (parse_long(p, &end, 0, INT64_MAX, &innov) ||
            parse_long(end, &end, 0, INT32_MAX, &src) ||
            parse_long(end, &end, 0, INT32_MAX, &dst) || parse_double(end, &end, &w) ||
            parse_long(end, &end, 0, 1, &enabled) || parse_long(end, &end, 0, 1, &frozen) ||
            !only_space(end))
            return genome_reader_fail(r, "expected 'INNOV SRC DST WEIGHT ENABLED FROZEN'");
        if (g->n_conns && g->innov[g->n_conns - 1] >= innov)
            return genome_reader_fail(r, "innovation numbers must be increasing");
        int s = neatm_genome_find_node(g, (int)src), d = neatm_genome_find_node(g, (int)dst);
        if (s < 0 || d < 0)
            return genome_reader_fail(r, "connection names a node that does not exist");
        /* Out of an output is for recurrent networks only: the genome check decides. */
        if (g->node_kind[d] == NEATM_NODE_BIAS || g->node_kind[d] == NEATM_NODE_INPUT)
            return genome_reader_fail(r, "connection goes into the bias or an input");
        neatm_genome_add_conn(g, innov, (int)src, (int)dst, w, (int)enabled, (int)frozen);
    }
    return 0;
}

const char *genome_reader_line(genome_reader *r)
{
    return next_line(r) ? NULL : r->buf;
}

int genome_parse_long(const char *s, char **end, long long lo, long long hi, long long *out)
{
    return parse_long(s, end, lo, hi, out);
}

int genome_parse_double(const char *s, char **end, double *out)
{
    return parse_double(s, end, out);
}

int genome_only_space(const char *s)
{
    return only_space(s);
}

static int read_extensions(reader *r, neatm_genome *g)
{
    for (int k = 0; k < neat_n_extensions; k++)
        if (neat_extensions[k]->read(r, g))
            return -1;
    return 0;
}

/* "neatm-genome N" for a whole number N above the newest this build reads. */
static int newer_format(const char *line)
{
    size_t magic = strlen(GENOME_MAGIC) + 1;
    if (strncmp(line, GENOME_MAGIC " ", magic) != 0 || !line[magic])
        return 0;
    for (const char *c = line + magic; *c; c++)
        if (*c < '0' || *c > '9')
            return 0;
    return strlen(line + magic) > 2 || atoi(line + magic) > GENOME_NEWEST;
}

neatm_genome *neatm_genome_read(FILE *in, neatm_status *status)
{
    reader r = {in, 0, {0}, status, 0, NEATM_FNV_OFFSET, 0};
    double solved;
    neatm_genome *g = neatm_genome_create();
    if (next_line(&r))
        goto bad;
    if (strcmp(r.buf, GENOME_MAGIC " 1") == 0 || strcmp(r.buf, GENOME_MAGIC " 2") == 0) {
        r.version = r.buf[strlen(GENOME_MAGIC) + 1] - '0';
    } else if (r.buf[0] && r.buf[strlen(r.buf) - 1] == '\r') {
        /* A file from Windows (or a checkout that converted it): say so, not the CR. */
        genome_reader_fail(&r, "CRLF line ends: neatm files end their lines with LF alone "
                               "(convert it, e.g. with dos2unix)");
        goto bad;
    } else if (newer_format(r.buf)) {
        genome_reader_fail(&r, "genome format '%s' is newer than this build reads (versions 1 "
                               "to %d)", r.buf, GENOME_NEWEST);
        goto bad;
    } else {
        genome_reader_fail(&r, "not a neatm genome (expected '%s 1' or '%s 2')", GENOME_MAGIC,
                           GENOME_MAGIC);
        goto bad;
    }
    if (read_keyed_double(&r, "fitness", &g->fitness) ||
        read_keyed_double(&r, "score", &g->score) || read_keyed_double(&r, "solved", &solved))
        goto bad;
    g->solved = solved != 0.0;
    if (read_nodes(&r, g) || read_conns(&r, g) || read_extensions(&r, g))
        goto bad;
    if (next_line(&r))
        goto bad;
    if (strcmp(r.buf, "end") != 0) {
        genome_reader_fail(&r, "expected 'end'");
        goto bad;
    }
    uint64_t body_hash = r.hash;
    unsigned long long want;
    char tail;
    if (next_line(&r))
        goto bad;
    if (sscanf(r.buf, "checksum %16llx%c", &want, &tail) != 1) {
        genome_reader_fail(&r, "expected 'checksum' (truncated genome?)");
        goto bad;
    }
    if (want != body_hash) {
        genome_reader_fail(&r, "checksum mismatch: the genome file is corrupted");
        goto bad;
    }
    /* Well-formed line by line is not enough: the whole must hold together. */
    if (neatm_genome_check_recurrent(g, 0, 0, status)) {
        neatm_status_prefix(status, "not a valid genome: ");
        goto bad;
    }
    return g;
bad:
    neatm_genome_destroy(g);
    return NULL;
}

int neatm_genome_save(const neatm_genome *g, const char *path, neatm_status *status)
{
    if (!g || !path)
        return neatm_error(status, "no genome or no path to save it to");
    neatm_atomic_file af;
    int failed = neatm_atomic_open(&af, path);
    if (!failed) {
        failed = neatm_genome_write(g, af.fp);
        if (failed)
            neatm_atomic_abort(&af);
        else
            failed = neatm_atomic_commit(&af);
    }
    if (failed) {
        neatm_status_set(status, NEATM_STATUS_IO, "cannot write the genome: %s", strerror(errno));
        neatm_status_in_file(status, path);
    }
    return failed ? -1 : 0;
}

neatm_genome *neatm_genome_load(const char *path, neatm_status *status)
{
    FILE *in = neatm_fopen_regular(path, status);
    if (!in) {
        neatm_status_in_file(status, path);
        return NULL;
    }
    neatm_genome *g = neatm_genome_read(in, status);
    fclose(in);
    if (!g)
        neatm_status_in_file(status, path);
    return g;
}

int neatm_team_load(const char *path, neatm_genome **team, int max, neatm_status *status)
{
    FILE *in = neatm_fopen_regular(path, status);
    if (!in) {
        neatm_status_in_file(status, path);
        return -1;
    }
    int n = 0, c, failed = 0;
    while (!failed && (c = fgetc(in)) != EOF) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
            continue;
        ungetc(c, in);
        if (n == max) {
            failed = neatm_error(status, "more than %d genomes", max);
        } else if (!(team[n] = neatm_genome_read(in, status))) {
            /* The first as neatm_genome_load says it: a lone genome is a team of one. */
            if (n)
                neatm_status_prefix(status, "genome %d of the team: ", n + 1);
            failed = -1;
        } else {
            n++;
        }
    }
    fclose(in);
    if (!failed && n == 0)
        failed = neatm_error(status, "no genome in it");
    if (failed) {
        neatm_status_in_file(status, path);
        while (n > 0)
            neatm_genome_destroy(team[--n]);
        return -1;
    }
    return n;
}
