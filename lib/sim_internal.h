/* The world's state, shared by the simulator's files. */
#ifndef NEATM_SIM_INTERNAL_H
#define NEATM_SIM_INTERNAL_H

#include "neatm/rng.h"
#include "neatm/sim.h"
#include "sim_cone.h"
#include "sim_grid.h"

#include <stddef.h>
#include <stdint.h>

/* A robot's body, read by its neighbours' sensors and moves: kept to 32 bytes, two to a
 * cache line, which matters for large swarms. */
typedef struct sim_robot {
    double x, y;
    double hx, hy;            /* heading as a unit vector: no trigonometry per step */
} sim_robot;

/* A robot's hold on a block, kept beside its body (same index). */
typedef struct sim_grip {
    int block;                /* attached block or -1 */
    int waited;               /* steps spent attached to a block that does not move */
    int abandoned;            /* block given up waiting for, never joined again; or -1 */
} sim_grip;

typedef struct sim_block {
    double x, y, half;
    int type;
    int gathered;
    int sticky_side;          /* -1, or 0 east, 1 north, 2 west, 3 south */
    int slide;                /* while its straight way is blocked: slide east (+1), west (-1),
                               * or 0 not sliding; reversed once at most (docs/model.md 4) */
    int slide_reversed;
    double best_distance;     /* the closest it has come to its target since robots took it */
    int n_attached;
    int *attached;            /* block_needed[type] slots */
} sim_block;

/* A sensor with its trigonometry done once: directions relative to the heading. */
typedef struct sim_sensor {
    int type;
    double rim_x, rim_y;      /* unit vector to the apex on the rim */
    double axis_x, axis_y;    /* unit cone axis */
    double e1_x, e1_y, e2_x, e2_y;
    double cos_half, range;
    /* The same four directions as pairs for sim_robot_cone_to: dir[k] = (x, y) and
     * perp[k] = (-y, x) of rim, axis, e1, e2 in turn. */
    double dir[4][2], perp[4][2];
    int wide;                 /* half angle at least SIM_WIDE_HALF: scanned near to far when
                               * its body sorts (sim_sensors.c) */
} sim_sensor;

/* A cone at least this wide (half angle, radians) usually finds its nearest object among the
 * few nearest to the robot, so that a near-to-far scan stops early. */
#define SIM_WIDE_HALF 0.6

/* What one robot's cones may see this step (scratch), as parallel arrays: each candidate's
 * position, a block's half side (negative for a robot), its extent (the radius of the exact
 * tests' half-plane rejection: a robot's radius, a block's bounding radius) and a lower bound
 * on its distance from any point of the robot's rim (INFINITY: never seen, e.g. the robot
 * itself), so that a cone whose best distance is below the bound can skip it. The arrays are
 * padded with never-seen candidates to a multiple of SIM_LANES, for the vector filter
 * (sim_kernels.h). The near-to-far order is SIM_SORT_BINS bins of bound (sim_order), each
 * a list: head[q] its first candidate, next[j] the one after j, -1 the end. Every bound of
 * bin q is at least edge[q] (edge_reach: the reach they were worked out for), so that a
 * sorted scan stops at the first bin whose edge exceeds its best. passed[] is one cone's
 * filtered candidates as a bit set: bit j % 64 of word j / 64 for candidate j. */
#define SIM_SORT_BINS 32
typedef struct sim_candidates {
    int n;
    double *x, *y, *half, *extent, *bound;
    double *own_x, *own_y, *own_half, *own_extent; /* the scratch x, y, half, extent point to
                                                    * when they are not the world's places */
    int *bin;                 /* each candidate's bin (sim_kernels.h sim_bins_*) */
    int *next;
    int head[SIM_SORT_BINS];
    double edge[SIM_SORT_BINS], edge_reach;
    uint64_t *passed;
} sim_candidates;

/* The words of a bit set of n candidates. */
static inline int sim_words(int n)
{
    return (n + 63) / 64;
}

/* Every robot and block as a sensing candidate, kept up to date wherever something moves
 * (sim_place_robot, sim_place_block below): robot i at i, block k at n_robots + k, padded with
 * never-seen ones to a multiple of SIM_LANES (sim_kernels.h). A robot that scans every object
 * reads them as they are (its candidates' x, y, half and extent point here): its gather only
 * works out the bounds. */
typedef struct sim_places {
    double *x, *y, *half, *extent; /* as sim_candidates' */
    int cap;
} sim_places;

/* One body of the team, with its sensors' trigonometry done once. */
typedef struct sim_body {
    neatm_morphology morphology;
    sim_sensor sensors[NEATM_MAX_SENSORS];
    int n_inputs;
    double max_range;         /* its longest sensor */
    int sorted;               /* its cones share a near-to-far order of the candidates when it
                               * has several wide ones (sim_sensors.c) */
    double drain;             /* energy it spends per step: 1 + its cost (docs/model.md 11) */
} sim_body;

struct neatm_world {
    neatm_sim_def def;
    sim_body *bodies;         /* robot i has body i % n_bodies */
    int n_bodies;
    int max_inputs;           /* of any body */
    double radius;
    double max_range;         /* the longest sensor of any body */
    double max_half;          /* the largest block's half side */
    double query_radius;      /* what one robot's step can touch, or see unless sense_all */
    double order_cell;        /* the cell of the Z-order that numbers a fresh layout */
    int vector;               /* the cone filter's AVX2 path (sim_kernels.h) */
    int sense_all;            /* sensors reach so far that they scan every object, not a grid
                               * query, and the grid's cells are sized for moves alone */

    sim_robot *robots;
    sim_places places;        /* robots' and blocks' positions as arrays, for sensing */
    sim_grip *grips;
    int *life;                /* per robot: the steps it acts before its battery is empty;
                               * INT_MAX without a battery (docs/model.md 11) */
    int longest_life;         /* the most of them: when it has passed, nothing moves again */
    int n_robots, cap_robots;
    sim_block *blocks;
    int n_blocks, cap_blocks;
    int *active;              /* blocks with robots attached, in index order */
    int n_active;
    int step;
    long long acted;          /* robot-steps in which a robot acted (neatm bench reports them) */
    int n_gathered;
    double value_gathered, value_total;

    double move_radius;       /* what one robot's move and grip can touch */
    neatm_rng order_rng;      /* draws the move order of a snapshot step (docs/model.md 2.1) */
    int *order;               /* per robot (scratch): the robots to move this step */
    double *decided;          /* per robot (scratch): its two outputs, decided at the step's start */

    grid grid;
    grid_entry *near_robots, *near_blocks; /* query scratch */
    sim_candidates seen;              /* what the stepped robot's sensors may see */
    int scratch_robots, scratch_blocks; /* the scratch arrays' sizes */
    double *inputs;
};

static inline const sim_body *sim_body_of(const neatm_world *w, int robot)
{
    return &w->bodies[robot % w->n_bodies];
}

/* A sensor's cone on a robot: the body-frame directions rotated by the heading (a complex
 * product, no trigonometry). */
static inline cone sim_robot_cone(const sim_robot *me, const sim_sensor *ss, double radius)
{
    cone c;
    c.ax = me->x + radius * (me->hx * ss->rim_x - me->hy * ss->rim_y);
    c.ay = me->y + radius * (me->hy * ss->rim_x + me->hx * ss->rim_y);
    c.ux = me->hx * ss->axis_x - me->hy * ss->axis_y;
    c.uy = me->hy * ss->axis_x + me->hx * ss->axis_y;
    c.e1x = me->hx * ss->e1_x - me->hy * ss->e1_y;
    c.e1y = me->hy * ss->e1_x + me->hx * ss->e1_y;
    c.e2x = me->hx * ss->e2_x - me->hy * ss->e2_y;
    c.e2y = me->hy * ss->e2_x + me->hx * ss->e2_y;
    c.cos_half = ss->cos_half;
    c.range = ss->range;
    return c;
}

/* sim_robot_cone written to *c two coordinates at a time: (x, y) = h_x (dx, dy) +
 * h_y (-dy, dx) is, lane by lane, the same sums of the same products (a - b as a + (-b),
 * exact; a sum's order swapped, exact), so every field holds what sim_robot_cone gives.
 * For cones that are passed on in memory. */
static inline void sim_robot_cone_to(const sim_robot *me, const sim_sensor *ss, double radius,
                                     cone *c)
{
    const sim_v2 hx = {me->hx, me->hx}, hy = {me->hy, me->hy};
    sim_v2 v[4];
    for (int k = 0; k < 4; k++) {
        sim_v2 d, p;
        __builtin_memcpy(&d, ss->dir[k], sizeof d);
        __builtin_memcpy(&p, ss->perp[k], sizeof p);
        v[k] = hx * d + hy * p;
    }
    const sim_v2 centre = {me->x, me->y}, r = {radius, radius};
    v[0] = centre + r * v[0];
    _Static_assert(offsetof(cone, e2y) - offsetof(cone, ax) == 7 * sizeof(double),
                   "cone: ax .. e2y contiguous");
    __builtin_memcpy(&c->ax, v, sizeof v);
    c->cos_half = ss->cos_half;
    c->range = ss->range;
}

/* Sensor values of robot i given the objects near it (a superset of what it sees), or, with
 * NULL lists, every object of the world. Uses the world's `seen` scratch only. */
void sim_sense(neatm_world *w, int i, const grid_entry *robots, int n_robots,
               const grid_entry *blocks, int n_blocks, double *values);
/* Whether the cone filter may use AVX2: the CPU has it and NEATM_NO_SIMD is not set. */
int sim_use_vector(void);
/* Sizes the scratch arrays for the objects in the world: sim_reserve_scratch checks, inline
 * (it runs twice a robot-step), sim_grow_scratch grows them. */
void sim_grow_scratch(neatm_world *w);
static inline void sim_reserve_scratch(neatm_world *w)
{
    if (w->scratch_robots < w->n_robots || w->scratch_blocks < w->n_blocks || !w->near_robots)
        sim_grow_scratch(w);
}
/* Fills the world's scratch lists with what is near (x, y) within radius. */
void sim_near(neatm_world *w, double x, double y, double radius, int *n_robots, int *n_blocks);

/* The world's files (sim_world.c, sim_place.c, sim_motion.c, sim_blocks.c) use each other's: */
/* sim_world.c: a world of these bodies with no robot or block yet (the def and bodies
 * checked by sim_check_team: 0, or -1 with the first reason). */
neatm_world *sim_world_alloc(const neatm_sim_def *def, const neatm_morphology *bodies,
                             int n_bodies);
int sim_check_team(const neatm_sim_def *def, const neatm_morphology *bodies, int n_bodies,
                   neatm_status *status);
/* sim_motion.c: the step's robots, sensing and moving as def.sensing says (docs/model.md
 * 2.1); and the sweeps the blocks' moves share. */
void sim_robots_sequential(neatm_world *w, neatm_controller_fn controller, void *ctx);
void sim_robots_snapshot(neatm_world *w, neatm_controller_fn controller, void *ctx);
/* How far along (vx, vy), as a fraction of it, a shape reaching e from (x, y) in each axis
 * direction can move inside the arena [0, w] x [0, h]; at most 1. */
double sim_wall_limit(double x, double y, double vx, double vy, double e, double w, double h);
/* How far along (vx, vy), as a fraction in [0, 1], robot i can move before touching a wall,
 * a block or a robot of the query scratch. group: the block it moves with (its fellows and
 * the block are not obstacles), or -1. */
double sim_sweep_robot(const neatm_world *w, int i, double vx, double vy, int group,
                       int n_robots, int n_blocks);
/* The fraction of (vx, vy) actually travelled when the sweep allows t. */
double sim_travel(double t, double vx, double vy);
/* sim_blocks.c: robot i grips the nearest open block of the query scratch it may grip; the
 * step's blocks pushed or waiting; robot i, its battery empty, lets go. */
void sim_try_attach(neatm_world *w, int i, int n_blocks);
void sim_blocks_step(neatm_world *w);
void sim_run_dry(neatm_world *w, int i);

/* Cells as large as a query when sensing uses the grid; twice a move's query when it serves
 * moves alone, so that a query mostly visits four sparse cells, not nine. */
static inline double sim_grid_cell(const neatm_world *w)
{
    return w->sense_all ? 2.0 * w->query_radius : w->query_radius;
}

/* Distance from (px, py) to the square of half side h at (cx, cy); 0 inside it. */
static inline double sim_square_distance(double px, double py, double cx, double cy, double h)
{
    double dx = fabs(px - cx) - h, dy = fabs(py - cy) - h;
    dx = dx > 0.0 ? dx : 0.0;
    dy = dy > 0.0 ? dy : 0.0;
    return sqrt(dx * dx + dy * dy);
}

/* Robot i has moved, or is new: filed again in the grid and in the sensing arrays. */
static inline void sim_place_robot(neatm_world *w, int i)
{
    const sim_robot *r = &w->robots[i];
    w->places.x[i] = r->x;
    w->places.y[i] = r->y;
    grid_place(&w->grid, &w->grid.robots, i, r->x, r->y, w->radius);
}

static inline void sim_place_block(neatm_world *w, int k)
{
    const sim_block *b = &w->blocks[k];
    int j = w->n_robots + k;
    w->places.x[j] = b->x;
    w->places.y[j] = b->y;
    w->places.half[j] = b->half;
    w->places.extent[j] = 1.4142135623730951 * b->half; /* sim_candidates.h square_extent */
    grid_place(&w->grid, &w->grid.blocks, k, b->x, b->y, b->half);
}

#endif
