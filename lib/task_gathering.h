/* The gathering task's helpers, shared with replay and the tests. */
#ifndef NEATM_TASK_GATHERING_H
#define NEATM_TASK_GATHERING_H

#include "neatm/gathering.h"
#include "neatm/neat.h"
#include "neatm/sim.h"
#include "tasks.h"

/* A team's shared controller: the network of its genome, fed the simulator's sensor values in
 * the network's input order (the ground sensor, node 1, first). */
typedef struct gathering_team {
    neatm_network *net;
    double inputs[NEATM_MAX_SENSORS + 1];
} gathering_team;
void gathering_controller(void *team, int robot, const double *sensors, int n, double *out);
/* A team of roles (team.roles): robot i is driven by nets[i % n_roles], fed as
 * gathering_controller feeds its network. */
typedef struct gathering_roles {
    neatm_network *const *nets;
    int n_roles;
    double inputs[NEATM_MAX_SENSORS + 1];
    /* Recurrent networks: each robot's own values (its past), state_slots a robot, so that
     * robots of a role do not share one state (docs/model.md 10 item 11); NULL if none is. */
    double *states;
    int state_slots;
    /* Feed-forward roles: each robot's last inputs and the outputs they gave, MEMO_STRIDE
     * doubles a robot, and how many inputs are kept there (0: none yet). */
    double *memo;
    int *memo_inputs;
} gathering_roles;
/* Set up a team's controller for a world of n_robots: each robot of a recurrent role gets
 * its own zeroed state, each robot of a feed-forward role a memory of its last answer;
 * gathering_roles_end frees them. */
void gathering_roles_begin(gathering_roles *t, neatm_network *const *nets, int n_roles,
                           int n_robots);
void gathering_roles_end(gathering_roles *t);
void gathering_roles_controller(void *roles, int robot, const double *sensors, int n,
                                double *out);

/* Gathering helpers shared with replay: the layout of an epoch, and one lifetime (keep: if
 * not NULL, receives the world at its end, for pictures; energy_left: if not NULL, the team's
 * mean share of battery left at the end). */
uint64_t gathering_layout_seed(uint64_t run_seed, int generation, int epoch);
/* A lifetime's two seeds: its layout's, and its snapshot steps' move order's. */
typedef struct gathering_seeds {
    uint64_t layout, order;
} gathering_seeds;
/* The seeds of lifetime `epoch` of generation `generation` of the run with seed run_seed,
 * under the spec's `layouts` (docs/model.md 8.4): per generation, every genome of a
 * generation meets the same layouts; per run, one layout serves the whole run. Either way
 * the move orders differ from lifetime to lifetime and generation to generation. */
gathering_seeds gathering_lifetime_seeds(const neatm_gathering_params *params,
                                         uint64_t run_seed, int generation, int epoch);
neatm_fitness gathering_lifetime(const neatm_sim_def *sim, const neatm_genome *g,
                                 neatm_network *net, gathering_seeds seeds, neatm_world **keep,
                                 double *energy_left);
/* A team of roles: robot i is driven by nets[i % n_roles] and has the body of genomes[i %
 * n_roles] (docs/model.md 11); otherwise as gathering_lifetime. */
neatm_fitness gathering_team_lifetime(const neatm_sim_def *sim, const neatm_genome *const *genomes,
                                      neatm_network *const *nets, int n_roles,
                                      gathering_seeds seeds, neatm_world **keep,
                                      double *energy_left);
/* Its measure in neatm_trial.values: the team's mean share of battery left (docs/model.md 11). */
#define GATHERING_ENERGY_LEFT 0

/* The networks a replay drives its robots with, as the run compiled them
 * (neatm_network_compile_for of the spec's NEAT def: recurrent under neat.recurrent, a lone
 * genome's as a team's). The caller destroys them. */
void gathering_replay_networks(const neatm_spec *spec, const neatm_genome *const *team, int n,
                               neatm_network **nets);

#endif
