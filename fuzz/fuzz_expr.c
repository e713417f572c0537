/* libFuzzer harness: the value syntax (numbers with pi, degrees and arithmetic, distributions)
 * on arbitrary text, directly and through --set KEY=VALUE, the command line's way in. */
#include "neatm/neatm.h"
#include "spec_internal.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char base_spec[64];

static void remove_base_spec(void)
{
    remove(base_spec);
}

/* The spec the overrides apply to: empty, every key at its default. */
static const char *base_spec_path(void)
{
    if (!base_spec[0]) {
        snprintf(base_spec, sizeof base_spec, "/tmp/neatm-fuzz-expr-%ld.spec", (long)getpid());
        FILE *f = fopen(base_spec, "w");
        if (f)
            fclose(f);
        atexit(remove_base_spec);
    }
    return base_spec;
}

static char *joined(const char *key, const char *value)
{
    size_t n = strlen(key) + strlen(value) + 2;
    char *s = malloc(n);
    snprintf(s, n, "%s=%s", key, value);
    return s;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* A C string, as argv gives one: the bytes up to the first NUL. */
    char *text = malloc(size + 1);
    memcpy(text, data, size);
    text[size] = '\0';
    double v;
    neatm_dist dist;
    neatm_status err = {0};
    spec_parse_number(text, &v, &err);
    spec_parse_dist(text, &dist, &err);

    /* A number, an integer and a distribution key: each reads the value its own way. */
    char *set[] = {joined("neat.slope", text), joined("runs", text),
                   joined("neat.weight_init", text)};
    neatm_spec spec;
    neatm_diag diag = {0};
    if (neatm_spec_load(base_spec_path(), (const char *const *)set, 3, &spec, &diag) == 0) {
        FILE *out = fopen("/dev/null", "w");
        neatm_spec_write(&spec, out); /* what loads must also print */
        fclose(out);
    }
    neatm_diag_free(&diag);
    for (int i = 0; i < 3; i++)
        free(set[i]);
    free(text);
    return 0;
}
