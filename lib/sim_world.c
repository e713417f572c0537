/* The gathering world: placement, one step of robots and blocks, fitness. */
#include "sim_candidates.h"
#include "sim_kernels.h"
#include "sim_internal.h"
#include "sim_check.h"
#include "neatm/rng.h"
#include "util.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Moves stop this far short of contact, so that touching objects never overlap through
 * rounding. */
#define SKIN 1e-9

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

/* Cells as large as a query when sensing uses the grid; twice a move's query when it serves
 * moves alone, so that a query mostly visits four sparse cells, not nine. */
static double grid_cell(const neatm_world *w)
{
    return w->sense_all ? 2.0 * w->query_radius : w->query_radius;
}

static neatm_world *world_alloc(const neatm_sim_def *def, const neatm_morphology *bodies,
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
    grid_init(&w->grid, def->spatial_hash, def->width, def->height, grid_cell(w));
    w->inputs = neatm_xcalloc((size_t)w->max_inputs, sizeof *w->inputs);
    neatm_world_seed_order(w, 0);
    return w;
}

/* Checks the def and every body; 0, or -1 with the first reason. */
static int check_team(const neatm_sim_def *def, const neatm_morphology *bodies, int n_bodies,
                      char *err, size_t err_size)
{
    if (n_bodies < 1 || n_bodies > NEATM_MAX_BODIES)
        return neatm_error(err, err_size, "a team needs 1 to %d bodies (got %d)",
                           NEATM_MAX_BODIES, n_bodies);
    if (!bodies) /* the def's own problems first, then "the morphology is NULL" */
        return sim_check_defs(def, NULL, err, err_size);
    for (int k = 0; k < n_bodies; k++)
        if (sim_check_defs(def, &bodies[k], err, err_size))
            return -1;
    return 0;
}

neatm_world *neatm_world_create_empty_team(const neatm_sim_def *def,
                                           const neatm_morphology *bodies, int n_bodies)
{
    if (check_team(def, bodies, n_bodies, NULL, 0))
        return NULL;
    return world_alloc(def, bodies, n_bodies);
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

static double square_distance(double px, double py, double cx, double cy, double h)
{
    double dx = fabs(px - cx) - h, dy = fabs(py - cy) - h;
    dx = dx > 0.0 ? dx : 0.0;
    dy = dy > 0.0 ? dy : 0.0;
    return sqrt(dx * dx + dy * dy);
}

/* Is there room for a robot at (x, y)? Placement tests every object: the grid is only built
 * for steps, and a layout is made once per lifetime. */
static int disc_free(const neatm_world *w, double x, double y)
{
    double r = w->radius;
    if (x < r || y < r || x > w->def.width - r || y > w->def.height - r)
        return 0;
    for (int j = 0; j < w->n_robots; j++) {
        double dx = w->robots[j].x - x, dy = w->robots[j].y - y;
        if (dx * dx + dy * dy < 4.0 * r * r)
            return 0;
    }
    for (int b = 0; b < w->n_blocks; b++)
        if (square_distance(x, y, w->blocks[b].x, w->blocks[b].y, w->blocks[b].half) < r)
            return 0;
    return 1;
}

/* Is there room for a block of half side h at (x, y)? */
static int square_free(const neatm_world *w, double x, double y, double h)
{
    if (x < h || y < h || x > w->def.width - h || y > w->def.height - h)
        return 0;
    for (int b = 0; b < w->n_blocks; b++) {
        const sim_block *o = &w->blocks[b];
        if (fabs(o->x - x) < o->half + h && fabs(o->y - y) < o->half + h)
            return 0;
    }
    for (int j = 0; j < w->n_robots; j++)
        if (square_distance(w->robots[j].x, w->robots[j].y, x, y, h) < w->radius)
            return 0;
    return 1;
}

/* The steps a robot acts before its battery is empty: it acts in a step while energy is left,
 * so capacity / drain rounded up (docs/model.md 11); INT_MAX without a battery. */
static int battery_life(const neatm_world *w, int robot)
{
    if (w->def.energy_capacity <= 0.0)
        return INT_MAX;
    double steps = ceil(w->def.energy_capacity / sim_body_of(w, robot)->drain);
    return steps < INT_MAX ? (int)steps : INT_MAX;
}

/* Robot i has moved, or is new: filed again in the grid and in the sensing arrays. */
static void place_robot(neatm_world *w, int i)
{
    const sim_robot *r = &w->robots[i];
    w->places.x[i] = r->x;
    w->places.y[i] = r->y;
    grid_place(&w->grid, &w->grid.robots, i, r->x, r->y, w->radius);
}

static void place_block(neatm_world *w, int k)
{
    const sim_block *b = &w->blocks[k];
    int j = w->n_robots + k;
    w->places.x[j] = b->x;
    w->places.y[j] = b->y;
    w->places.half[j] = b->half;
    w->places.extent[j] = 1.4142135623730951 * b->half; /* sim_candidates.h square_extent */
    grid_place(&w->grid, &w->grid.blocks, k, b->x, b->y, b->half);
}

/* Room in the sensing arrays for every object and the padding; the padding written. */
static void reserve_places(neatm_world *w)
{
    sim_places *p = &w->places;
    int n = w->n_robots + w->n_blocks, need = sim_padded(n);
    if (need > p->cap) {
        p->cap = need > 2 * p->cap ? need : 2 * p->cap;
        double **arrays[] = {&p->x, &p->y, &p->half, &p->extent};
        for (size_t a = 0; a < sizeof arrays / sizeof arrays[0]; a++)
            *arrays[a] = neatm_xrealloc(*arrays[a], (size_t)p->cap * sizeof(double));
    }
    for (int j = n; j < need; j++) { /* never seen (their bound is INFINITY) */
        p->x[j] = p->y[j] = p->extent[j] = 0.0;
        p->half[j] = -1.0;
    }
}

int neatm_world_add_robot(neatm_world *w, double x, double y, double heading)
{
    if (!w || !sim_pose_ok(x, y, heading))
        return -1;
    if (!disc_free(w, x, y))
        return -1;
    if (w->n_robots == w->cap_robots) {
        w->cap_robots = w->cap_robots ? 2 * w->cap_robots : 32;
        w->robots = neatm_xrealloc(w->robots, (size_t)w->cap_robots * sizeof *w->robots);
        w->grips = neatm_xrealloc(w->grips, (size_t)w->cap_robots * sizeof *w->grips);
        w->life = neatm_xrealloc(w->life, (size_t)w->cap_robots * sizeof *w->life);
        w->order = neatm_xrealloc(w->order, (size_t)w->cap_robots * sizeof *w->order);
        w->decided = neatm_xrealloc(w->decided, 2 * (size_t)w->cap_robots * sizeof *w->decided);
    }
    int i = w->n_robots++;
    reserve_places(w);
    /* The blocks follow the robots in the sensing arrays: one place on. */
    sim_places *p = &w->places;
    double *arrays[] = {p->x, p->y, p->half, p->extent};
    for (size_t a = 0; a < sizeof arrays / sizeof arrays[0]; a++)
        memmove(arrays[a] + i + 1, arrays[a] + i, (size_t)w->n_blocks * sizeof(double));
    p->half[i] = -1.0;
    p->extent[i] = w->radius;
    sim_robot *r = &w->robots[i];
    r->x = x;
    r->y = y;
    r->hx = cos(heading);
    r->hy = sin(heading);
    w->grips[i].block = -1;
    w->grips[i].waited = 0;
    w->grips[i].abandoned = -1;
    w->life[i] = battery_life(w, i);
    if (w->life[i] > w->longest_life)
        w->longest_life = w->life[i];
    place_robot(w, i);
    return i;
}

int neatm_world_add_block(neatm_world *w, int type, double x, double y)
{
    if (!w || !sim_block_ok(type, x, y))
        return -1;
    double h = 0.5 * w->def.block_size[type];
    if (!square_free(w, x, y, h))
        return -1;
    if (w->n_blocks == w->cap_blocks) {
        w->cap_blocks = w->cap_blocks ? 2 * w->cap_blocks : 32;
        w->blocks = neatm_xrealloc(w->blocks, (size_t)w->cap_blocks * sizeof *w->blocks);
    }
    int k = w->n_blocks++;
    reserve_places(w);
    sim_block *b = &w->blocks[k];
    b->x = x;
    b->y = y;
    b->half = h;
    b->type = type;
    b->gathered = 0;
    b->sticky_side = -1;
    b->slide = 0;
    b->slide_reversed = 0;
    b->best_distance = INFINITY;
    b->n_attached = 0;
    int need = w->def.block_needed[type] > 0 ? w->def.block_needed[type] : 1;
    b->attached = neatm_xmalloc((size_t)need * sizeof *b->attached);
    w->active = neatm_xrealloc(w->active, (size_t)w->cap_blocks * sizeof *w->active);
    w->value_total += w->def.block_value[type];
    place_block(w, k);
    return k;
}

static int square_meets_zone(const neatm_sim_def *d, double x, double y, double h)
{
    return x + h > d->zone_x0 && x - h < d->zone_x1 && y + h > d->zone_y0 && y - h < d->zone_y1;
}

static int disc_meets_zone(const neatm_sim_def *d, double x, double y, double r)
{
    double cx = (d->zone_x0 + d->zone_x1) / 2, cy = (d->zone_y0 + d->zone_y1) / 2;
    double hx = (d->zone_x1 - d->zone_x0) / 2, hy = (d->zone_y1 - d->zone_y0) / 2;
    double dx = fabs(x - cx) - hx, dy = fabs(y - cy) - hy;
    dx = dx > 0 ? dx : 0;
    dy = dy > 0 ? dy : 0;
    return dx * dx + dy * dy < r * r;
}

/* Where an object falls on a Z-order curve of grid cells: neighbours in space get nearby
 * keys. */
static uint64_t z_order(const neatm_world *w, double x, double y)
{
    double cell = w->order_cell;
    uint32_t cx = (uint32_t)(x / cell), cy = (uint32_t)(y / cell);
    uint64_t key = 0;
    for (int bit = 0; bit < 32; bit++) {
        key |= (uint64_t)((cx >> bit) & 1u) << (2 * bit);
        key |= (uint64_t)((cy >> bit) & 1u) << (2 * bit + 1);
    }
    return key;
}

typedef struct keyed {
    uint64_t key;
    int index;
} keyed;

static int by_key(const void *a, const void *b)
{
    const keyed *x = a, *y = b;
    if (x->key != y->key)
        return x->key < y->key ? -1 : 1;
    return x->index - y->index;
}

/* Renumber a fresh random layout so that index order follows space: a robot's neighbours then
 * sit near it in memory, which keeps large swarms in cache. Any order is as random as the
 * layout; this one is as deterministic. */
static void spatial_order(neatm_world *w)
{
    int n = w->n_robots > w->n_blocks ? w->n_robots : w->n_blocks;
    keyed *keys = neatm_xmalloc((size_t)(n ? n : 1) * sizeof *keys);
    sim_robot *robots = neatm_xmalloc((size_t)(w->n_robots ? w->n_robots : 1) * sizeof *robots);
    for (int i = 0; i < w->n_robots; i++) {
        keys[i].key = z_order(w, w->robots[i].x, w->robots[i].y);
        keys[i].index = i;
    }
    qsort(keys, (size_t)w->n_robots, sizeof *keys, by_key);
    for (int i = 0; i < w->n_robots; i++)
        robots[i] = w->robots[keys[i].index];
    memcpy(w->robots, robots, (size_t)w->n_robots * sizeof *robots);
    /* Freshly placed robots hold nothing: their grips need no permuting. */
    sim_block *blocks = neatm_xmalloc((size_t)(w->n_blocks ? w->n_blocks : 1) * sizeof *blocks);
    for (int k = 0; k < w->n_blocks; k++) {
        keys[k].key = z_order(w, w->blocks[k].x, w->blocks[k].y);
        keys[k].index = k;
    }
    qsort(keys, (size_t)w->n_blocks, sizeof *keys, by_key);
    for (int k = 0; k < w->n_blocks; k++)
        blocks[k] = w->blocks[keys[k].index];
    memcpy(w->blocks, blocks, (size_t)w->n_blocks * sizeof *blocks);
    /* File everything again under its new index. */
    grid_free(&w->grid);
    grid_init(&w->grid, w->def.spatial_hash, w->def.width, w->def.height, grid_cell(w));
    for (int i = 0; i < w->n_robots; i++)
        place_robot(w, i);
    for (int k = 0; k < w->n_blocks; k++)
        place_block(w, k);
    free(keys);
    free(robots);
    free(blocks);
}

neatm_world *neatm_world_create_team(const neatm_sim_def *def, const neatm_morphology *bodies,
                                     int n_bodies, uint64_t seed, char *err, size_t err_size)
{
    if (check_team(def, bodies, n_bodies, err, err_size))
        return NULL;
    enum { ATTEMPTS = 100000 };
    neatm_world *w = world_alloc(def, bodies, n_bodies);
    neatm_rng rng = neatm_rng_derive(seed, 0x6C61796F7574ull /* "layout" */, 0, 0);
    for (int t = 0; t < 3; t++) {
        double h = 0.5 * def->block_size[t];
        for (int k = 0; k < def->blocks[t]; k++) {
            int placed = -1;
            for (int a = 0; a < ATTEMPTS && placed < 0; a++) {
                double x = h + neatm_rng_uniform(&rng) * (def->width - 2 * h);
                double y = h + neatm_rng_uniform(&rng) * (def->height - 2 * h);
                if (!square_meets_zone(def, x, y, h))
                    placed = neatm_world_add_block(w, t, x, y);
            }
            if (placed < 0) {
                neatm_error(err, err_size, "cannot place block %d of type %d: the arena is full",
                            k + 1, t);
                neatm_world_destroy(w);
                return NULL;
            }
        }
    }
    double r = w->radius;
    double x0 = def->robots_in_zone ? def->zone_x0 + r : r;
    double x1 = def->robots_in_zone ? def->zone_x1 - r : def->width - r;
    double y0 = def->robots_in_zone ? def->zone_y0 + r : r;
    double y1 = def->robots_in_zone ? def->zone_y1 - r : def->height - r;
    for (int i = 0; i < def->robots; i++) {
        int placed = -1;
        for (int a = 0; a < ATTEMPTS && placed < 0; a++) {
            double x = x0 + neatm_rng_uniform(&rng) * (x1 - x0);
            double y = y0 + neatm_rng_uniform(&rng) * (y1 - y0);
            double heading = (2.0 * neatm_rng_uniform(&rng) - 1.0) * M_PI;
            if (def->robots_in_zone || !disc_meets_zone(def, x, y, r))
                placed = neatm_world_add_robot(w, x, y, heading);
        }
        if (placed < 0) {
            neatm_error(err, err_size, "cannot place robot %d: no free room %s the zone", i + 1,
                        def->robots_in_zone ? "inside" : "outside");
            neatm_world_destroy(w);
            return NULL;
        }
    }
    spatial_order(w);
    neatm_world_seed_order(w, seed);
    return w;
}

void neatm_world_seed_order(neatm_world *w, uint64_t seed)
{
    if (w)
        w->order_rng = neatm_rng_derive(seed, 0x6F72646572ull /* "order" */, 0, 0);
}

neatm_world *neatm_world_create(const neatm_sim_def *def, const neatm_morphology *m,
                                uint64_t seed, char *err, size_t err_size)
{
    return neatm_world_create_team(def, m, 1, seed, err, err_size);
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

/* How far along (vx, vy), as a fraction of it, a shape reaching e from (x, y) in each axis
 * direction can move inside the arena [0, w] x [0, h]; at most 1. */
static double wall_limit(double x, double y, double vx, double vy, double e, double w, double h)
{
    double t = 1.0;
    if (vx < 0.0 && (x - e) / -vx < t)
        t = (x - e) / -vx;
    if (vx > 0.0 && (w - e - x) / vx < t)
        t = (w - e - x) / vx;
    if (vy < 0.0 && (y - e) / -vy < t)
        t = (y - e) / -vy;
    if (vy > 0.0 && (h - e - y) / vy < t)
        t = (h - e - y) / vy;
    return t;
}

/* How far along (vx, vy), as a fraction in [0, 1], robot i can move before touching a wall,
 * a block or a robot. group: the block it moves with (its fellows and the block are not
 * obstacles), or -1. */
static double sweep_robot(const neatm_world *w, int i, double vx, double vy, int group,
                          int n_robots, int n_blocks)
{
    const sim_robot *me = &w->robots[i];
    double r = w->radius, t = 1.0;
    /* Only what lies within the move's length can be touched: cheap box tests first. */
    double reach = fabs(vx) + fabs(vy);
    if (me->x - r <= reach || me->y - r <= reach || w->def.width - r - me->x <= reach ||
        w->def.height - r - me->y <= reach)
        t = wall_limit(me->x, me->y, vx, vy, r, w->def.width, w->def.height);
    for (int k = 0; k < n_robots; k++) {
        const grid_entry *o = &w->near_robots[k];
        int j = o->index;
        if (fabs(o->x - me->x) > reach + 2 * r || fabs(o->y - me->y) > reach + 2 * r || j == i ||
            (group >= 0 && w->grips[j].block == group))
            continue;
        double tj = sweep_circle(me->x, me->y, vx, vy, o->x, o->y, 2 * r);
        if (tj < t)
            t = tj;
    }
    for (int k = 0; k < n_blocks; k++) {
        const grid_entry *o = &w->near_blocks[k];
        double gap = reach + r + o->half;
        if (fabs(o->x - me->x) > gap || fabs(o->y - me->y) > gap || o->index == group)
            continue;
        double tb = sweep_disc_square(me->x, me->y, vx, vy, r, o->x, o->y, o->half);
        if (tb < t)
            t = tb;
    }
    return t > 0.0 ? t : 0.0;
}

/* The fraction of (vx, vy) actually travelled when the sweep allows t. */
static double travel(double t, double vx, double vy)
{
    if (t >= 1.0)
        return 1.0;
    double s = t - SKIN / sqrt(vx * vx + vy * vy);
    return s > 0.0 ? s : 0.0;
}

static int side_of(const sim_block *b, double x, double y)
{
    double dx = x - b->x, dy = y - b->y;
    if (fabs(dx) >= fabs(dy))
        return dx > 0 ? 0 : 2;
    return dy > 0 ? 1 : 3;
}

static int block_needed(const neatm_world *w, const sim_block *b)
{
    int need = w->def.block_needed[b->type];
    return need > 0 ? need : 1;
}

/* NEATM_GRIP_AHEAD: does the square at (x, y) of half side h meet the box in front of the
 * robot, from its rim grip_distance deep and grip_width wide? Separating axes: the robot's
 * two and the world's two. */
static int block_ahead(const neatm_world *w, const sim_robot *me, double x, double y, double h)
{
    double depth = w->def.grip_distance, half_width = 0.5 * w->def.grip_width;
    double ax = fabs(me->hx), ay = fabs(me->hy);
    double dx = x - me->x, dy = y - me->y;
    double forward = dx * me->hx + dy * me->hy, lateral = dy * me->hx - dx * me->hy;
    double spread = h * (ax + ay); /* the square's half extent along either robot axis */
    if (forward + spread < w->radius || forward - spread > w->radius + depth ||
        fabs(lateral) > half_width + spread)
        return 0;
    double mid = w->radius + 0.5 * depth; /* the box's centre, ahead of the robot's */
    double bx = me->x + mid * me->hx, by = me->y + mid * me->hy;
    return fabs(bx - x) <= h + 0.5 * depth * ax + half_width * ay &&
           fabs(by - y) <= h + 0.5 * depth * ay + half_width * ax;
}

/* The gripping heuristic: attach to the nearest open block within reach (or, under
 * NEATM_GRIP_AHEAD, in the box ahead), on its sticky side if it has one. */
static void try_attach(neatm_world *w, int i, int n_blocks)
{
    sim_robot *me = &w->robots[i];
    int best = -1;
    double best_d = 0.0;
    for (int k = 0; k < n_blocks; k++) {
        const grid_entry *e = &w->near_blocks[k];
        double d = square_distance(me->x, me->y, e->x, e->y, e->half) - w->radius;
        if (w->def.grip == NEATM_GRIP_AHEAD ? !block_ahead(w, me, e->x, e->y, e->half)
                                            : d > w->def.grip_distance)
            continue;
        int b = e->index;
        const sim_block *o = &w->blocks[b];
        if (o->gathered || o->n_attached >= block_needed(w, o) || w->grips[i].abandoned == b)
            continue;
        if (o->sticky_side >= 0 && side_of(o, me->x, me->y) != o->sticky_side)
            continue;
        if (best < 0 || d < best_d || (d == best_d && b < best)) {
            best = b;
            best_d = d;
        }
    }
    if (best < 0)
        return;
    sim_block *o = &w->blocks[best];
    if (o->sticky_side < 0)
        o->sticky_side = side_of(o, me->x, me->y);
    if (o->n_attached == 0) { /* it becomes active: insert in index order */
        o->best_distance = INFINITY; /* a new group starts its own way to the zone */
        o->slide = 0;
        o->slide_reversed = 0;
        int at = w->n_active++;
        while (at > 0 && w->active[at - 1] > best) {
            w->active[at] = w->active[at - 1];
            at--;
        }
        w->active[at] = best;
    }
    o->attached[o->n_attached++] = i;
    w->grips[i].block = best;
    w->grips[i].waited = 0;
}

/* Two wheel motors (docs/model.md 2): the wheels travel vL and vR; the robot turns by
 * w = (vR - vL) / wheel_base and moves along the chord of that arc. The heading turns now,
 * whether or not contact then cuts the move short. Sets the move (vx, vy). */
static void differential_motion(const neatm_world *w, sim_robot *me, const double *out,
                                double *vx, double *vy)
{
    double d = w->def.max_step;
    double left = d * (2.0 * out[0] - 1.0), right = d * (2.0 * out[1] - 1.0);
    double forward = 0.5 * (left + right), half = 0.5 * (right - left) / w->def.wheel_base;
    double c = cos(half), s = sin(half);
    double chord = half != 0.0 ? forward * s / half : forward;
    /* The chord points half way round the turn; the heading goes all the way. */
    double mx = me->hx * c - me->hy * s, my = me->hy * c + me->hx * s;
    *vx = chord * mx;
    *vy = chord * my;
    double hx = mx * c - my * s, hy = my * c + mx * s, len = sqrt(hx * hx + hy * hy);
    me->hx = hx / len; /* renormalised: rounding must not shrink the heading over a lifetime */
    me->hy = hy / len;
}

/* The earlier model, for comparison only: the displacement is in the robot's frame (forward,
 * left) and the robot turns to face its motion. */
static void vector_motion(const neatm_world *w, sim_robot *me, const double *out, double *vx,
                          double *vy)
{
    double lx = w->def.max_step * (out[0] - 0.5), ly = w->def.max_step * (out[1] - 0.5);
    *vx = 0.0;
    *vy = 0.0;
    if (lx == 0.0 && ly == 0.0)
        return;
    *vx = me->hx * lx - me->hy * ly;
    *vy = me->hy * lx + me->hx * ly;
    double len = sqrt(*vx * *vx + *vy * *vy);
    me->hx = *vx / len;
    me->hy = *vy / len;
}

/* Robot i senses the world as it is now and decides its two outputs, written to out. Leaves
 * what is near it in the world's query scratch, unless it scans every object (sense_all:
 * *n_robots is then -1). */
static void robot_decide(neatm_world *w, int i, neatm_controller_fn controller, void *ctx,
                         double *out, int *n_robots, int *n_blocks)
{
    const sim_robot *me = &w->robots[i];
    /* Sensors that scan every object need no query: the move makes its own (n_robots -1). */
    *n_robots = *n_blocks = -1;
    if (w->sense_all) {
        sim_reserve_scratch(w);
        sim_sense(w, i, NULL, 0, NULL, 0, w->inputs);
    } else {
        sim_near(w, me->x, me->y, w->query_radius, n_robots, n_blocks);
        sim_sense(w, i, w->near_robots, *n_robots, w->near_blocks, *n_blocks, w->inputs);
    }
    out[0] = out[1] = 0.5;
    controller(ctx, i, w->inputs, sim_body_of(w, i)->n_inputs, out);
    for (int k = 0; k < 2; k++) /* a controller's garbage must not break the world */
        out[k] = isnan(out[k]) ? 0.5 : out[k] < 0.0 ? 0.0 : out[k] > 1.0 ? 1.0 : out[k];
}

/* Robot i turns and moves by its outputs, swept against the world as it is now (the objects
 * near it are in the query scratch), then tries to grip. */
static void robot_move(neatm_world *w, int i, const double *out, int n_robots, int n_blocks)
{
    sim_robot *me = &w->robots[i];
    double vx, vy;
    if (w->def.motion == NEATM_MOTION_VECTOR)
        vector_motion(w, me, out, &vx, &vy);
    else
        differential_motion(w, me, out, &vx, &vy);
    if (vx != 0.0 || vy != 0.0) {
        double s = travel(sweep_robot(w, i, vx, vy, -1, n_robots, n_blocks), vx, vy);
        me->x += s * vx;
        me->y += s * vy;
        place_robot(w, i);
    }
    try_attach(w, i, n_blocks);
}

/* May robot i act this step: free, and with energy left? */
static int robot_acts(const neatm_world *w, int i)
{
    return w->grips[i].block < 0 && w->step < w->life[i];
}

/* docs/model.md 2.1, sequential: each robot senses, decides and moves in index order. */
static void robots_sequential(neatm_world *w, neatm_controller_fn controller, void *ctx)
{
    for (int i = 0; i < w->n_robots; i++) {
        if (!robot_acts(w, i))
            continue;
        double out[2];
        int n_robots, n_blocks;
        w->acted++;
        robot_decide(w, i, controller, ctx, out, &n_robots, &n_blocks);
        if (n_robots < 0) /* the same query the move radius makes (sense_all: the same radius) */
            sim_near(w, w->robots[i].x, w->robots[i].y, w->move_radius, &n_robots, &n_blocks);
        robot_move(w, i, out, n_robots, n_blocks);
    }
}

/* docs/model.md 2.1, snapshot: every robot decides on the step-start world in one pass; then
 * they move one at a time in an order shuffled every step (Fisher-Yates on the world's order
 * stream), each move swept against the others' current positions. */
static void robots_snapshot(neatm_world *w, neatm_controller_fn controller, void *ctx)
{
    int n = 0;
    for (int i = 0; i < w->n_robots; i++) {
        if (!robot_acts(w, i))
            continue;
        int n_robots, n_blocks;
        robot_decide(w, i, controller, ctx, &w->decided[2 * i], &n_robots, &n_blocks);
        w->order[n++] = i;
    }
    w->acted += n;
    for (int k = n - 1; k > 0; k--) {
        int j = (int)neatm_rng_below(&w->order_rng, (uint32_t)k + 1);
        int t = w->order[k];
        w->order[k] = w->order[j];
        w->order[j] = t;
    }
    for (int k = 0; k < n; k++) {
        int i = w->order[k];
        const sim_robot *me = &w->robots[i];
        int n_robots, n_blocks;
        sim_near(w, me->x, me->y, w->move_radius, &n_robots, &n_blocks);
        robot_move(w, i, &w->decided[2 * i], n_robots, n_blocks);
    }
}

/* How far a block and its robots can move together by (vx, vy). */
static double sweep_group(neatm_world *w, int k, double vx, double vy)
{
    sim_block *b = &w->blocks[k];
    double h = b->half;
    double t = wall_limit(b->x, b->y, vx, vy, h, w->def.width, w->def.height);
    /* Attached robots sit within a robot's diameter of the block. */
    double radius = sqrt(vx * vx + vy * vy) + 1.5 * h + 4.0 * w->radius + 1.5 * w->max_half;
    int n_robots, n_blocks;
    sim_near(w, b->x, b->y, radius, &n_robots, &n_blocks);
    for (int q = 0; q < n_blocks; q++) {
        const grid_entry *o = &w->near_blocks[q];
        if (o->index == k)
            continue;
        double tj = sweep_box(b->x, b->y, vx, vy, o->x, o->y, h + o->half, h + o->half);
        if (tj < t)
            t = tj;
    }
    for (int q = 0; q < n_robots; q++) {
        const grid_entry *o = &w->near_robots[q];
        if (w->grips[o->index].block == k)
            continue;
        /* The block sweeping into a robot is the robot sweeping into the block backwards. */
        double tj = sweep_disc_square(o->x, o->y, -vx, -vy, w->radius, b->x, b->y, h);
        if (tj < t)
            t = tj;
    }
    for (int a = 0; a < b->n_attached; a++) {
        double ta = sweep_robot(w, b->attached[a], vx, vy, k, n_robots, n_blocks);
        if (ta < t)
            t = ta;
    }
    return t > 0.0 ? t : 0.0;
}

/* Move block k and its robots by the fraction s of (vx, vy). */
static void shift_group(neatm_world *w, int k, double s, double vx, double vy)
{
    sim_block *b = &w->blocks[k];
    b->x += s * vx;
    b->y += s * vy;
    place_block(w, k);
    for (int a = 0; a < b->n_attached; a++) {
        sim_robot *r = &w->robots[b->attached[a]];
        r->x += s * vx;
        r->y += s * vy;
        place_robot(w, b->attached[a]);
    }
}

/* Try to move block k and its robots by (vx, vy); returns the distance moved. */
static double move_group(neatm_world *w, int k, double vx, double vy)
{
    double s = travel(sweep_group(w, k, vx, vy), vx, vy);
    if (s <= 0.0)
        return 0.0;
    shift_group(w, k, s, vx, vy);
    return s * sqrt(vx * vx + vy * vy);
}

static void detach_all(sim_block *b, neatm_world *w)
{
    for (int a = 0; a < b->n_attached; a++) {
        w->grips[b->attached[a]].block = -1;
        w->grips[b->attached[a]].waited = 0;
    }
    b->n_attached = 0;
    b->sticky_side = -1;
}

static int inside_zone(const neatm_sim_def *d, const sim_block *b)
{
    return b->x - b->half >= d->zone_x0 && b->x + b->half <= d->zone_x1 &&
           b->y - b->half >= d->zone_y0 && b->y + b->half <= d->zone_y1;
}

static double clamp_to(double v, double lo, double hi)
{
    if (lo > hi)
        return 0.5 * (lo + hi);
    return v < lo ? lo : v > hi ? hi : v;
}

/* One sideways step of a block whose straight way is blocked: on in the direction it slides,
 * toward the zone's middle when it starts, the other way once when blocked; blocked both ways
 * (slide 0, reversed), it stays until its straight way opens. */
static void slide_block(neatm_world *w, int k)
{
    sim_block *b = &w->blocks[k];
    const neatm_sim_def *d = &w->def;
    if (b->slide == 0) {
        if (b->slide_reversed)
            return;
        b->slide = b->x <= 0.5 * (d->zone_x0 + d->zone_x1) ? 1 : -1;
    }
    if (move_group(w, k, b->slide * d->max_step, 0.0) > 0.0)
        return;
    b->slide = b->slide_reversed ? 0 : -b->slide;
    b->slide_reversed = 1;
    if (b->slide != 0 && move_group(w, k, b->slide * d->max_step, 0.0) <= 0.0)
        b->slide = 0;
}

/* Enough robots: push toward the nearest place where the block lies wholly inside the zone
 * (a margin inside it). When that way is blocked, slide sideways, first toward the zone's
 * middle, keeping the direction while the way stays blocked and reversing it once at most;
 * blocked both ways, the group stays. So a group makes progress or stays where it is: it never
 * oscillates (docs/model.md 4). */
static void push_block(neatm_world *w, int k)
{
    const neatm_sim_def *d = &w->def;
    sim_block *b = &w->blocks[k];
    double m = 1.25 * b->half;
    double tx = clamp_to(b->x, d->zone_x0 + m, d->zone_x1 - m);
    double ty = clamp_to(b->y, d->zone_y0 + m, d->zone_y1 - m);
    double dx = tx - b->x, dy = ty - b->y, len = sqrt(dx * dx + dy * dy);
    if (len > 0.0) {
        double step = len < d->max_step ? len : d->max_step;
        double vx = dx / len * step, vy = dy / len * step;
        double s = travel(sweep_group(w, k, vx, vy), vx, vy);
        /* Straight on only if it comes closer than ever: a block that slid away and would
         * come straight back has found no way round, and stays. */
        double left = len - s * step;
        if (s * step >= 1e-6 * step && left < b->best_distance - 1e-9) {
            shift_group(w, k, s, vx, vy);
            b->best_distance = left;
            b->slide = 0; /* the way is open again */
            b->slide_reversed = 0;
        } else {
            slide_block(w, k);
        }
    }
    if (inside_zone(d, b)) {
        b->gathered = 1;
        w->n_gathered++;
        w->value_gathered += d->block_value[b->type];
        detach_all(b, w);
    }
}

/* Not enough robots yet: wait, and give up after wait_for_help steps. */
static void wait_for_help(neatm_world *w, int k)
{
    sim_block *b = &w->blocks[k];
    if (w->def.wait_for_help < 0)
        return;
    int kept = 0;
    for (int a = 0; a < b->n_attached; a++) {
        sim_grip *r = &w->grips[b->attached[a]];
        if (++r->waited > w->def.wait_for_help) {
            r->block = -1;
            r->waited = 0;
            r->abandoned = k;
        } else {
            b->attached[kept++] = b->attached[a];
        }
    }
    b->n_attached = kept;
    if (kept == 0)
        b->sticky_side = -1;
}

/* Robot i's battery is empty: it lets go of its block (the others hold on) and acts no more;
 * its body stays where it is, an obstacle. */
static void run_dry(neatm_world *w, int i)
{
    int k = w->grips[i].block;
    if (k < 0)
        return;
    sim_block *b = &w->blocks[k];
    int kept = 0;
    for (int a = 0; a < b->n_attached; a++)
        if (b->attached[a] != i)
            b->attached[kept++] = b->attached[a];
    b->n_attached = kept;
    if (kept == 0)
        b->sticky_side = -1;
    w->grips[i].block = -1;
    w->grips[i].waited = 0;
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
            run_dry(w, i);
    if (w->def.sensing == NEATM_SENSING_SEQUENTIAL)
        robots_sequential(w, controller, ctx);
    else
        robots_snapshot(w, controller, ctx);
    /* Only blocks with robots on them can change; they stay in the list while they keep some. */
    int kept = 0;
    for (int a = 0; a < w->n_active; a++) {
        int k = w->active[a];
        sim_block *b = &w->blocks[k];
        if (b->n_attached >= block_needed(w, b))
            push_block(w, k);
        else
            wait_for_help(w, k);
        if (!b->gathered && b->n_attached > 0)
            w->active[kept++] = k;
    }
    w->n_active = kept;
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
