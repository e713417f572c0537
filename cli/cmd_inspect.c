/* neatm inspect: a genome in words, as Graphviz, or its body drawn. */
#include "cli.h"

#include <stdlib.h>

static const char usage_inspect[] =
    "usage: neatm inspect GENOME [--dot] [--svg FILE]\n"
    "\n"
    "Prints a genome's network and, for gathering genomes, its body in words. --dot prints\n"
    "the network as a Graphviz digraph instead (bias and inputs in one column, a gathering\n"
    "genome's outputs named as the wheels they drive, disabled links grey and dashed, line\n"
    "width by |weight|; render it with `dot -Tsvg`); --svg FILE draws the robot body with\n"
    "its sensor cones to a stated scale, each type's FOV and range written (heading up).\n";

static int draw_body(FILE *out, void *ctx)
{
    return neatm_morphology_svg(ctx, out);
}

static int run_inspect(int argc, char **argv)
{
    const char *path = NULL, *svg = NULL;
    int dot = 0;
    cli_args a = {0};
    const cli_option options[] = {{"--dot", CLI_FLAG, NULL, &dot, NULL, 0, 0},
                                  {"--svg", CLI_TEXT, "a file", &svg, NULL, 0, 0}};
    int parsed = cli_parse("inspect", usage_inspect, options, 2, "GENOME", 1, 1, argc, argv, &a);
    path = a.positional[0];
    cli_free(&a);
    if (parsed >= 0)
        return parsed;
    neatm_genome *g = load_genome_or_complain("inspect", path);
    if (!g)
        return EXIT_USAGE;
    int rc = 0;
    if (svg) {
        if (g->n_sensors == 0) {
            fprintf(stderr, "neatm inspect: %s has no body to draw\n", path);
            rc = EXIT_USAGE;
        } else {
            neatm_morphology body = neatm_genome_morphology(g);
            rc = write_file_atomically(svg, draw_body, &body) ? 1 : 0;
        }
    }
    if (rc == 0 && !svg)
        rc = (dot ? neatm_genome_dot(g, stdout) : neatm_genome_describe(g, stdout)) ? 1 : 0;
    else if (rc == 0 && dot)
        rc = neatm_genome_dot(g, stdout) ? 1 : 0;
    neatm_genome_destroy(g);
    return rc;
}

const cli_command cmd_inspect = {"inspect", usage_inspect, run_inspect};
