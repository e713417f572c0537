#include "helpers.h"
#include "neat_internal.h"

#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int run_suite(Suite *s)
{
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

char *make_temp_dir(void)
{
    char tmpl[] = "/tmp/neatm-test-XXXXXX";
    char *dir = mkdtemp(tmpl);
    ck_assert_ptr_nonnull(dir);
    char *copy = malloc(strlen(dir) + 1);
    strcpy(copy, dir);
    return copy;
}

static int remove_entry(const char *path, const struct stat *st, int kind, struct FTW *ftw)
{
    (void)st;
    (void)kind;
    (void)ftw;
    return remove(path);
}

void remove_tree(const char *dir)
{
    nftw(dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}

char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *buf = malloc((size_t)n + 1);
    size_t got = fread(buf, 1, (size_t)n, f);
    buf[got] = '\0';
    fclose(f);
    return buf;
}

char *without_timing_columns(const char *csv)
{
    char *out = malloc(strlen(csv) + 1), *w = out;
    for (const char *line = csv; *line;) {
        const char *end = strchr(line, '\n');
        if (!end)
            end = line + strlen(line);
        const char *cut = end;
        for (int commas = 0; cut > line && commas < 2;)
            commas += *--cut == ',';
        memcpy(w, line, (size_t)(cut - line));
        w += cut - line;
        *w++ = '\n';
        line = *end ? end + 1 : end;
    }
    *w = '\0';
    return out;
}

void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    fclose(f);
}

neatm_genome *bare_genome(int n_in, int n_out)
{
    neatm_genome *g = neatm_genome_create();
    neatm_genome_add_node(g, 0, NEATM_NODE_BIAS);
    for (int i = 1; i <= n_in; i++)
        neatm_genome_add_node(g, i, NEATM_NODE_INPUT);
    for (int o = 0; o < n_out; o++)
        neatm_genome_add_node(g, n_in + 1 + o, NEATM_NODE_OUTPUT);
    return g;
}

neatm_spec tiny_gathering_spec(int population, int epochs, int steps)
{
    neatm_spec spec = neatm_gathering_spec();
    neatm_gathering_params *p = neatm_gathering_edit(&spec);
    spec.n_methods = 2;
    spec.methods[0] = NEATM_METHOD_NEATM;
    spec.methods[1] = NEATM_METHOD_NEAT;
    spec.stop_when_solved = 0;
    p->epochs = epochs;
    p->sim.steps = steps;
    p->sim.blocks[0] = 6;
    p->sim.blocks[1] = 2;
    p->sim.blocks[2] = 0;
    spec.neat.population = population;
    spec.neat.bias = NEATM_BIAS_FIXED;
    return spec;
}

neatm_neat_def small_def(void)
{
    neatm_neat_def def = neatm_default_neat_def();
    def.n_inputs = 2;
    def.n_outputs = 1;
    return def;
}

char *population_text(const neatm_population *pop)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    ck_assert_int_eq(neat_population_write(pop, f), 0);
    fclose(f);
    return text;
}

int same_genes(const neatm_genome *a, const neatm_genome *b)
{
    if (a->n_conns != b->n_conns || a->n_nodes != b->n_nodes)
        return 0;
    for (int i = 0; i < a->n_conns; i++)
        if (a->innov[i] != b->innov[i] || a->weight[i] != b->weight[i] ||
            a->enabled[i] != b->enabled[i])
            return 0;
    return 1;
}

char *text_of(const neatm_genome *g, int version)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    int rc = version ? neatm_genome_write_version(g, version, f) : neatm_genome_write(g, f);
    fclose(f);
    if (rc) {
        free(text);
        return NULL;
    }
    return text;
}

const char *status_text(const neatm_status *status)
{
    static char text[NEATM_STATUS_FILE_SIZE + NEATM_STATUS_MESSAGE_SIZE + 32];
    return neatm_status_format(status, text, sizeof text);
}
