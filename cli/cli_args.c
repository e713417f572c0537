/* The one argument parser of the neatm subcommands, and the helpers they share. */
#include "cli.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int usage_error(const char *command, const char *fmt, const char *arg)
{
    fprintf(stderr, "neatm %s: ", command);
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (see 'neatm %s --help')\n", command);
    return EXIT_USAGE;
}

int cli_complain(const char *command, const neatm_status *status)
{
    fprintf(stderr, "neatm %s: ", command);
    neatm_status_print(status, stderr);
    return cli_exit_of_status(status->code);
}

static void *grown(void *p, size_t bytes)
{
    p = realloc(p, bytes);
    if (!p) {
        fputs("neatm: out of memory\n", stderr);
        exit(EXIT_OUT_OF_MEMORY);
    }
    return p;
}

/* cli_parse sizes the lists for every argument at once: no realloc an override. */
static void add_override(cli_args *a, const char *text)
{
    a->overrides[a->n_overrides++] = text;
}

static void add_keyed_override(cli_args *a, const char *key, const char *value)
{
    size_t n = strlen(key) + strlen(value) + 2;
    char *s = grown(NULL, n);
    snprintf(s, n, "%s=%s", key, value);
    a->owned[a->n_owned++] = s;
    add_override(a, s);
}

void cli_free(cli_args *a)
{
    for (int i = 0; i < a->n_owned; i++)
        free(a->owned[i]);
    free(a->owned);
    free(a->overrides);
    memset(a, 0, sizeof *a);
}

/* Take option o's value: 0, or the exit status of a refusal. */
static int take_value(const char *command, const cli_option *o, const char *value, cli_args *a)
{
    char *end;
    switch (o->kind) {
    case CLI_TEXT:
        if (!value[0]) {
            char need[128];
            snprintf(need, sizeof need, "%%s needs %s (got an empty one)", o->value);
            return usage_error(command, need, o->name);
        }
        *(const char **)o->target = value;
        return 0;
    case CLI_COUNT: {
        errno = 0;
        long long v = strtoll(value, &end, 10);
        if (!value[0] || *end || errno || v < o->lo || v > o->hi) {
            fprintf(stderr, "neatm %s: %s expects an integer from %lld to %lld, got '%s'\n",
                    command, o->name, o->lo, o->hi, value);
            return EXIT_USAGE;
        }
        *(long long *)o->target = v;
        return 0;
    }
    case CLI_UNSIGNED: {
        cli_unsigned *u = o->target;
        errno = 0;
        unsigned long long v = strtoull(value, &end, 10);
        /* Digits only: strtoull would take "-1" as 2^64 - 1. */
        if (*value < '0' || *value > '9' || *end || errno == ERANGE || v > u->max) {
            fprintf(stderr, "neatm %s: %s expects an integer from 0 to %llu, got '%s'\n",
                    command, o->name, u->max, value);
            return EXIT_USAGE;
        }
        u->value = v;
        u->given = 1;
        return 0;
    }
    case CLI_SET:
        add_override(a, value);
        return 0;
    case CLI_KEY:
        add_keyed_override(a, o->key, value);
        return 0;
    case CLI_FLAG:
    default:
        *(int *)o->target = 1;
        return 0;
    }
}

/* An unknown option, with the closest of the command's own as spec keys get one. */
static int unknown_option(const char *command, const cli_option *options, int n_options,
                          const char *arg)
{
    const char *names[64];
    int n = 0;
    for (int k = 0; k < n_options && n < 64; k++)
        names[n++] = options[k].name;
    const char *close = neatm_closest_name(arg, names, n);
    if (!close)
        return usage_error(command, "unknown option '%s'", arg);
    char fmt[160];
    snprintf(fmt, sizeof fmt, "unknown option '%%s' (did you mean '%s'?)", close);
    return usage_error(command, fmt, arg);
}

int cli_parse(const char *command, const char *usage, const cli_option *options, int n_options,
              const char *positional, int min_positional, int max_positional, int argc,
              char **argv, cli_args *a)
{
    /* At most one override an argument (a --set takes two). */
    a->overrides = grown(a->overrides, (size_t)(a->n_overrides + argc + 1) * sizeof(char *));
    a->owned = grown(a->owned, (size_t)(a->n_owned + argc + 1) * sizeof(char *));
    for (int i = 0; i < argc; i++) {
        const char *arg = argv[i];
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
            fputs(usage, stdout);
            return 0;
        }
        const cli_option *o = NULL;
        for (int k = 0; k < n_options && !o; k++)
            if (!strcmp(arg, options[k].name))
                o = &options[k];
        if (o && o->kind == CLI_FLAG) {
            take_value(command, o, NULL, a);
        } else if (o) {
            if (i + 1 >= argc) {
                char need[96];
                snprintf(need, sizeof need, "%%s needs %s", o->value);
                return usage_error(command, need, arg);
            }
            int rc = take_value(command, o, argv[++i], a);
            if (rc)
                return rc;
        } else if (arg[0] == '-' && arg[1] != '\0') {
            return unknown_option(command, options, n_options, arg);
        } else if (a->n_positional < max_positional) {
            a->positional[a->n_positional++] = arg;
        } else {
            return usage_error(command, "unexpected argument '%s'", arg);
        }
    }
    if (a->n_positional < min_positional)
        return usage_error(command, "missing %s", positional);
    return -1;
}

int load_spec(const char *path, const cli_args *a, neatm_spec *spec)
{
    neatm_diag diag = {0};
    if (neatm_spec_load(path, a->overrides, a->n_overrides, spec, &diag) == 0)
        return 0;
    neatm_diag_print(&diag, stderr);
    int errors = diag.count + diag.omitted;
    fprintf(stderr, "%d error%s in %s\n", errors, errors == 1 ? "" : "s", path);
    neatm_diag_free(&diag);
    return -1;
}

neatm_genome *load_genome_or_complain(const char *command, const char *path)
{
    neatm_status status = {0};
    neatm_genome *g = neatm_genome_load(path, &status);
    if (!g)
        cli_complain(command, &status); /* the status names the file */
    return g;
}

int write_file_atomically(const char *path, int (*draw)(FILE *, void *), void *ctx)
{
    char tmp[4200];
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    FILE *out = fopen(tmp, "w");
    if (!out) {
        fprintf(stderr, "neatm: cannot write %s\n", path);
        return -1;
    }
    int rc = draw(out, ctx);
    rc |= fclose(out) != 0;
    if (rc == 0)
        rc = rename(tmp, path) != 0;
    if (rc) {
        remove(tmp);
        fprintf(stderr, "neatm: could not write %s\n", path);
    }
    return rc ? -1 : 0;
}

/* DIR/spec.resolved.yaml for a genome at DIR/METHOD/run-NN/FILE, if it exists; newly
 * allocated, or NULL. */
char *cli_results_folder_spec(const char *genome_path)
{
    size_t n = strlen(genome_path);
    char *path = malloc(n + sizeof "/../../spec.resolved.yaml");
    if (!path)
        return NULL;
    strcpy(path, genome_path);
    char *slash = strrchr(path, '/');
    if (slash)
        strcpy(slash, "/../../spec.resolved.yaml");
    else
        strcpy(path, "../../spec.resolved.yaml");
    if (access(path, R_OK) != 0) {
        free(path);
        return NULL;
    }
    return path;
}
