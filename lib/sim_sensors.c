/* Robot bodies and what their sensors read. */
#include "sim_internal.h"

#include <math.h>
#include <stdlib.h>

neatm_morphology neatm_khepera_morphology(void)
{
    static const struct {
        neatm_sensor_type type;
        double bearing_deg;
    } layout[6] = {
        {NEATM_SENSOR_ULTRASONIC, 0},  {NEATM_SENSOR_ULTRASONIC, 90},
        {NEATM_SENSOR_ULTRASONIC, -90}, {NEATM_SENSOR_IR, 40},
        {NEATM_SENSOR_IR, -40},        {NEATM_SENSOR_IR, 180},
    };
    neatm_morphology m;
    m.n_sensors = 6;
    for (int i = 0; i < 6; i++) {
        m.sensors[i].type = layout[i].type;
        m.sensors[i].bearing = layout[i].bearing_deg * M_PI / 180.0;
        m.sensors[i].orientation = 0.0;
    }
    m.fov[NEATM_SENSOR_IR] = 0.2;
    m.range[NEATM_SENSOR_IR] = 0.05;
    m.fov[NEATM_SENSOR_ULTRASONIC] = 1.22;
    m.range[NEATM_SENSOR_ULTRASONIC] = 0.1;
    return m;
}

double neatm_body_cost(const neatm_sim_def *def, const neatm_morphology *m)
{
    if (!def || !m)
        return 0.0;
    double cost = 0.0;
    for (int s = 0; s < m->n_sensors && s < NEATM_MAX_SENSORS; s++) {
        int t = m->sensors[s].type == NEATM_SENSOR_ULTRASONIC;
        cost += def->energy_per_sensor + def->energy_per_range * m->range[t] +
                def->energy_per_fov * m->fov[t];
    }
    return cost;
}

int neatm_morphology_inputs(const neatm_morphology *m)
{
    return m ? m->n_sensors + 1 : 0;
}

/* The authors' IR curve (docs/model.md 3.5): the Khepera's 0.2 m sensor read as
 * min(1, 6.64 f(x)), f the Gamma(shape 2.5, scale 2) density and x the distance in
 * millimetres scaled to that sensor's range: x = 200 d / range. */
static double ir_gamma(double d, double range)
{
    /* f(x) = x^1.5 e^(-x/2) / (Gamma(2.5) 2^2.5), Gamma(2.5) = 0.75 sqrt(pi). */
    const double norm = 0.75 * 1.7724538509055160273 * 5.6568542494923801952;
    double x = 200.0 * d / range;
    double v = 6.64 * x * sqrt(x) * exp(-0.5 * x) / norm;
    return v < 1.0 ? v : 1.0;
}

/* Response curves (docs/model.md section 3, Sensors): ultrasonic linear, IR a bounded inverse
 * square or the authors' Gamma curve. */
static double response(int type, int ir_response, double d, double range)
{
    if (d > range)
        return 0.0;
    if (type == NEATM_SENSOR_ULTRASONIC)
        return 1.0 - d / range;
    if (ir_response == NEATM_IR_GAMMA)
        return ir_gamma(d, range);
    double d0 = 0.05 * range;
    if (d <= d0)
        return 1.0;
    double q = d0 / d;
    return q * q;
}

/* Bounds may undercut the exact distances by this much: rounding can never make a cone skip
 * something it would have seen. */
#define BOUND_SLACK 1e-9
/* With more than SORT_MIN_CANDIDATES candidates and at least SORT_MIN_SENSORS cones to share
 * the work, candidates are ordered near to far in SENSE_BINS bins of bound (a counting sort);
 * otherwise cones scan them as they come. */
#define SORT_MIN_CANDIDATES 8
#define SORT_MIN_SENSORS 3
#define SENSE_BINS 32

/* Writes the candidate at (x, y) into slot n: half is a block's half side, or negative for a
 * robot of radius r. Returns whether it is within reach, i.e. whether to keep it; *nearest
 * becomes the least bound written (one beyond reach changes no sensor's "anything in range"). */
static int put_candidate(sim_candidates *seen, int n, const sim_robot *me, double r,
                         double reach, double x, double y, double half, double *nearest)
{
    double dx = x - me->x, dy = y - me->y;
    double extent = half < 0.0 ? r : 1.4142135623730951 * half; /* the object's bounding radius */
    double bound = sqrt(dx * dx + dy * dy) - r - extent - BOUND_SLACK;
    seen->x[n] = x;
    seen->y[n] = y;
    seen->half[n] = half;
    seen->extent[n] = extent;
    seen->bound[n] = bound;
    *nearest = bound < *nearest ? bound : *nearest;
    return bound <= reach;
}

/* Everything near robot `self` that some sensor of it may reach, with the lower bound on its
 * distance from any apex on the rim: centre distance less the robot's radius and the object's
 * bounding radius. What lies beyond the longest range reads 0 in every sensor and is left out.
 * Returns the least bound (a lower bound on every candidate's distance). */
static double gather_candidates(neatm_world *w, const sim_robot *me, int self,
                                const grid_entry *near_robots, int n_near_robots,
                                const grid_entry *near_blocks, int n_near_blocks)
{
    sim_candidates *seen = &w->seen;
    double r = w->radius, reach = sim_body_of(w, self)->max_range;
    /* Branch-free filters: write every candidate, keep it by advancing the count (the robot
     * itself is skipped first: its bound must not count as the nearest). */
    int n = 0;
    double nearest = INFINITY;
    if (!near_robots) {
        for (int j = 0; j < w->n_robots; j++) {
            if (j == self)
                continue;
            n += put_candidate(seen, n, me, r, reach, w->robots[j].x, w->robots[j].y, -1.0,
                               &nearest);
        }
        for (int b = 0; b < w->n_blocks; b++)
            n += put_candidate(seen, n, me, r, reach, w->blocks[b].x, w->blocks[b].y,
                               w->blocks[b].half, &nearest);
    } else {
        for (int k = 0; k < n_near_robots; k++) {
            if (near_robots[k].index == self)
                continue;
            n += put_candidate(seen, n, me, r, reach, near_robots[k].x, near_robots[k].y, -1.0,
                               &nearest);
        }
        for (int k = 0; k < n_near_blocks; k++)
            n += put_candidate(seen, n, me, r, reach, near_blocks[k].x, near_blocks[k].y,
                               near_blocks[k].half, &nearest);
    }
    seen->n = n;
    return nearest;
}

/* Near to far, so that each cone stops at the first bound above its best distance. */
static void order_candidates(sim_candidates *seen, double reach)
{
    int n = seen->n;
    int start[SENSE_BINS + 1] = {0};
    double per_bin = SENSE_BINS / (reach > 0.0 ? reach : 1.0);
    for (int k = 0; k < n; k++) {
        double bound = seen->bound[k];
        int b = bound > 0.0 ? (int)(bound * per_bin) : 0;
        b = b < SENSE_BINS ? b : SENSE_BINS - 1;
        seen->bin[k] = (unsigned char)b;
        start[b + 1]++;
    }
    for (int b = 0; b < SENSE_BINS; b++)
        start[b + 1] += start[b];
    for (int k = 0; k < n; k++)
        seen->order[start[seen->bin[k]]++] = k;
    double least = INFINITY;
    for (int k = n - 1; k >= 0; k--) {
        double bound = seen->bound[seen->order[k]];
        least = bound < least ? bound : least;
        seen->later_min[k] = least;
    }
}

/* The exact distance from the apex to candidate j within the cone, or a value above the
 * range if the cone misses it. */
static double exact_distance(const sim_candidates *seen, int j, const cone *c, double r)
{
    return seen->half[j] < 0.0 ? cone_to_disc(c, seen->x[j], seen->y[j], r)
                               : cone_to_square(c, seen->x[j], seen->y[j], seen->half[j]);
}

/* Whether candidate j may be seen: within limit by its bound, and not rejected by the exact
 * tests' own first test (sim_cone.h misses_cone, the same expressions), so that skipping what
 * this rejects changes no distance. Branch-free: one branch on its result. */
static int may_see(const sim_candidates *seen, int j, const cone *c, double limit)
{
    double dx = seen->x[j] - c->ax, dy = seen->y[j] - c->ay, e = -seen->extent[j];
    return (seen->bound[j] <= limit) & (dx * -c->e1y + dy * c->e1x >= e) &
           (dx * c->e2y - dy * c->e2x >= e);
}

/* The distance from the apex to the nearest candidate inside the cone, or d if none is nearer;
 * candidates whose bound exceeds limit are skipped (the answer then only needs to be right up
 * to limit). sorted: scan them in `order`, stopping where later_min exceeds the limit. */
static double nearest_in_cone(const sim_candidates *seen, int sorted, const cone *c, double r,
                              double d, double limit)
{
    for (int k = 0; k < seen->n; k++) {
        int j = k;
        if (sorted) {
            if (seen->later_min[k] > limit)
                break;
            j = seen->order[k];
        }
        if (!may_see(seen, j, c, limit)) /* one branch, mostly taken for a narrow cone */
            continue;
        double dj = exact_distance(seen, j, c, r);
        if (dj < d) {
            d = dj;
            limit = d < limit ? d : limit;
        }
    }
    return d;
}

void sim_sense(neatm_world *w, int i, const grid_entry *near_robots, int n_near_robots,
               const grid_entry *near_blocks, int n_near_blocks, double *values)
{
    const sim_robot *me = &w->robots[i];
    double r = w->radius;
    double nearest =
        gather_candidates(w, me, i, near_robots, n_near_robots, near_blocks, n_near_blocks);
    const sim_candidates *seen = &w->seen;
    const sim_body *body = sim_body_of(w, i);
    int n_sensors = body->morphology.n_sensors;
    int sorted = seen->n > SORT_MIN_CANDIDATES && n_sensors >= SORT_MIN_SENSORS;
    if (sorted)
        order_candidates(&w->seen, body->max_range);
    /* How close any apex on the rim comes to a wall. */
    double wall_gap = me->x < me->y ? me->x : me->y;
    if (w->def.width - me->x < wall_gap)
        wall_gap = w->def.width - me->x;
    if (w->def.height - me->y < wall_gap)
        wall_gap = w->def.height - me->y;
    wall_gap -= r + BOUND_SLACK;
    for (int s = 0; s < n_sensors; s++) {
        const sim_sensor *ss = &body->sensors[s];
        int near_wall = wall_gap <= ss->range;
        values[s] = 0.0;
        if (nearest > ss->range && !near_wall)
            continue; /* nothing in reach: no need to build the cone */
        cone c = sim_robot_cone(me, ss, r);
        double d = near_wall ? cone_to_walls(&c, w->def.width, w->def.height) : INFINITY;
        /* Beyond the range every distance reads 0: nothing there needs to be looked at. */
        d = nearest_in_cone(seen, sorted, &c, r, d, d < ss->range ? d : ss->range);
        values[s] = response(ss->type, w->def.ir_response, d, ss->range);
    }
    const neatm_sim_def *def = &w->def;
    int in_zone = me->x >= def->zone_x0 && me->x <= def->zone_x1 && me->y >= def->zone_y0 &&
                  me->y <= def->zone_y1;
    values[n_sensors] = in_zone ? 1.0 : 0.0;
}
