/* A program of your own that runs the task of own_task.c with the whole harness through the
 * public API alone: checkpoints and --resume, the results folder and its summary, and replay
 * (the neatm command does all of it with own_task.so as a plugin; this shows the API).
 *
 *   own_task run SPEC OUT [--resume] [--crash-after N]
 *   own_task summarize OUT
 *   own_task replay OUT/neat/run-00/champion.genome
 *
 * --crash-after N kills the process (SIGKILL) after generation N has been checkpointed, for
 * testing --resume. Build: cc own_task_program.c own_task.c $(pkg-config --cflags --libs neatm). */
#include <neatm/neatm.h>

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct crash {
    int after; /* generations, -1: never */
} crash;

static void progress(void *ctx, const neatm_progress *p)
{
    const crash *c = ctx;
    printf("%s/run-%02d generation %d best %.6g%s\n", p->method, p->run, p->generation,
           p->best_fitness, p->solved ? " solved" : "");
    fflush(stdout);
    if (c->after >= 0 && p->generation + 1 >= c->after && !p->run_finished)
        raise(SIGKILL); /* as a crash would: the checkpoint of this generation is on disk */
}

static int run(int argc, char **argv)
{
    const char *spec_path = argv[0], *out_dir = argv[1];
    crash c = {-1};
    int resume = 0;
    for (int i = 2; i < argc; i++) {
        if (!strcmp(argv[i], "--resume"))
            resume = 1;
        else if (!strcmp(argv[i], "--crash-after") && i + 1 < argc)
            c.after = atoi(argv[++i]);
        else
            return fprintf(stderr, "own_task: unknown option '%s'\n", argv[i]), 2;
    }
    neatm_spec spec;
    neatm_diag diag = {0};
    if (neatm_spec_load(spec_path, NULL, 0, &spec, &diag)) {
        neatm_diag_print(&diag, stderr);
        neatm_diag_free(&diag);
        return 2;
    }
    neatm_status status = {0};
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = out_dir;
    opt.progress = progress;
    opt.progress_ctx = &c;
    opt.resume = resume;
    opt.status = &status;
    int rc = neatm_experiment_run(&spec, &opt);
    if (rc != NEATM_STATUS_OK)
        fprintf(stderr, "own_task: %s\n", status.message);
    return rc;
}

static int summarize(const char *dir)
{
    neatm_spec spec;
    neatm_diag diag = {0};
    if (neatm_experiment_spec(dir, &spec, &diag)) {
        neatm_diag_print(&diag, stderr);
        neatm_diag_free(&diag);
        return 2;
    }
    neatm_status status = {0};
    if (neatm_experiment_summarize(&spec, dir, neatm_spec_threads(&spec), stderr, &status))
        return fprintf(stderr, "own_task: %s\n", status.message), 1;
    printf("%s/summary.json\n", dir);
    return 0;
}

/* GENOME in DIR/METHOD/run-NN/: the spec from DIR/spec.resolved.yaml. */
static int replay(const char *genome_path)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/../../", genome_path);
    if (strrchr(genome_path, '/'))
        snprintf(dir, sizeof dir, "%.*s/../..", (int)(strrchr(genome_path, '/') - genome_path),
                 genome_path);
    neatm_spec spec;
    neatm_diag diag = {0};
    neatm_status status = {0};
    if (neatm_experiment_spec(dir, &spec, &diag)) {
        neatm_diag_print(&diag, stderr);
        neatm_diag_free(&diag);
        return 2;
    }
    neatm_genome *g = neatm_genome_load(genome_path, &status);
    if (!g) {
        fprintf(stderr, "own_task: ");
        neatm_status_print(&status, stderr); /* it names the file */
        return 2;
    }
    double fitness = spec.task->replay(neatm_spec_params_const(&spec), &spec, g, 0, 0, stdout,
                                       &status);
    double recorded = neatm_genome_fitness(g);
    int same = fitness == recorded;
    printf("recorded fitness %.17g: %s\n", recorded, same ? "the same" : "different");
    neatm_genome_destroy(g);
    return same ? 0 : 4;
}

int main(int argc, char **argv)
{
    neatm_status status = {0};
    if (neatm_plugin_init(&status)) {
        fprintf(stderr, "own_task: %s\n", status.message);
        return 1;
    }
    if (argc >= 4 && !strcmp(argv[1], "run"))
        return run(argc - 2, argv + 2);
    if (argc == 3 && !strcmp(argv[1], "summarize"))
        return summarize(argv[2]);
    if (argc == 3 && !strcmp(argv[1], "replay"))
        return replay(argv[2]);
    fprintf(stderr, "usage: own_task run SPEC OUT [--resume] [--crash-after N]\n"
                    "       own_task summarize OUT\n"
                    "       own_task replay GENOME\n");
    return 2;
}
