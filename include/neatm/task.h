/* Tasks: what turns a genome into behaviour and a fitness. A task brings its own spec keys
 * and parameter struct, its network's inputs and outputs, the evaluation of one trial, and
 * the columns and summary fields it adds to a run's results. The runner, results,
 * checkpoints and `neatm summarize` work for any registered task; a spec picks one by name
 * (`task: NAME`). The library registers xor, gathering and the pole tasks; a program
 * registers its own with neatm_task_register() before it loads a spec, and a plugin (a
 * shared object, neatm_plugin_init below) registers its own into the neatm command
 * (examples/own_task.c is both). */
#ifndef NEATM_TASK_API_H
#define NEATM_TASK_API_H

#include "neatm/export.h"
#include "neatm/status.h"
#include "neatm/neat.h"
#include "neatm/spec.h"

#include <stddef.h>
#include <stdio.h>

/* How a spec key's value is read and written. */
typedef enum neatm_param_type {
    NEATM_PARAM_INT,             /* an int, within [min, max] */
    NEATM_PARAM_SEED,            /* a uint64_t */
    NEATM_PARAM_DOUBLE,          /* a double, within [min, max] */
    NEATM_PARAM_BOOL,            /* an int, 0 or 1 */
    NEATM_PARAM_ENUM,            /* an int, the index of one of names */
    NEATM_PARAM_DIST             /* a neatm_dist */
} neatm_param_type;

/* One spec key of a task: its dotted path (by convention "TASKNAME.key"), where it lives in
 * the task's parameter struct, its limits and its help text. */
typedef struct neatm_param {
    const char *path;
    neatm_param_type type;
    size_t offset;               /* into the task's parameter struct (offsetof) */
    double min, max;             /* for numbers */
    int min_open, max_open;      /* exclusive bounds */
    const char *const *names;    /* for enums, NULL-terminated */
    const char *help;
} neatm_param;

/* A problem found by a task's check of several keys: keys (NULL-terminated) are those
 * involved, the message points at the first the spec sets. */
typedef void (*neatm_spec_problem_fn)(void *ctx, const char *const *keys, const char *message);

/* A per-generation column of generations.csv; integer columns are written without a
 * fraction. */
typedef struct neatm_column {
    const char *name;
    int integer;
} neatm_column;

#define NEATM_MAX_TASK_COLUMNS 16
#define NEATM_MAX_TASKS 32

/* The version of the neatm_task struct this header declares: raised whenever a field is added
 * or changes its meaning. A task built against another header (a plugin built for another
 * neatm) is refused on registration, naming the size and version it has and those expected,
 * rather than read field by field from the wrong places. Version 2: replay and inspect say
 * why through a neatm_status (neatm/status.h), not an err buffer and its size. */
#define NEATM_TASK_VERSION 2
/* How every task struct begins: {NEATM_TASK_INIT, .name = "...", ...}. */
#define NEATM_TASK_INIT .struct_size = sizeof(neatm_task), .version = NEATM_TASK_VERSION

typedef struct neatm_task {
    /* The name stays the first field in every version, so that a refusal can name the task
     * and a foreign caller can read it at the struct's address. */
    const char *name;            /* what `task:` says: letters, digits and '_' */
    size_t struct_size;          /* sizeof(neatm_task) where it was built (NEATM_TASK_INIT) */
    int version;                 /* NEATM_TASK_VERSION where it was built */
    const char *help;

    /* Its parameters: a struct of params_size bytes (at most NEATM_TASK_PARAMS_SIZE) inside
     * the spec, its keys, their defaults, and (may be NULL) the checks across keys. */
    size_t params_size;
    const neatm_param *params;
    int n_params;
    void (*defaults)(void *params);
    void (*check)(const void *params, neatm_spec_problem_fn problem, void *ctx);

    int n_inputs, n_outputs;     /* of its networks, without a body */
    int has_body;                /* method neatm evolves sensor morphologies for it */
    /* May be NULL. Adjusts a method's NEAT definition (inputs, outputs and trials are set
     * already): e.g. the body, the trials per genome. */
    void (*configure)(const void *params, neatm_method method, neatm_neat_def *def);

    /* One trial of one genome; ctx is the task's parameter struct. Called from several
     * threads at once (see neatm_evaluate_fn). */
    neatm_evaluate_fn evaluate;

    /* May be empty/NULL: columns of its own in generations.csv (after the network and body
     * columns), filled once per generation from the evaluated population. */
    const neatm_column *columns;
    int n_columns;
    void (*generation_values)(const void *params, const neatm_population *pop, double *values);

    /* May be NULL: fields of its own in summary.json, each written as `  "key": value,\n`. */
    void (*summary_fields)(const void *params, const neatm_spec *spec, FILE *out);

    /* May be NULL: the solution test, tried by the runner on one genome a generation (as NEAT
     * tries one champion a generation on the double pole without velocities): the one
     * neat.solution_candidate picks (docs/model.md 6.23); when set, the evaluations' solved
     * flags do not count, and a genome that passes is the run's solution. params is the
     * task's parameter struct, net the genome's network, fresh. Returns non-zero if it passes
     * (a score if the task has one: pole_nonmarkov's starts held). Called from the runner's
     * thread only. */
    int (*solution_test)(const void *params, neatm_network *net, const neatm_genome *g);

    /* May be NULL: re-evaluate a genome as the generation `generation` of the run with seed
     * run_seed did, writing what it did to out. Returns its fitness, or a negative number
     * with why in status if the genome cannot do the task. */
    double (*replay)(const void *params, const neatm_spec *spec, const neatm_genome *g,
                     uint64_t run_seed, int generation, FILE *out, neatm_status *status);

    /* Heterogeneous teams (may be NULL: one role). roles: how many roles the spec's team has;
     * with more than one the runner evolves one population per role by cooperative
     * coevolution and calls evaluate_team, whose ctx is a neatm_team_ctx, instead of
     * evaluate. replay_team: replay as above, of a team (one genome per role, role 0 first). */
    int (*roles)(const void *params);
    neatm_evaluate_fn evaluate_team;
    double (*replay_team)(const void *params, const neatm_spec *spec,
                          const neatm_genome *const *team, int n_roles, uint64_t run_seed,
                          int generation, FILE *out, neatm_status *status);
} neatm_task;

/* What evaluate_team reads: the member being evaluated plays role `role`; every other role k
 * is played by members[k] (its collaborator; members[role] is unused). Layouts come from
 * run_seed, the same for every role's population. */
typedef struct neatm_team_ctx {
    const void *params;          /* the task's parameter struct */
    int role, n_roles;
    const neatm_genome *const *members;
    uint64_t run_seed;
    /* The run's def: compile the collaborators with neatm_network_compile_for(def, ...), so
     * that they are the networks the run's own members are (recurrent under neat.recurrent,
     * at its slope and bias value). */
    const neatm_neat_def *def;
} neatm_team_ctx;

/* Adds a task to the registry (the pointer is kept: the struct must outlive its use). Call it
 * before loading specs, from one thread. Returns 0, or -1 with why in status: a struct of another
 * size or version (built against another neatm's task.h), a name taken or malformed, the
 * table full, a parameter struct too large, no evaluate, too many columns. */
NEATM_API int neatm_task_register(const neatm_task *task, neatm_status *status);
/* A plugin: a shared object that the neatm command loads (`--plugin FILE` on any command,
 * NEATM_PLUGINS=FILE:FILE... in the environment) before it reads a spec. It defines this
 * entry point (the plugin's, not the library's: mark the definition NEATM_API to keep it
 * visible under -fvisibility=hidden), which registers the plugin's tasks with
 * neatm_task_register and returns 0, or -1 with why in status (a refused registration's message,
 * passed on): the command then stops, naming the plugin. It is called once per plugin, from
 * one thread; the plugin stays loaded. examples/own_task.c is one. */
#define NEATM_PLUGIN_ENTRY "neatm_plugin_init"
typedef int (*neatm_plugin_init_fn)(neatm_status *status);
int neatm_plugin_init(neatm_status *status);

/* The registered task of that name, or NULL. */
NEATM_API const neatm_task *neatm_task_find(const char *name);
/* The registered tasks, built-in first, for listings: index in [0, neatm_task_count()). */
NEATM_API int neatm_task_count(void);
NEATM_API const neatm_task *neatm_task_at(int index);

/* Make spec's task the registered one of that name, its parameters at their defaults.
 * Returns 0, or -1 if there is none. */
NEATM_API int neatm_spec_set_task(neatm_spec *spec, const char *name);
/* The spec's task parameters: the task's own struct. */
NEATM_API void *neatm_spec_params(neatm_spec *spec);
NEATM_API const void *neatm_spec_params_const(const neatm_spec *spec);

#endif
