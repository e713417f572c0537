/* Making a world's layout (docs/model.md 1): robots and blocks placed where there is room,
 * at random outside (or inside) the zone, then numbered in the order of space. */
#include "sim_check.h"
#include "sim_internal.h"
#include "sim_kernels.h"
#include "neatm/rng.h"
#include "util.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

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
        if (sim_square_distance(x, y, w->blocks[b].x, w->blocks[b].y, w->blocks[b].half) < r)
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
        if (sim_square_distance(w->robots[j].x, w->robots[j].y, x, y, h) < w->radius)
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
    sim_place_robot(w, i);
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
    sim_place_block(w, k);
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
    grid_init(&w->grid, w->def.spatial_hash, w->def.width, w->def.height, sim_grid_cell(w));
    for (int i = 0; i < w->n_robots; i++)
        sim_place_robot(w, i);
    for (int k = 0; k < w->n_blocks; k++)
        sim_place_block(w, k);
    free(keys);
    free(robots);
    free(blocks);
}

neatm_world *neatm_world_create_team(const neatm_sim_def *def, const neatm_morphology *bodies,
                                     int n_bodies, uint64_t seed, neatm_status *status)
{
    if (sim_check_team(def, bodies, n_bodies, status))
        return NULL;
    enum { ATTEMPTS = 100000 };
    neatm_world *w = sim_world_alloc(def, bodies, n_bodies);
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
                neatm_error(status, "cannot place block %d of type %d: the arena is full",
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
            neatm_error(status, "cannot place robot %d: no free room %s the zone", i + 1,
                        def->robots_in_zone ? "inside" : "outside");
            neatm_world_destroy(w);
            return NULL;
        }
    }
    spatial_order(w);
    neatm_world_seed_order(w, seed);
    return w;
}

neatm_world *neatm_world_create(const neatm_sim_def *def, const neatm_morphology *m,
                                uint64_t seed, neatm_status *status)
{
    return neatm_world_create_team(def, m, 1, seed, status);
}
