/* neatm inspect: a genome in words, as Graphviz, or its body drawn. */
#include "cli.h"

#include <stdlib.h>

static const char usage_inspect[] =
    "usage: neatm inspect GENOME [--dot] [--svg FILE] [--role K]\n"
    "\n"
    "Prints a genome's network and, for gathering genomes, its body in words; a team's file\n"
    "(the champion.genome of a run with team.roles above 1) each role's in turn, or with\n"
    "--role K role K's alone, which --dot and --svg need for a team. --dot prints\n"
    "the network as a Graphviz digraph instead (bias and inputs in one column, a gathering\n"
    "genome's outputs named as the wheels they drive, disabled links grey and dashed, line\n"
    "width by |weight|; render it with `dot -Tsvg`); --svg FILE draws the robot body with\n"
    "its sensor cones to a stated scale, each type's FOV and range written (heading up).\n";

static int draw_body(FILE *out, void *ctx)
{
    return neatm_morphology_svg(ctx, out);
}

/* A team's file (one genome or several) into team: how many, or -1 having said why. */
static int load_team_or_complain(const char *path, neatm_genome **team)
{
    neatm_status status = {0};
    int n = neatm_team_load(path, team, NEATM_MAX_BODIES, &status);
    if (n < 0)
        cli_complain("inspect", &status); /* the status names the file */
    return n;
}

static void destroy_team(neatm_genome **team, int n)
{
    for (int k = 0; k < n; k++)
        neatm_genome_destroy(team[k]);
}

/* inspect of a team's file without --role: each role's description in turn. */
static int describe_team(neatm_genome **team, int n)
{
    int rc = 0;
    for (int k = 0; k < n && rc == 0; k++) {
        printf("%srole %d of %d:\n", k ? "\n" : "", k, n);
        rc = neatm_genome_describe(team[k], stdout) ? 1 : 0;
    }
    return rc;
}

/* The genome to inspect: the file's only one, or --role K's of a team. NULL (having said
 * why, *rc set) when there is none, or when a team was described role by role instead. */
static neatm_genome *genome_to_inspect(const char *path, const cli_unsigned *role, int pictures,
                                       int *rc)
{
    neatm_genome *team[NEATM_MAX_BODIES];
    int n = load_team_or_complain(path, team);
    *rc = EXIT_USAGE;
    if (n < 0)
        return NULL;
    if (role->given && role->value >= (unsigned long long)n) {
        fprintf(stderr, "neatm inspect: %s holds %d genome%s: no role %llu\n", path, n,
                n == 1 ? "" : "s", role->value);
        destroy_team(team, n);
        return NULL;
    }
    if (n > 1 && !role->given && pictures) {
        fprintf(stderr, "neatm inspect: %s is a team of %d roles: --dot and --svg need --role "
                        "K\n", path, n);
        destroy_team(team, n);
        return NULL;
    }
    if (n > 1 && !role->given) {
        *rc = describe_team(team, n);
        destroy_team(team, n);
        return NULL;
    }
    int k = (int)role->value;
    neatm_genome *g = team[k];
    team[k] = NULL;
    destroy_team(team, n);
    return g;
}

static int run_inspect(int argc, char **argv)
{
    const char *path = NULL, *svg = NULL;
    int dot = 0;
    cli_unsigned role = {0, NEATM_MAX_BODIES - 1, 0};
    cli_args a = {0};
    const cli_option options[] = {{"--dot", CLI_FLAG, NULL, &dot, NULL, 0, 0},
                                  {"--svg", CLI_TEXT, "a file", &svg, NULL, 0, 0},
                                  {"--role", CLI_UNSIGNED, "a role number", &role, NULL, 0, 0}};
    int parsed = cli_parse("inspect", usage_inspect, options, 3, "GENOME", 1, 1, argc, argv, &a);
    path = a.positional[0];
    cli_free(&a);
    if (parsed >= 0)
        return parsed;
    int rc = 0;
    neatm_genome *g = genome_to_inspect(path, &role, svg || dot, &rc);
    if (!g)
        return rc;
    rc = 0;
    if (svg) {
        if (neatm_genome_morphology(g).n_sensors == 0) {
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
