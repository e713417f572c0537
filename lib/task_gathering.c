/* The collective gathering task (paper sections III-V): a genome becomes one controller and
 * one body, copied to every robot of the team, and is scored over `epochs` lifetimes. */
#include "task.h"
#include "neatm/sim.h"
#include "util.h"

#include <stdlib.h>
#include <string.h>

/* The body a genome's sensor genes describe (they are in input-node order). */
neatm_morphology gathering_morphology(const neatm_genome *g)
{
    neatm_morphology m;
    memset(&m, 0, sizeof m);
    m.n_sensors = g->n_sensors;
    for (int s = 0; s < g->n_sensors; s++) {
        m.sensors[s].type = (neatm_sensor_type)g->sensors[s].type;
        m.sensors[s].bearing = g->sensors[s].bearing;
        m.sensors[s].orientation = g->sensors[s].orientation;
    }
    memcpy(m.fov, g->fov, sizeof m.fov);
    memcpy(m.range, g->range, sizeof m.range);
    return m;
}

/* The simulator lists the cone sensors then the ground sensor; the network's inputs are in
 * node order, where the ground sensor (node 1) comes first. */
void gathering_controller(void *ctx, int robot, const double *sensors, int n, double *out)
{
    gathering_team *t = ctx;
    (void)robot;
    t->inputs[0] = sensors[n - 1];
    memcpy(t->inputs + 1, sensors, (size_t)(n - 1) * sizeof *sensors);
    /* A network of another shape is refused: the robot keeps its neutral outputs. */
    neatm_network_activate(t->net, t->inputs, n, out, 2);
}

uint64_t gathering_layout_seed(uint64_t run_seed, int generation, int epoch)
{
    /* Common random numbers: the k-th lifetime of every genome in a generation shares it. */
    return neatm_seed_derive(run_seed, 0x67617468ull /* "gath" */, (uint64_t)generation,
                             (uint64_t)epoch);
}

neatm_fitness gathering_lifetime(const neatm_sim_def *sim, const neatm_genome *g,
                                 neatm_network *net, uint64_t layout_seed, neatm_world **keep)
{
    neatm_morphology body = gathering_morphology(g);
    char err[200];
    neatm_fitness f;
    memset(&f, 0, sizeof f);
    neatm_world *w = neatm_world_create(sim, &body, layout_seed, err, sizeof err);
    if (!w)
        return f; /* the spec was validated; an arena too full to place is scored 0 */
    gathering_team t;
    t.net = net;
    neatm_world_run(w, gathering_controller, &t);
    f = neatm_world_fitness(w);
    if (keep)
        *keep = w;
    else
        neatm_world_destroy(w);
    return f;
}

static neatm_eval evaluate_gathering(void *ctx, neatm_network *net, const neatm_genome *g,
                                     neatm_trial *trial)
{
    const neatm_sim_def *sim = ctx;
    uint64_t seed = gathering_layout_seed(trial->run_seed, trial->generation, trial->trial);
    neatm_fitness f = gathering_lifetime(sim, g, net, seed, NULL);
    neatm_eval e;
    e.fitness = f.normalized;
    e.score = f.task_performance;
    e.solved = f.all_gathered;
    return e;
}

const task_ops *task_gathering(void)
{
    static const task_ops ops = {"gathering", 0, 2, evaluate_gathering};
    return &ops;
}
