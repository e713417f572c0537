/* neatm export: a gathering genome's controller as one C99 file for a robot's firmware. */
#include "cli.h"

#include <stdlib.h>

static const char usage_export[] =
    "usage: neatm export GENOME --c FILE [--spec SPEC]\n"
    "\n"
    "Writes the genome's controller as one dependency-free C99 file (it needs only <math.h>'s\n"
    "exp): a function neatm_controller(readings, outputs) from the sensor readings (the cone\n"
    "sensors in body order, then the ground sensor) to the left and right wheel commands in\n"
    "(0, 1), the network flattened into straight-line code, the body's sensor layout as\n"
    "constants and comments. Compiled without fused multiply-add (gcc -std=c99 is so) it gives\n"
    "the library's outputs bit for bit. SPEC gives the network's neat.slope; it defaults to\n"
    "the spec.resolved.yaml of the results folder the genome is in. A spec of recurrent\n"
    "networks (neat.recurrent) or another bias (neat.bias_value) is refused: the file is a\n"
    "feed-forward network with a bias of 1. The file is written under a temporary name and\n"
    "renamed: a failure leaves nothing.\n";

typedef struct export_job {
    const neatm_genome *genome;
    double slope;
    const char *source;
} export_job;

static int draw_export(FILE *out, void *ctx)
{
    const export_job *job = ctx;
    neatm_status status = {0};
    if (neatm_export_c(job->genome, job->slope, job->source, out, &status)) {
        fprintf(stderr, "neatm export: %s: %s\n", job->source, status.message);
        return -1;
    }
    return 0;
}

static int run_export(int argc, char **argv)
{
    cli_args a = {0};
    const char *c_file = NULL, *spec_path = NULL;
    const cli_option options[] = {
        {"--c", CLI_TEXT, "a file", &c_file, NULL, 0, 0},
        {"--spec", CLI_TEXT, "a spec", &spec_path, NULL, 0, 0},
    };
    int parsed = cli_parse("export", usage_export, options, 2, "GENOME", 1, 1, argc, argv, &a);
    const char *genome_path = a.positional[0];
    if (parsed >= 0) {
        cli_free(&a);
        return parsed;
    }
    if (!c_file) {
        cli_free(&a);
        return usage_error("export", "%s", "needs --c FILE (the C file to write)");
    }
    char *folder_spec = NULL;
    if (!spec_path) {
        folder_spec = cli_results_folder_spec(genome_path);
        if (!folder_spec) {
            cli_free(&a);
            return usage_error("export", "%s", "needs --spec SPEC (no spec.resolved.yaml two "
                                               "folders above the genome)");
        }
        spec_path = folder_spec;
    }
    neatm_spec spec;
    int bad_spec = load_spec(spec_path, &a, &spec);
    cli_free(&a);
    free(folder_spec);
    if (bad_spec)
        return EXIT_USAGE;
    /* The C file is the feed-forward network with a bias of 1: under another def it would
     * not drive the robot as the run did. */
    if (spec.neat.recurrent || spec.neat.bias_value != 1.0) {
        fprintf(stderr, "neatm export: %s: the spec's networks are %s; export writes "
                        "feed-forward controllers with a bias of 1 only\n", genome_path,
                spec.neat.recurrent ? "recurrent (neat.recurrent)"
                                    : "of another bias (neat.bias_value)");
        return EXIT_USAGE;
    }
    neatm_genome *g = load_genome_or_complain("export", genome_path);
    if (!g)
        return EXIT_USAGE;
    export_job job = {g, spec.neat.slope, genome_path};
    int rc = write_file_atomically(c_file, draw_export, &job) ? EXIT_USAGE : 0;
    neatm_genome_destroy(g);
    return rc;
}

const cli_command cmd_export = {"export", usage_export, run_export};
