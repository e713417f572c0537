/* neatm replay: a genome re-evaluated as its run evaluated it, with pictures for gathering. */
#include "cli.h"

#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char usage_replay[] =
    "usage: neatm replay GENOME [--spec SPEC] [--seed N] [--generation G] [--svg FILE]\n"
    "                    [--html FILE]\n"
    "\n"
    "Re-evaluates a gathering genome over the spec's epochs and prints its fitness (a genome\n"
    "of another task, a plugin's too, through its task's replay hook, without pictures; a\n"
    "task without one is refused: nothing would check the recorded fitness). SPEC\n"
    "defaults to the spec.resolved.yaml of the results folder the genome is in. The\n"
    "layouts are those of generation G of the run with seed N; both default to what the\n"
    "run.txt beside the genome records (the generation the champion was found in), so the\n"
    "fitness equals the one the run recorded. --svg FILE draws the end of the first\n"
    "lifetime under a title naming genome, generation, lifetime and seed, with a legend.\n"
    "--html FILE writes one self-contained page (it works offline) that animates the\n"
    "lifetimes, one at a time by choice, with play, pause, speed, scrubbing, a legend, and\n"
    "sensor cones (every robot's outlined, or one robot's filled) and trails on demand;\n"
    "FILE#paused&cones&robot=R&trails&lifetime=K&step=S opens it at that view. Exits 4 if\n"
    "the fitness is not the recorded one.\n"
    "With team.roles above 1 GENOME is a team's file (one genome per role, role 0 first,\n"
    "each carrying the team's fitness): the team is replayed, robot i driven by role\n"
    "i % roles, and drawn with its role's body.\n";

/* The seed and generation the run.txt beside the genome records, if there is one. Returns -1
 * (having said why) if there is one that does not verify. */
static int recorded_origin(const char *genome_path, uint64_t *seed, int *generation)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", genome_path);
    char *slash = strrchr(dir, '/');
    if (slash)
        slash[1] = '\0';
    else
        dir[0] = '\0';
    char path[4200], why[NEATM_STATUS_FILE_SIZE + NEATM_STATUS_MESSAGE_SIZE + 32];
    snprintf(path, sizeof path, "%srun.txt", dir);
    neatm_status status = {0};
    if (neatm_run_origin(path, seed, generation, &status) >= 0)
        return 0;
    fprintf(stderr, "neatm replay: %s (or give --seed and --generation)\n",
            neatm_status_format(&status, why, sizeof why));
    return -1;
}

typedef struct replay_job {
    const neatm_spec *spec;
    const neatm_genome *genome;
    const char *path;
    char source[4200]; /* whose genome it is, for the pictures' titles (genome_source) */
    uint64_t seed;
    int generation;
    neatm_replay_result result;
    int rc;
    neatm_status why; /* why the replay or a picture was refused */
} replay_job;

/* Whose genome it is, for the replay page's title: "NEAT-M, run 3" for a genome in
 * METHOD/run-03/ of a results folder, else its path as given. */
static void genome_source(const char *path, char *out, size_t size)
{
    snprintf(out, size, "%s", path);
    const char *file = strrchr(path, '/');
    if (!file)
        return;
    const char *run = file;
    while (run > path && run[-1] != '/')
        run--;
    const char *method = run > path ? run - 1 : run;
    while (method > path && method[-1] != '/')
        method--;
    int n, end = 0;
    if (run == method || sscanf(run, "run-%d/%n", &n, &end) != 1 || run + end != file + 1)
        return;
    int len = (int)(run - 1 - method);
    if (len == 5 && !strncmp(method, "neatm", 5))
        snprintf(out, size, "NEAT-M, run %d", n);
    else if (len == 4 && !strncmp(method, "neat", 4))
        snprintf(out, size, "NEAT, run %d", n);
    else
        snprintf(out, size, "%.*s, run %d", len, method, n);
}

/* The replay, and with out its picture under a title naming the genome. */
static int draw_replay(FILE *out, void *ctx)
{
    replay_job *job = ctx;
    job->rc = neatm_replay(job->spec, job->genome, job->seed, job->generation, &job->result, NULL,
                           &job->why);
    if (job->rc || !out)
        return job->rc;
    return neatm_replay_svg(job->spec, job->genome, job->seed, job->generation, job->source, out,
                            &job->why);
}

static int draw_html(FILE *out, void *ctx)
{
    replay_job *job = ctx;
    return neatm_replay_html(job->spec, job->genome, job->seed, job->generation, job->source, out,
                             &job->why);
}

/* The replay of a task other than gathering, through its replay hook: no pictures. */
static int replay_generic(const neatm_spec *spec, const char *genome_path, int pictures,
                          const unsigned long long *seed, const unsigned long long *generation)
{
    if (pictures) {
        fprintf(stderr, "neatm replay: --svg and --html draw gathering teams; task %s has "
                        "none\n", spec->task->name);
        return EXIT_USAGE;
    }
    neatm_genome *g = load_genome_or_complain("replay", genome_path);
    if (!g)
        return EXIT_USAGE;
    uint64_t run_seed = 0;
    int gen = 0;
    if ((!seed || !generation) && recorded_origin(genome_path, &run_seed, &gen)) {
        neatm_genome_destroy(g);
        return EXIT_USAGE;
    }
    if (seed)
        run_seed = (uint64_t)*seed;
    if (generation)
        gen = (int)*generation;
    neatm_status why = {0};
    double fitness = spec->task->replay(neatm_spec_params_const(spec), spec, g, run_seed, gen,
                                        stdout, &why);
    int rc = 0;
    if (fitness < 0) {
        fprintf(stderr, "neatm replay: %s cannot do task %s: %s\n", genome_path,
                spec->task->name, why.message);
        rc = EXIT_USAGE;
    } else {
        double recorded = neatm_genome_fitness(g);
        printf("recorded fitness %.17g: %s\n", recorded,
               recorded == fitness ? "the same" : "different");
        if (recorded != fitness) {
            fprintf(stderr, "neatm replay: the replay does not give the recorded fitness (a "
                            "different spec, seed or generation?)\n");
            rc = EXIT_REPLAY_DIFFERS;
        }
    }
    neatm_genome_destroy(g);
    return rc;
}

static void destroy_team(neatm_genome **team, int n)
{
    for (int k = 0; k < n; k++)
        neatm_genome_destroy(team[k]);
}

typedef struct team_replay_job {
    const neatm_spec *spec;
    const neatm_genome *const *team;
    int n;
    const char *path;
    char source[4200]; /* as replay_job's */
    uint64_t seed;
    int generation;
    neatm_replay_result result;
    neatm_status why;
    int rc;
} team_replay_job;

static int draw_team_replay(FILE *out, void *ctx)
{
    team_replay_job *job = ctx;
    job->rc = neatm_replay_team(job->spec, job->team, job->n, job->seed, job->generation,
                                &job->result, NULL, &job->why);
    if (job->rc || !out)
        return job->rc;
    return neatm_replay_team_svg(job->spec, job->team, job->n, job->seed, job->generation,
                                 job->source, out, &job->why);
}

static int draw_team_html(FILE *out, void *ctx)
{
    team_replay_job *job = ctx;
    return neatm_replay_team_html(job->spec, job->team, job->n, job->seed, job->generation,
                                  job->source, out, &job->why);
}

/* The replay of a heterogeneous team (team.roles above 1): its file holds one genome per
 * role, each carrying the team's fitness. */
static int replay_team(const neatm_spec *spec, const char *genome_path, const char *svg,
                       const char *html, const unsigned long long *seed,
                       const unsigned long long *generation)
{
    neatm_genome *team[NEATM_MAX_BODIES];
    neatm_status status = {0};
    int n = neatm_team_load(genome_path, team, NEATM_MAX_BODIES, &status);
    if (n < 0) {
        cli_complain("replay", &status); /* the status names the file */
        return EXIT_USAGE;
    }
    team_replay_job job;
    memset(&job, 0, sizeof job);
    job.spec = spec;
    job.team = (const neatm_genome *const *)team;
    job.n = n;
    job.path = genome_path;
    genome_source(genome_path, job.source, sizeof job.source);
    if ((!seed || !generation) && recorded_origin(genome_path, &job.seed, &job.generation)) {
        destroy_team(team, n);
        return EXIT_USAGE;
    }
    if (seed)
        job.seed = (uint64_t)*seed;
    if (generation)
        job.generation = (int)*generation;
    int rc = svg ? write_file_atomically(svg, draw_team_replay, &job)
                 : draw_team_replay(NULL, &job);
    if (rc == 0 && job.rc == 0 && html)
        rc = write_file_atomically(html, draw_team_html, &job);
    if (job.rc) {
        fprintf(stderr, "neatm replay: %s cannot drive this spec's team: %s\n", genome_path,
                job.why.message);
        destroy_team(team, n);
        return EXIT_USAGE;
    }
    const neatm_replay_result *r = &job.result;
    if (rc == 0) {
        printf("team of %d roles: fitness %.17g (raw %.6g of 120), task performance %.4g%%, "
               "over %d lifetimes (seed %llu, generation %d)\n",
               n, r->fitness, r->raw, r->task_performance, r->epochs,
               (unsigned long long)job.seed, job.generation);
        int listed = r->epochs < NEATM_MAX_REPLAY_EPOCHS ? r->epochs : NEATM_MAX_REPLAY_EPOCHS;
        for (int k = 0; k < listed; k++)
            printf("  lifetime %d: %.4g%% gathered in %d steps\n", k + 1,
                   r->epoch[k].task_performance, r->epoch[k].steps);
        double recorded = neatm_genome_fitness(team[0]);
        printf("recorded fitness %.17g: %s\n", recorded,
               recorded == r->fitness ? "the same" : "different");
        if (recorded != r->fitness) {
            fprintf(stderr, "neatm replay: the replay does not give the recorded fitness (a "
                            "different spec, seed or generation?)\n");
            rc = EXIT_REPLAY_DIFFERS;
        }
    }
    destroy_team(team, n);
    return rc;
}

static int run_replay(int argc, char **argv)
{
    cli_args a = {0};
    const char *spec_path = NULL, *svg = NULL, *html = NULL;
    cli_unsigned seed = {0, UINT64_MAX, 0}, generation = {0, INT_MAX, 0};
    const cli_option options[] = {
        {"--spec", CLI_TEXT, "a spec", &spec_path, NULL, 0, 0},
        {"--svg", CLI_TEXT, "a file", &svg, NULL, 0, 0},
        {"--html", CLI_TEXT, "a file", &html, NULL, 0, 0},
        {"--set", CLI_SET, "KEY=VALUE", NULL, NULL, 0, 0},
        {"--seed", CLI_UNSIGNED, "a value", &seed, NULL, 0, 0},
        {"--generation", CLI_UNSIGNED, "a value", &generation, NULL, 0, 0},
    };
    int parsed = cli_parse("replay", usage_replay, options, 6, "GENOME", 1, 1, argc, argv, &a);
    const char *genome_path = a.positional[0];
    if (parsed >= 0) {
        cli_free(&a);
        return parsed;
    }
    /* Without --spec, the spec its results folder was made with: DIR/METHOD/run-NN/GENOME
     * beside DIR/spec.resolved.yaml. */
    char *folder_spec = NULL;
    if (!spec_path) {
        folder_spec = cli_results_folder_spec(genome_path);
        if (!folder_spec) {
            cli_free(&a);
            return usage_error("replay", "%s", "needs --spec SPEC (no spec.resolved.yaml two "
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
    if (!spec.task->replay) {
        /* Exit 2, not 0: a replay exists to check the recorded fitness, and a script that
         * takes 0 for "checked" must not be told so. */
        fprintf(stderr, "neatm replay: %s: task %s has no replay hook, so there is nothing "
                        "to re-evaluate its genomes with (a task gets one in "
                        "neatm_task.replay)\n", genome_path, spec.task->name);
        return EXIT_USAGE;
    }
    if (!neatm_gathering_of(&spec))
        return replay_generic(&spec, genome_path, svg || html, seed.given ? &seed.value : NULL,
                              generation.given ? &generation.value : NULL);
    if (neatm_gathering_of(&spec)->roles > 1)
        return replay_team(&spec, genome_path, svg, html, seed.given ? &seed.value : NULL,
                           generation.given ? &generation.value : NULL);
    neatm_genome *g = load_genome_or_complain("replay", genome_path);
    if (!g)
        return EXIT_USAGE;
    neatm_status why = {0};
    if (neatm_replay_check(&spec, g, &why)) {
        fprintf(stderr, "neatm replay: %s cannot drive a gathering team: %s\n", genome_path,
                why.message);
        neatm_genome_destroy(g);
        return EXIT_USAGE;
    }
    uint64_t run_seed = 0;
    int gen = 0;
    if ((!seed.given || !generation.given) && recorded_origin(genome_path, &run_seed, &gen)) {
        neatm_genome_destroy(g);
        return EXIT_USAGE;
    }
    if (seed.given)
        run_seed = (uint64_t)seed.value;
    if (generation.given)
        gen = (int)generation.value;
    replay_job job = {&spec, g, genome_path, {0}, run_seed, gen, {0}, 0, {0}};
    genome_source(genome_path, job.source, sizeof job.source);
    int rc = svg ? write_file_atomically(svg, draw_replay, &job) : draw_replay(NULL, &job);
    if (rc == 0 && job.rc == 0 && html)
        rc = write_file_atomically(html, draw_html, &job);
    if (rc == 0 && job.rc == 0) {
        const neatm_replay_result *r = &job.result;
        printf("fitness %.17g (raw %.6g of 120), task performance %.4g%%, over %d lifetimes "
               "(seed %llu, generation %d)\n",
               r->fitness, r->raw, r->task_performance, r->epochs,
               (unsigned long long)run_seed, gen);
        int listed = r->epochs < NEATM_MAX_REPLAY_EPOCHS ? r->epochs : NEATM_MAX_REPLAY_EPOCHS;
        for (int k = 0; k < listed; k++)
            printf("  lifetime %d: %.4g%% gathered in %d steps\n", k + 1,
                   r->epoch[k].task_performance, r->epoch[k].steps);
        if (listed < r->epochs)
            printf("  (lifetimes %d to %d counted above, not listed)\n", listed + 1, r->epochs);
        double recorded = neatm_genome_fitness(g);
        printf("recorded fitness %.17g: %s\n", recorded,
               recorded == r->fitness ? "the same" : "different");
        if (recorded != r->fitness) {
            fprintf(stderr, "neatm replay: the replay does not give the recorded fitness (a "
                            "different spec, seed or generation?)\n");
            neatm_genome_destroy(g);
            return EXIT_REPLAY_DIFFERS;
        }
    }
    neatm_genome_destroy(g);
    if (job.rc)
        return cli_complain("replay", &job.why);
    return rc ? 1 : 0;
}

const cli_command cmd_replay = {"replay", usage_replay, run_replay};
