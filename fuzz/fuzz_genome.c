/* libFuzzer harness: the genome reader on arbitrary bytes (see reseal.h: odd first byte, the
 * checksums are made right, so the fuzzer reaches the whole-genome check). Whatever the
 * reader accepts must hold every invariant the library relies on, or the harness aborts: it
 * passes neatm_genome_check, writes and reads back to the same bytes, compiles, and activates
 * with buffers of exactly its stated sizes (ASan catches one value too far) to outputs in
 * [0, 1], while buffers of other sizes are refused; a gathering genome with two outputs drives
 * the simulator's controller with exactly its sensor values. */
#include "neatm/neatm.h"
#include "reseal.h"
#include "task_gathering.h"

#include <stdarg.h>

static void broken(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "fuzz_genome: accepted genome breaks an invariant: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    abort();
}

static char *written(const neatm_genome *g, size_t *len)
{
    char *text = NULL;
    FILE *mem = open_memstream(&text, len);
    if (!mem || neatm_genome_write(g, mem) || fclose(mem))
        broken("cannot be written");
    return text;
}

static void round_trips(const neatm_genome *g)
{
    neatm_status err = {0};
    size_t len, len2;
    char *text = written(g, &len);
    FILE *in = fmemopen(text, len, "r");
    neatm_genome *back = neatm_genome_read(in, &err);
    fclose(in);
    if (!back)
        broken("written, it does not read back: %s", err.message);
    char *again = written(back, &len2);
    if (len != len2 || memcmp(text, again, len) != 0)
        broken("written and read back, it writes other bytes");
    free(text);
    free(again);
    neatm_genome_destroy(back);
}

/* Exactly n doubles on the heap, so that ASan sees any access past them. */
static double *exactly(int n, double fill)
{
    double *v = malloc((size_t)(n ? n : 1) * sizeof *v);
    for (int i = 0; i < n; i++)
        v[i] = fill + 0.1 * (i % 10);
    return v;
}

static void activates(const neatm_genome *g)
{
    int n_in = neatm_genome_count_nodes(g, NEATM_NODE_INPUT);
    int n_out = neatm_genome_count_nodes(g, NEATM_NODE_OUTPUT);
    neatm_network *net = neatm_network_compile(g, 4.9);
    if (neatm_network_inputs(net) != n_in || neatm_network_outputs(net) != n_out)
        broken("compiled to %d inputs and %d outputs, not %d and %d", neatm_network_inputs(net),
               neatm_network_outputs(net), n_in, n_out);
    double *in = exactly(n_in, 0.05), *out = exactly(n_out, -1.0);
    if (neatm_network_activate(net, in, n_in, out, n_out))
        broken("activation refused its own sizes");
    for (int o = 0; o < n_out; o++)
        if (out[o] < 0.0 || out[o] > 1.0)
            broken("output %d is %g, outside [0, 1]", o, out[o]);
    if (neatm_network_activate(net, in, n_in + 1, out, n_out) != -1 ||
        neatm_network_activate(net, in, n_in, out, n_out + 1) != -1)
        broken("activation took buffers of the wrong size");
    free(in);
    free(out);

    /* The simulator gives a controller one value per cone sensor, then the ground sensor. */
    int n_sensors = neatm_genome_morphology(g).n_sensors;
    if (n_sensors > 0 && neatm_replay_check(NULL, g, NULL) == 0) {
        if (n_in != n_sensors + 1)
            broken("a body of %d sensors drives %d inputs", n_sensors, n_in);
        gathering_team team;
        team.net = net;
        double *sensors = exactly(n_sensors + 1, 0.3), *motors = exactly(2, 0.5);
        gathering_controller(&team, 0, sensors, n_sensors + 1, motors);
        free(sensors);
        free(motors);
    }
    neatm_network_destroy(net);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t len;
    char *text = resealed(data, size, 1, &len);
    FILE *in = fmemopen(text, len ? len : 1, "r");
    if (!in) {
        free(text);
        return 0;
    }
    neatm_status err = {0};
    neatm_genome *g = neatm_genome_read(in, &err);
    fclose(in);
    free(text);
    if (g) {
        if (neatm_genome_check(g, 0, 0, &err))
            broken("%s", err.message);
        round_trips(g);
        activates(g);
        neatm_genome_destroy(g);
    }
    return 0;
}
