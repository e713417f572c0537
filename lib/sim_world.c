/* The gathering world: its def and bodies, making and freeing it, a step's order (the
 * robots, then the blocks they hold), what it tells. Placement is sim_place.c, the robots'
 * moves sim_motion.c, the blocks' grips and pushes sim_blocks.c. */
#include "sim_candidates.h"
#include "sim_kernels.h"
#include "sim_internal.h"
#include "sim_check.h"
#include "neatm/rng.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

neatm_sim_def neatm_default_sim_def(void)
{
    neatm_sim_def d;
    memset(&d, 0, sizeof d);
    d.width = 1.0;
    d.height = 1.0;
    d.zone_x0 = 0.25;
    d.zone_y0 = 0.0;
    d.zone_x1 = 0.75;
    d.zone_y1 = 0.1;
    d.robots = 20;
    d.blocks[NEATM_BLOCK_SMALL] = 0;
    d.blocks[NEATM_BLOCK_MEDIUM] = 5;
    d.blocks[NEATM_BLOCK_LARGE] = 10;
    d.block_size[0] = 0.01;
    d.block_size[1] = 0.015;
    d.block_size[2] = 0.02;
    for (int t = 0; t < 3; t++) {
        d.block_needed[t] = t + 1;
        d.block_value[t] = t + 1;
    }
    d.robot_diameter = 0.004;
    d.grip_distance = 0.002;
    d.max_step = 0.0013; /* docs/model.md 2.6: the sensitivity study's choice; Table I: 0.013 */
    d.motion = NEATM_MOTION_DIFFERENTIAL;
    d.wheel_base = 0.75 * d.robot_diameter;
    d.steps = 10000;
    d.wait_for_help = -1;
    d.robots_in_zone = 0;
    d.spatial_hash = 1;
    d.sensing = NEATM_SENSING_SNAPSHOT;
    d.ir_response = NEATM_IR_INVERSE_SQUARE;
    d.grip = NEATM_GRIP_ANY;
    d.grip_width = 0.005; /* the authors' pickup box, 0.2 m of a 40 m arena (docs/model.md 4.1) */
    return d;
}

static void set_body(sim_body *b, const neatm_sim_def *def, const neatm_morphology *m)
{
    b->morphology = *m;
    b->n_inputs = neatm_morphology_inputs(m);
    b->max_range = 0.0;
    int wide = 0;
    for (int s = 0; s < m->n_sensors; s++) {
        const neatm_sensor *in = &m->sensors[s];
        sim_sensor *ss = &b->sensors[s];
        double half = 0.5 * m->fov[in->type];
        double facing = in->bearing + in->orientation;
        ss->type = in->type;
        ss->rim_x = cos(in->bearing);
        ss->rim_y = sin(in->bearing);
        ss->axis_x = cos(facing);
        ss->axis_y = sin(facing);
        ss->e1_x = cos(facing - half);
        ss->e1_y = sin(facing - half);
        ss->e2_x = cos(facing + half);
        ss->e2_y = sin(facing + half);
        ss->cos_half = cos(half);
        const double xy[4][2] = {{ss->rim_x, ss->rim_y}, {ss->axis_x, ss->axis_y},
                                 {ss->e1_x, ss->e1_y}, {ss->e2_x, ss->e2_y}};
        for (int k = 0; k < 4; k++) {
            ss->dir[k][0] = xy[k][0];
            ss->dir[k][1] = xy[k][1];
            ss->perp[k][0] = -xy[k][1];
            ss->perp[k][1] = xy[k][0];
        }
        ss->range = m->range[in->type];
        ss->wide = half >= SIM_WIDE_HALF;
        if (ss->range > b->max_range)
            b->max_range = ss->range;
        wide += ss->wide;
    }
    b->sorted = wide >= SIM_SORT_MIN_WIDE;
    b->drain = 1.0 + neatm_body_cost(def, m);
}

neatm_world *sim_world_alloc(const neatm_sim_def *def, const neatm_morphology *bodies,
                                int n_bodies)
{
    neatm_world *w = neatm_xcalloc(1, sizeof *w);
    w->def = *def;
    w->radius = 0.5 * def->robot_diameter;
    w->vector = sim_use_vector();
    w->bodies = neatm_xcalloc((size_t)n_bodies, sizeof *w->bodies);
    w->n_bodies = n_bodies;
    for (int k = 0; k < n_bodies; k++) {
        set_body(&w->bodies[k], def, &bodies[k]);
        if (w->bodies[k].n_inputs > w->max_inputs)
            w->max_inputs = w->bodies[k].n_inputs;
        if (w->bodies[k].max_range > w->max_range)
            w->max_range = w->bodies[k].max_range;
    }
    for (int t = 0; t < 3; t++)
        if (0.5 * def->block_size[t] > w->max_half)
            w->max_half = 0.5 * def->block_size[t];
    /* Everything a robot's step can see or touch lies within this of its centre, counting
     * the size of the thing touched (objects are filed by centre). */
    double reach = w->radius + w->max_range;
    double move = def->max_step + def->grip_distance;
    double around = 2.0 * w->radius + 1.5 * w->max_half;
    w->query_radius = (reach > move ? reach : move) + around;
    w->move_radius = move + around;
    w->order_cell = w->query_radius;
    /* Sensors that see across most of the arena would leave a grid of their size too coarse
     * to pay (grid_init's rule): they scan every object instead, and the grid serves moves. */
    w->sense_all =
        ceil(def->width / w->query_radius) < 4 || ceil(def->height / w->query_radius) < 4;
    if (w->sense_all)
        w->query_radius = w->move_radius;
    grid_init(&w->grid, def->spatial_hash, def->width, def->height, sim_grid_cell(w));
    w->inputs = neatm_xcalloc((size_t)w->max_inputs, sizeof *w->inputs);
    neatm_world_seed_order(w, 0);
    return w;
}

/* Checks the def and every body; 0, or -1 with the first reason. */
int sim_check_team(const neatm_sim_def *def, const neatm_morphology *bodies, int n_bodies,
                      neatm_status *status)
{
    if (n_bodies < 1 || n_bodies > NEATM_MAX_BODIES)
        return neatm_error(status, "a team needs 1 to %d bodies (got %d)",
                           NEATM_MAX_BODIES, n_bodies);
    if (!bodies) /* the def's own problems first, then "the morphology is NULL" */
        return sim_check_defs(def, NULL, status);
    for (int k = 0; k < n_bodies; k++)
        if (sim_check_defs(def, &bodies[k], status))
            return -1;
    return 0;
}

neatm_world *neatm_world_create_empty_team(const neatm_sim_def *def,
                                           const neatm_morphology *bodies, int n_bodies)
{
    if (sim_check_team(def, bodies, n_bodies, NULL))
        return NULL;
    return sim_world_alloc(def, bodies, n_bodies);
}

neatm_world *neatm_world_create_empty(const neatm_sim_def *def, const neatm_morphology *m)
{
    return neatm_world_create_empty_team(def, m, 1);
}

void neatm_world_destroy(neatm_world *w)
{
    if (!w)
        return;
    for (int b = 0; b < w->n_blocks; b++)
        free(w->blocks[b].attached);
    free(w->blocks);
    free(w->active);
    free(w->robots);
    free(w->grips);
    free(w->life);
    free(w->order);
    free(w->decided);
    free(w->bodies);
    free(w->near_robots);
    free(w->near_blocks);
    sim_candidates *seen = &w->seen;
    void *arrays[] = {seen->own_x, seen->own_y, seen->own_half, seen->own_extent, seen->bound,
                      seen->next, seen->bin, seen->passed, w->places.x, w->places.y,
                      w->places.half, w->places.extent};
    for (size_t a = 0; a < sizeof arrays / sizeof arrays[0]; a++)
        free(arrays[a]);
    free(w->inputs);
    grid_free(&w->grid);
    free(w);
}

void neatm_world_seed_order(neatm_world *w, uint64_t seed)
{
    if (w)
        w->order_rng = neatm_rng_derive(seed, 0x6F72646572ull /* "order" */, 0, 0);
}

void sim_grow_scratch(neatm_world *w)
{
    w->scratch_robots = w->cap_robots;
    w->scratch_blocks = w->cap_blocks;
    size_t nr = (size_t)w->scratch_robots + 1, nb = (size_t)w->scratch_blocks + 1;
    w->near_robots = neatm_xrealloc(w->near_robots, nr * sizeof(grid_entry));
    w->near_blocks = neatm_xrealloc(w->near_blocks, nb * sizeof(grid_entry));
    size_t n_seen = (size_t)sim_padded((int)(nr + nb)); /* the vector filter's padding */
    sim_candidates *seen = &w->seen;
    double **doubles[] = {&seen->own_x, &seen->own_y, &seen->own_half, &seen->own_extent,
                          &seen->bound};
    for (size_t a = 0; a < sizeof doubles / sizeof doubles[0]; a++)
        *doubles[a] = neatm_xrealloc(*doubles[a], n_seen * sizeof(double));
    seen->next = neatm_xrealloc(seen->next, n_seen * sizeof *seen->next);
    seen->bin = neatm_xrealloc(seen->bin, n_seen * sizeof *seen->bin);
    seen->passed = neatm_xrealloc(seen->passed,
                                  (size_t)sim_words((int)n_seen) * sizeof *seen->passed);
}

void sim_near(neatm_world *w, double x, double y, double radius, int *n_robots, int *n_blocks)
{
    sim_reserve_scratch(w);
    grid_query(&w->grid, x, y, radius, w->near_robots, n_robots, w->near_blocks, n_blocks);
}

int neatm_world_done(const neatm_world *w)
{
    if (!w)
        return 1;
    /* Once every battery is empty nothing can move again: the lifetime is over. */
    int all_dry = w->def.energy_capacity > 0.0 && w->step >= w->longest_life;
    return w->step >= w->def.steps || (w->n_blocks > 0 && w->n_gathered == w->n_blocks) ||
           all_dry;
}

void neatm_world_step(neatm_world *w, neatm_controller_fn controller, void *ctx)
{
    if (!w || !controller)
        return;
    if (neatm_world_done(w))
        return;
    for (int i = 0; i < w->n_robots; i++)
        if (w->life[i] == w->step)
            sim_run_dry(w, i);
    if (w->def.sensing == NEATM_SENSING_SEQUENTIAL)
        sim_robots_sequential(w, controller, ctx);
    else
        sim_robots_snapshot(w, controller, ctx);
    sim_blocks_step(w);
    w->step++;
}

int neatm_world_run(neatm_world *w, neatm_controller_fn controller, void *ctx)
{
    if (!w || !controller)
        return -1;
    while (!neatm_world_done(w))
        neatm_world_step(w, controller, ctx);
    return w->step;
}

long long neatm_world_robot_steps_acted(const neatm_world *w)
{
    return w ? w->acted : 0;
}

int neatm_world_robot_count(const neatm_world *w)
{
    return w ? w->n_robots : 0;
}

int neatm_world_block_count(const neatm_world *w)
{
    return w ? w->n_blocks : 0;
}

int neatm_world_steps(const neatm_world *w)
{
    return w ? w->step : 0;
}

const neatm_sim_def *neatm_world_def(const neatm_world *w)
{
    return w ? &w->def : NULL;
}

const neatm_morphology *neatm_world_morphology(const neatm_world *w)
{
    return w ? &w->bodies[0].morphology : NULL;
}

const neatm_morphology *neatm_world_robot_morphology(const neatm_world *w, int robot)
{
    return sim_has_robot(w, robot) ? &sim_body_of(w, robot)->morphology : NULL;
}

int neatm_world_body_count(const neatm_world *w)
{
    return w ? w->n_bodies : 0;
}

neatm_robot_state neatm_world_robot(const neatm_world *w, int i)
{
    if (!sim_has_robot(w, i))
        return sim_no_robot();
    const sim_robot *r = &w->robots[i];
    neatm_robot_state s = {r->x, r->y, atan2(r->hy, r->hx), w->grips[i].block};
    return s;
}

neatm_block_state neatm_world_block(const neatm_world *w, int k)
{
    if (!sim_has_block(w, k))
        return sim_no_block();
    const sim_block *b = &w->blocks[k];
    neatm_block_state s = {b->x, b->y, b->type, b->gathered, b->n_attached, b->sticky_side};
    return s;
}

void neatm_world_sense(neatm_world *w, int i, double *values)
{
    if (!values || !sim_has_robot(w, i)) {
        sim_no_sense(w, values);
        return;
    }
    /* Every object is a candidate, so the step's own neighbour lists stay as they are: a
     * controller may call this in the middle of a step. */
    sim_reserve_scratch(w);
    sim_sense(w, i, NULL, 0, NULL, 0, values);
}

double neatm_world_robot_energy(const neatm_world *w, int i)
{
    if (!sim_has_robot(w, i))
        return NAN;
    double capacity = w->def.energy_capacity;
    if (capacity <= 0.0)
        return 1.0;
    /* From the steps it has acted, not a running sum: the same value however it is asked. */
    int acted = w->step < w->life[i] ? w->step : w->life[i];
    double left = capacity - acted * sim_body_of(w, i)->drain;
    return left > 0.0 ? left / capacity : 0.0;
}

double neatm_world_mean_energy(const neatm_world *w)
{
    if (!w)
        return NAN;
    if (w->n_robots == 0)
        return 1.0;
    double sum = 0.0;
    for (int i = 0; i < w->n_robots; i++)
        sum += neatm_world_robot_energy(w, i);
    return sum / w->n_robots;
}

neatm_fitness neatm_world_fitness(const neatm_world *w)
{
    neatm_fitness f;
    memset(&f, 0, sizeof f);
    if (!w)
        return f;
    f.value_gathered = w->value_gathered;
    f.value_total = w->value_total;
    f.steps = w->step;
    f.all_gathered = w->n_blocks > 0 && w->n_gathered == w->n_blocks;
    f.task_performance = w->value_total > 0 ? 100.0 * w->value_gathered / w->value_total : 0.0;
    /* Paper equation (2); the time bonus only counts when every block is in. */
    double bonus = f.all_gathered ? 20.0 * (1.0 - (double)w->step / w->def.steps) : 0.0;
    f.raw = f.task_performance + bonus;
    f.normalized = f.raw / 120.0;
    return f;
}

uint64_t neatm_world_hash(const neatm_world *w)
{
    if (!w)
        return 0;
    uint64_t h = NEATM_FNV_OFFSET;
    h = neatm_fnv1a(h, &w->step, sizeof w->step);
    for (int i = 0; i < w->n_robots; i++) {
        const sim_robot *r = &w->robots[i];
        h = neatm_fnv1a(h, &r->x, sizeof r->x);
        h = neatm_fnv1a(h, &r->y, sizeof r->y);
        h = neatm_fnv1a(h, &r->hx, sizeof r->hx);
        h = neatm_fnv1a(h, &r->hy, sizeof r->hy);
        h = neatm_fnv1a(h, &w->grips[i].block, sizeof w->grips[i].block);
    }
    for (int k = 0; k < w->n_blocks; k++) {
        const sim_block *b = &w->blocks[k];
        h = neatm_fnv1a(h, &b->x, sizeof b->x);
        h = neatm_fnv1a(h, &b->y, sizeof b->y);
        h = neatm_fnv1a(h, &b->gathered, sizeof b->gathered);
        h = neatm_fnv1a(h, &b->n_attached, sizeof b->n_attached);
    }
    return h;
}
