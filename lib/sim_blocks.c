/* The blocks (docs/model.md 4): robots grip them, wait for help, push them toward the zone
 * with the robots that hold them, slide them round what blocks the way. */
#include "sim_internal.h"
#include "sim_geom.h"

#include <math.h>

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
void sim_try_attach(neatm_world *w, int i, int n_blocks)
{
    sim_robot *me = &w->robots[i];
    int best = -1;
    double best_d = 0.0;
    for (int k = 0; k < n_blocks; k++) {
        const grid_entry *e = &w->near_blocks[k];
        double d = sim_square_distance(me->x, me->y, e->x, e->y, e->half) - w->radius;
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

/* How far a block and its robots can move together by (vx, vy). */
static double sweep_group(neatm_world *w, int k, double vx, double vy)
{
    sim_block *b = &w->blocks[k];
    double h = b->half;
    double t = sim_wall_limit(b->x, b->y, vx, vy, h, w->def.width, w->def.height);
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
        double ta = sim_sweep_robot(w, b->attached[a], vx, vy, k, n_robots, n_blocks);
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
    sim_place_block(w, k);
    for (int a = 0; a < b->n_attached; a++) {
        sim_robot *r = &w->robots[b->attached[a]];
        r->x += s * vx;
        r->y += s * vy;
        sim_place_robot(w, b->attached[a]);
    }
}

/* Try to move block k and its robots by (vx, vy); returns the distance moved. */
static double move_group(neatm_world *w, int k, double vx, double vy)
{
    double s = sim_travel(sweep_group(w, k, vx, vy), vx, vy);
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
        double s = sim_travel(sweep_group(w, k, vx, vy), vx, vy);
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
void sim_run_dry(neatm_world *w, int i)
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

/* Only blocks with robots on them can change; they stay in the list while they keep some. */
void sim_blocks_step(neatm_world *w)
{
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
}
