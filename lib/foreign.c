/* Entry points for callers through a foreign-function interface (the Python package's ctypes,
 * which cannot return a struct from a callback nor reach the library's internal helpers):
 * each is a thin, checked wrapper around what the library itself does. */
#include "neatm/neatm.h"
#include "neat_internal.h"
#include "task_gathering.h"
#include "util.h"

#include <stdlib.h>
#include <string.h>

typedef struct evaluate_into {
    neatm_evaluate_into_fn fn;
    void *ctx;
} evaluate_into;

static neatm_eval evaluate_through(void *ctx, neatm_network *net, const neatm_genome *g,
                                   neatm_trial *trial)
{
    const evaluate_into *into = ctx;
    neatm_eval e = {0.0, 0.0, 0};
    into->fn(into->ctx, net, g, trial, &e);
    return e;
}

int neatm_population_evaluate_into(neatm_population *pop, neatm_evaluate_into_fn fn, void *ctx)
{
    if (!pop || !fn)
        return -1;
    evaluate_into into = {fn, ctx};
    neatm_population_evaluate(pop, evaluate_through, &into);
    return 0;
}

int neatm_population_write(const neatm_population *pop, FILE *out)
{
    return pop && out ? neat_population_write(pop, out) : -1;
}

neatm_population *neatm_population_read(const neatm_neat_def *def, FILE *in,
                                        neatm_status *status)
{
    if (!def || !in) {
        neatm_error(status, "no def or no file");
        return NULL;
    }
    return neat_population_read(def, in, status);
}

uint64_t neatm_replay_layout_seed(uint64_t run_seed, int generation, int epoch)
{
    return gathering_layout_seed(run_seed, generation, epoch);
}

int neatm_replay_seeds(const neatm_spec *spec, uint64_t run_seed, int generation, int epoch,
                       uint64_t *layout, uint64_t *order)
{
    const neatm_gathering_params *params = spec ? neatm_gathering_of(spec) : NULL;
    if (!params || !layout || !order)
        return -1;
    gathering_seeds seeds = gathering_lifetime_seeds(params, run_seed, generation, epoch);
    *layout = seeds.layout;
    *order = seeds.order;
    return 0;
}

struct neatm_gathering_driver {
    neatm_network *nets[NEATM_MAX_BODIES];
    int n_robots;
    gathering_roles roles; /* evaluation's own controller state (task_gathering.h) */
};

neatm_gathering_driver *neatm_gathering_driver_create(neatm_network *const *nets, int n_roles,
                                                      int n_robots)
{
    if (!nets || n_roles < 1 || n_roles > NEATM_MAX_BODIES || n_robots < 1)
        return NULL;
    for (int k = 0; k < n_roles; k++)
        if (!nets[k])
            return NULL;
    neatm_gathering_driver *d = neatm_xcalloc(1, sizeof *d);
    memcpy(d->nets, nets, (size_t)n_roles * sizeof *nets);
    d->n_robots = n_robots;
    gathering_roles_begin(&d->roles, d->nets, n_roles, n_robots);
    return d;
}

void neatm_gathering_driver_destroy(neatm_gathering_driver *driver)
{
    if (!driver)
        return;
    gathering_roles_end(&driver->roles);
    free(driver);
}

void neatm_gathering_driver_controller(void *driver, int robot, const double *sensors, int n,
                                       double *outputs)
{
    neatm_gathering_driver *d = driver;
    if (!d || !sensors || !outputs || robot < 0 || robot >= d->n_robots || n < 1 ||
        n > NEATM_MAX_SENSORS + 1)
        return; /* the robot keeps the neutral outputs the simulator set */
    gathering_roles_controller(&d->roles, robot, sensors, n, outputs);
}

void neatm_gathering_controller(void *net, int robot, const double *sensors, int n,
                                double *outputs)
{
    if (!net || !sensors || !outputs || n < 1 || n > NEATM_MAX_SENSORS + 1)
        return; /* the robot keeps the neutral outputs the simulator set */
    gathering_team team;
    team.net = net;
    gathering_controller(&team, robot, sensors, n, outputs);
}
