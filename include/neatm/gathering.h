/* The collective gathering task (paper sections III-V): its parameters, and replays of its
 * genomes. */
#ifndef NEATM_GATHERING_H
#define NEATM_GATHERING_H

#include "neatm/export.h"
#include "neatm/status.h"

#include "neatm/neat.h"
#include "neatm/sim.h"
#include "neatm/spec.h"

#include <stdio.h>

/* Task gathering's parameters: the spec keys epochs, sim.* and neatm.*. */
/* Which layouts a run's lifetimes meet (docs/model.md 8.4). */
typedef enum neatm_layouts {
    NEATM_LAYOUTS_PER_GENERATION = 0, /* the k-th lifetime of every genome of a generation
                                           * shares a layout; new ones every generation */
    NEATM_LAYOUTS_PER_RUN = 1         /* one layout for every lifetime of the run (the
                                           * authors' code) */
} neatm_layouts;

/* Which move orders a run's lifetimes meet (docs/model.md 8.4). */
typedef enum neatm_orders {
    NEATM_ORDERS_PER_GENERATION = 0, /* the k-th lifetime of every genome of a generation
                                      * shares an order stream; new ones every generation */
    NEATM_ORDERS_PER_RUN = 1         /* the k-th lifetime of every genome of the run shares
                                      * one: with layouts per_run, a genome's evaluation
                                      * depends on it alone (the authors' code) */
} neatm_orders;

/* NEAT's fixed body (docs/model.md 3.8): the Khepera III-like layout and its scales. */
typedef struct neatm_fixed_body {
    int ir_at_180;           /* a third IR sensor at the back (the 7-input reading of IV-A) */
    double fov[NEATM_MAX_SENSOR_TYPES], range[NEATM_MAX_SENSOR_TYPES];
} neatm_fixed_body;

/* It lives in a spec's task_params bytes (neatm_gathering_edit): may_alias, so that writes
 * through it are not moved past a copy of the spec under strict aliasing (GCC 12 at -O3 did
 * move `p->sim.steps = ...` past `return spec` once the struct grew). */
typedef struct __attribute__((may_alias)) neatm_gathering_params {
    int epochs;              /* lifetimes per genome per generation; fitness is their mean */
    int layouts;             /* a neatm_layouts */
    neatm_fixed_body fixed_body;
    neatm_sim_def sim;
    neatm_morph_def neatm;   /* NEAT-M's operators (its mode is set per method) */
    double neatm_initial_density; /* NEAT-M start links; NEAT starts fully connected */
    int roles;               /* team.roles: robot i plays role i % roles (docs/model.md 11) */
    /* NEAT-M's rates of the network's operators under neat.variation one_operator, in place
     * of the neat.rate_* (and its weight_proportion): the authors' NEAT-M table. */
    double neatm_rate_crossover, neatm_rate_weights, neatm_rate_add_node, neatm_rate_add_link,
        neatm_rate_remove_link, neatm_weight_proportion;
    int orders;              /* a neatm_orders */
} neatm_gathering_params;

/* The gathering parameters of a spec, or NULL if its task is another. */
NEATM_API const neatm_gathering_params *neatm_gathering_of(const neatm_spec *spec);
NEATM_API neatm_gathering_params *neatm_gathering_edit(neatm_spec *spec);
/* A spec of task gathering, everything else at its defaults. */
NEATM_API neatm_spec neatm_gathering_spec(void);

/* Set a morphology def to FIXED mode with this body (as NEAT runs on Khepera robots). */
NEATM_API void neatm_morph_fix_body(neatm_morph_def *m, const neatm_morphology *body);

/* The NEAT definition a spec gives one method: the task's inputs and outputs, and for
 * gathering the epochs and the body (evolved for neatm, the fixed Khepera one for neat). */
NEATM_API neatm_neat_def neatm_experiment_def(const neatm_spec *spec, neatm_method method);

/* How many lifetimes a replay keeps in detail; its fitness covers every epoch. */
#define NEATM_MAX_REPLAY_EPOCHS 64

typedef struct neatm_replay_result {
    int epochs;                  /* the spec's: every one is lived and counted */
    double fitness;              /* normalised, the mean over epochs: what a run records */
    double raw;                  /* equation (2), mean over epochs */
    double task_performance;
    neatm_fitness epoch[NEATM_MAX_REPLAY_EPOCHS]; /* the first min(epochs, 64) lifetimes */
} neatm_replay_result;

/* Whether a genome can drive the spec's gathering team: a body, and a valid network of its
 * sensors + 1 inputs and the two motor outputs, its links as the spec's networks may have them
 * (neatm_genome_check; neatm_genome_check_recurrent under neat.recurrent, whose genomes may
 * have cycles and links out of outputs). spec may be NULL: feed-forward. Returns 0, or -1 with
 * why in status. */
NEATM_API int neatm_replay_check(const neatm_spec *spec, const neatm_genome *g,
                                 neatm_status *status);
/* Re-evaluate a gathering genome over the spec's epochs with the layouts generation
 * `generation` of the run with seed run_seed used. svg: if not NULL, the end of the first
 * lifetime is drawn there. Returns 0, or -1 with why in status: the spec or genome is not a
 * gathering one (neatm_replay_check's reason), or the picture could not be written. */
NEATM_API int neatm_replay(const neatm_spec *spec, const neatm_genome *g, uint64_t run_seed,
                           int generation, neatm_replay_result *out, FILE *svg,
                           neatm_status *status);
/* The same for a team of n_roles genomes (role k's is team[k]; spec's team.roles must be
 * n_roles): robot i is driven by team[i % n_roles]. Returns 0, or -1 with why in status. */
NEATM_API int neatm_replay_team(const neatm_spec *spec, const neatm_genome *const *team,
                                int n_roles, uint64_t run_seed, int generation,
                                neatm_replay_result *out, FILE *svg, neatm_status *status);
/* Those lifetimes (the first NEATM_MAX_REPLAY_EPOCHS) as one self-contained HTML page that
 * animates them, one at a time by choice. source names the genome in the page's title (e.g.
 * "NEAT-M, run 3"); NULL for none. 0, or -1 with why in status (as neatm_replay). */
NEATM_API int neatm_replay_html(const neatm_spec *spec, const neatm_genome *g,
                                uint64_t run_seed, int generation, const char *source,
                                FILE *out, neatm_status *status);
/* The seed neatm_world_create lays out lifetime `epoch` of generation `generation` of the run
 * with seed run_seed with (in evaluation and replay alike: every genome of a generation meets
 * the same layouts). */
NEATM_API uint64_t neatm_replay_layout_seed(uint64_t run_seed, int generation, int epoch);
/* The two seeds of that lifetime under the spec's `layouts`: its layout's (for
 * neatm_world_create) and its move order's (for neatm_world_seed_order), as evaluation and
 * replay use them. -1 (writing nothing) for a spec that is not gathering or a NULL argument. */
NEATM_API int neatm_replay_seeds(const neatm_spec *spec, uint64_t run_seed, int generation,
                                 int epoch, uint64_t *layout, uint64_t *order);
/* A gathering genome's controller as one C99 file for a robot's firmware: a function
 * neatm_controller(readings, outputs) from the sensor readings (cone sensors in body order,
 * then the ground sensor) to the two wheel commands, the network flattened into straight-line
 * code with its weights as hexadecimal floats, the body as constants and comments. Compiled
 * without fused multiply-add it gives neatm_network_activate's outputs bit for bit. slope is
 * the spec's neat.slope; source (may be NULL) is named in the file's first comment. Returns 0,
 * or -1 with the reason in status (no body, a network that does not fit it, a write error). */
NEATM_API int neatm_export_c(const neatm_genome *g, double slope, const char *source, FILE *out,
                             neatm_status *status);
/* The fixed body a spec gives NEAT's robots (its fixed_body.* keys). */
NEATM_API neatm_morphology neatm_fixed_morphology(const neatm_fixed_body *body);
/* A neatm_controller_fn driving every robot by one gathering network (ctx: the
 * neatm_network of a genome that passes neatm_replay_check): the ground sensor is the
 * network's first input. A feed-forward network answers as in evaluation; a recurrent one
 * keeps one state for all robots, where evaluation gives each robot its own: drive those with
 * neatm_gathering_driver. A NULL argument, a sensor count outside [1, 17] or a network that
 * does not take n inputs and give 2 outputs leaves the outputs as they are. */
NEATM_API void neatm_gathering_controller(void *net, int robot, const double *sensors, int n,
                                          double *outputs);

/* A team's controller as evaluation drives it, for one lifetime of a world of n_robots:
 * robot i by nets[i % n_roles], each robot of a recurrent network with a state of its own,
 * zero at the start (the networks' own state is not used). The networks must outlive it.
 * NULL for a NULL network or n_roles outside [1, NEATM_MAX_BODIES] or n_robots below 1. */
typedef struct neatm_gathering_driver neatm_gathering_driver;
NEATM_API neatm_gathering_driver *neatm_gathering_driver_create(neatm_network *const *nets,
                                                                int n_roles, int n_robots);
NEATM_API void neatm_gathering_driver_destroy(neatm_gathering_driver *driver);
/* Its neatm_controller_fn (ctx: the driver). A robot outside [0, n_robots) or a sensor count
 * outside [1, 17] leaves the outputs as they are, as does a network that does not take n
 * inputs and give 2 outputs. */
NEATM_API void neatm_gathering_driver_controller(void *driver, int robot, const double *sensors,
                                                 int n, double *outputs);
/* The same page for a team of n_roles genomes (neatm_replay_team): each robot drawn with its
 * role's body, the legend saying each role's sensors. */
NEATM_API int neatm_replay_team_html(const neatm_spec *spec, const neatm_genome *const *team,
                                     int n_roles, uint64_t run_seed, int generation,
                                     const char *source, FILE *out, neatm_status *status);
/* The end of the replay's first lifetime (what neatm_replay's svg shows) under a title that
 * names source, generation, lifetime and seed, as the HTML page's does; source NULL for
 * none. 0, or -1 with why in status: a spec or genome that is not a gathering one, or a
 * write error. */
NEATM_API int neatm_replay_svg(const neatm_spec *spec, const neatm_genome *g, uint64_t run_seed,
                               int generation, const char *source, FILE *out,
                               neatm_status *status);
/* The same for a team, lived as neatm_replay_team lives it (n_roles must be team.roles). */
NEATM_API int neatm_replay_team_svg(const neatm_spec *spec, const neatm_genome *const *team,
                                    int n_roles, uint64_t run_seed, int generation,
                                    const char *source, FILE *out, neatm_status *status);

#endif
