/* The robots' moves (docs/model.md 2): their outputs turned into motion, each move swept
 * against the arena's walls and what is near, in the order the sensing rule sets (2.1). */
#include "sim_internal.h"
#include "sim_geom.h"
#include "neatm/rng.h"

#include <math.h>

/* Moves stop this far short of contact, so that touching objects never overlap through
 * rounding. */
#define SKIN 1e-9

/* How far along (vx, vy), as a fraction of it, a shape reaching e from (x, y) in each axis
 * direction can move inside the arena [0, w] x [0, h]; at most 1. */
double sim_wall_limit(double x, double y, double vx, double vy, double e, double w, double h)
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
double sim_sweep_robot(const neatm_world *w, int i, double vx, double vy, int group,
                          int n_robots, int n_blocks)
{
    const sim_robot *me = &w->robots[i];
    double r = w->radius, t = 1.0;
    /* Only what lies within the move's length can be touched: cheap box tests first. */
    double reach = fabs(vx) + fabs(vy);
    if (me->x - r <= reach || me->y - r <= reach || w->def.width - r - me->x <= reach ||
        w->def.height - r - me->y <= reach)
        t = sim_wall_limit(me->x, me->y, vx, vy, r, w->def.width, w->def.height);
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
double sim_travel(double t, double vx, double vy)
{
    if (t >= 1.0)
        return 1.0;
    double s = t - SKIN / sqrt(vx * vx + vy * vy);
    return s > 0.0 ? s : 0.0;
}

/* Two wheel motors (docs/model.md 2): the wheels sim_travel vL and vR; the robot turns by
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
        double s = sim_travel(sim_sweep_robot(w, i, vx, vy, -1, n_robots, n_blocks), vx, vy);
        me->x += s * vx;
        me->y += s * vy;
        sim_place_robot(w, i);
    }
    sim_try_attach(w, i, n_blocks);
}

/* May robot i act this step: free, and with energy left? */
static int robot_acts(const neatm_world *w, int i)
{
    return w->grips[i].block < 0 && w->step < w->life[i];
}

/* docs/model.md 2.1, sequential: each robot senses, decides and moves in index order. */
void sim_robots_sequential(neatm_world *w, neatm_controller_fn controller, void *ctx)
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
void sim_robots_snapshot(neatm_world *w, neatm_controller_fn controller, void *ctx)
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
