/* Re-evaluating a genome exactly as a run did: the same layouts, so the same fitness. */
#include "genome_internal.h"
#include "neatm/neatm.h"
#include "task_gathering.h"
#include "util.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int neatm_replay_check(const neatm_spec *spec, const neatm_genome *g, neatm_status *status)
{
    if (g->body.n_sensors == 0)
        return neatm_error(status, "it has no body: not a gathering genome");
    int outputs = task_gathering()->n_outputs;
    if (spec && spec->neat.recurrent)
        return neatm_genome_check_recurrent(g, 0, outputs, status);
    return neatm_genome_check(g, 0, outputs, status);
}

void gathering_replay_networks(const neatm_spec *spec, const neatm_genome *const *team, int n,
                               neatm_network **nets)
{
    for (int k = 0; k < n; k++)
        nets[k] = neatm_network_compile_for(&spec->neat, team[k]);
}

/* A replay picture's title, as the HTML page's: "SOURCE, generation G, lifetime 1 of E,
 * seed S" (without SOURCE for NULL). */
static void replay_title(char *out, size_t size, const char *source, int generation,
                         int epochs, uint64_t run_seed)
{
    snprintf(out, size, "%s%sgeneration %d, lifetime 1 of %d, seed %llu", source ? source : "",
             source ? ", " : "", generation, epochs, (unsigned long long)run_seed);
}

int neatm_replay(const neatm_spec *spec, const neatm_genome *g, uint64_t run_seed,
                 int generation, neatm_replay_result *out, FILE *svg, neatm_status *status)
{
    memset(out, 0, sizeof *out);
    if (!neatm_gathering_of(spec))
        return neatm_error(status, "the spec's task is not gathering");
    if (neatm_replay_check(spec, g, status))
        return -1;
    int drawn = 0;
    neatm_network *net;
    gathering_replay_networks(spec, &g, 1, &net);
    /* Every epoch counts, as in the run; only the first ones are kept in detail. */
    const neatm_gathering_params *params = neatm_gathering_of(spec);
    int epochs = params->epochs;
    double sum = 0.0, score = 0.0, raw = 0.0;
    for (int k = 0; k < epochs; k++) {
        neatm_world *end = NULL;
        gathering_seeds seeds = gathering_lifetime_seeds(params, run_seed, generation, k);
        neatm_fitness f =
            gathering_lifetime(&params->sim, g, net, seeds, svg && k == 0 ? &end : NULL, NULL);
        if (k < NEATM_MAX_REPLAY_EPOCHS)
            out->epoch[k] = f;
        sum += f.normalized;
        raw += f.raw;
        score += f.task_performance;
        if (end) {
            char title[128];
            replay_title(title, sizeof title, NULL, generation, epochs, run_seed);
            drawn = neatm_world_svg_titled(end, title, svg);
            neatm_world_destroy(end);
        }
    }
    neatm_network_destroy(net);
    if (drawn)
        return neatm_status_set(status, NEATM_STATUS_IO, "cannot write the picture: %s",
                                strerror(errno));
    /* The same sum in the same order as the population's evaluation: the same bits. */
    out->epochs = epochs;
    out->fitness = sum / epochs;
    out->raw = raw / epochs;
    out->task_performance = score / epochs;
    return 0;
}

int neatm_replay_team(const neatm_spec *spec, const neatm_genome *const *team, int n_roles,
                      uint64_t run_seed, int generation, neatm_replay_result *out, FILE *svg,
                      neatm_status *status)
{
    memset(out, 0, sizeof *out);
    const neatm_gathering_params *params = neatm_gathering_of(spec);
    if (!params)
        return neatm_error(status, "the spec's task is not gathering");
    if (n_roles != params->roles)
        return neatm_error(status, "a team of %d genomes, but the spec's team.roles is %d",
                           n_roles, params->roles);
    neatm_network *nets[NEATM_MAX_BODIES];
    for (int k = 0; k < n_roles; k++) {
        if (neatm_replay_check(spec, team[k], status)) {
            neatm_status_prefix(status, "role %d: ", k);
            return -1;
        }
    }
    gathering_replay_networks(spec, team, n_roles, nets);
    double sum = 0.0, score = 0.0, raw = 0.0;
    for (int e = 0; e < params->epochs; e++) {
        gathering_seeds seeds = gathering_lifetime_seeds(params, run_seed, generation, e);
        neatm_world *end = NULL;
        neatm_fitness f = gathering_team_lifetime(&params->sim, team, nets, n_roles, seeds,
                                                  svg && e == 0 ? &end : NULL, NULL);
        if (end) {
            char title[128];
            replay_title(title, sizeof title, NULL, generation, params->epochs, run_seed);
            neatm_world_svg_titled(end, title, svg);
            neatm_world_destroy(end);
        }
        if (e < NEATM_MAX_REPLAY_EPOCHS)
            out->epoch[e] = f;
        sum += f.normalized;
        raw += f.raw;
        score += f.task_performance;
    }
    for (int k = 0; k < n_roles; k++)
        neatm_network_destroy(nets[k]);
    out->epochs = params->epochs;
    out->fitness = sum / params->epochs;
    out->raw = raw / params->epochs;
    out->task_performance = score / params->epochs;
    return 0;
}

/* The first lifetime again, to its end, drawn under a title naming the source: a lone
 * genome as neatm_replay lives it, a team (as_team) as neatm_replay_team does. */
static int replay_picture(const neatm_spec *spec, const neatm_genome *const *team, int n,
                          int as_team, uint64_t run_seed, int generation, const char *source,
                          FILE *out, neatm_status *status)
{
    const neatm_gathering_params *params = neatm_gathering_of(spec);
    if (!params)
        return neatm_error(status, "the spec's task is not gathering");
    if (!out || n < 1 || n > NEATM_MAX_BODIES)
        return neatm_error(status, "no file to draw in, or %d genomes (1 to %d)", n,
                           NEATM_MAX_BODIES);
    if (as_team && n != params->roles)
        return neatm_error(status, "a team of %d genomes, but the spec's team.roles is %d", n,
                           params->roles);
    for (int k = 0; k < n; k++)
        if (neatm_replay_check(spec, team[k], status)) {
            if (as_team)
                neatm_status_prefix(status, "role %d: ", k);
            return -1;
        }
    neatm_network *nets[NEATM_MAX_BODIES];
    gathering_replay_networks(spec, team, n, nets);
    gathering_seeds seeds = gathering_lifetime_seeds(params, run_seed, generation, 0);
    neatm_world *end = NULL;
    if (as_team)
        gathering_team_lifetime(&params->sim, team, nets, n, seeds, &end, NULL);
    else
        gathering_lifetime(&params->sim, team[0], nets[0], seeds, &end, NULL);
    for (int k = 0; k < n; k++)
        neatm_network_destroy(nets[k]);
    if (!end) /* the spec's world: checked with the spec, so only a bug */
        return neatm_status_set(status, NEATM_STATUS_INTERNAL, "the lifetime's world was not made");
    /* The source may be a whole path: room for it beside the rest. */
    size_t size = (source ? strlen(source) : 0) + 128;
    char *title = malloc(size);
    int rc = -1;
    if (title) {
        replay_title(title, size, source, generation, params->epochs, run_seed);
        rc = neatm_world_svg_titled(end, title, out);
        free(title);
    }
    neatm_world_destroy(end);
    if (rc)
        return neatm_status_set(status, NEATM_STATUS_IO, "cannot write the picture: %s",
                                strerror(errno));
    return 0;
}

int neatm_replay_svg(const neatm_spec *spec, const neatm_genome *g, uint64_t run_seed,
                     int generation, const char *source, FILE *out, neatm_status *status)
{
    return replay_picture(spec, &g, 1, 0, run_seed, generation, source, out, status);
}

int neatm_replay_team_svg(const neatm_spec *spec, const neatm_genome *const *team, int n_roles,
                          uint64_t run_seed, int generation, const char *source, FILE *out,
                          neatm_status *status)
{
    return replay_picture(spec, team, n_roles, 1, run_seed, generation, source, out, status);
}
