/* What a body's sensors read: per cone the nearest object (the candidates of
 * sim_candidates.c, scanned near to far or through the filter of sim_kernels.h) and wall. */
#include "sim_candidates.h"
#include "sim_kernels.h"
#include "sim_internal.h"
#include "sensor_types.h"

#include <math.h>
#include <stdlib.h>

/* What a cone reads with its nearest object at distance d (docs/model.md section 3, Sensors):
 * its type's curve within the range, 0 past it. A type that sees no object reads 0 here; its
 * own sense overwrites that (sense_by_pose). */
static double response(int type, const neatm_sim_def *def, double d, double range)
{
    if (d > range)
        return 0.0;
    const neatm_sensor_type_info *row = sensor_rows[type];
    return row->read ? row->read(def, d, range) : 0.0;
}

/* The exact distance from the apex to candidate j within the cone, or a value above the
 * range if the cone misses it. */
static inline __attribute__((always_inline)) double
exact_distance(const sim_candidates *seen, int j, const cone *c, double r)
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

/* A wide cone: the candidates near to far (sim_order), bin by bin, stopping at the first bin
 * whose edge (a lower bound on it and every later bin) is beyond the limit; returns the nearest distance, or d if none is
 * nearer. */
static inline __attribute__((always_inline)) double scan_sorted(const sim_candidates *seen, const cone *c,
                                                    double r, double d, double limit)
{
    for (int q = 0; q < SIM_SORT_BINS && seen->edge[q] <= limit; q++) {
        for (int j = seen->head[q]; j >= 0; j = seen->next[j]) {
            if (!may_see(seen, j, c, limit)) /* one branch, mostly taken */
                continue;
            double dj = exact_distance(seen, j, c, r);
            if (dj < d) {
                d = dj;
                limit = d < limit ? d : limit;
            }
        }
    }
    return d;
}

/* A few candidates (the grid's neighbours): one pass, each tested where it comes. */
static double scan_few(const sim_candidates *seen, const cone *c, double r, double d,
                       double limit)
{
    for (int j = 0; j < seen->n; j++) {
        if (!may_see(seen, j, c, limit)) /* one branch, mostly taken */
            continue;
        double dj = exact_distance(seen, j, c, r);
        if (dj < d) {
            d = dj;
            limit = d < limit ? d : limit;
        }
    }
    return d;
}

/* Any other cone: the filter over every candidate (sim_kernels.h), then the exact tests of
 * those it passes, the least bound first, the others only while their bound is within the
 * best distance so far. */
static __attribute__((noinline)) double scan_filtered(neatm_world *w, const cone *c, double d,
                                                      double limit)
{
    const sim_candidates *seen = &w->seen;
    uint64_t *passed = seen->passed;
#ifdef NEATM_HAVE_AVX2
    int m = w->vector ? sim_filter_avx2(seen, c, limit, passed)
                      : sim_filter_portable(seen, c, limit, passed);
#else
    int m = sim_filter_portable(seen, c, limit, passed);
#endif
    if (m == 0)
        return d;
    const double *bound = seen->bound;
    const int words = sim_words(seen->n);
    int first = -1;
    double least = INFINITY;
    for (int k = 0; k < words; k++)
        for (uint64_t bits = passed[k]; bits; bits &= bits - 1) {
            int j = 64 * k + __builtin_ctzll(bits);
            first = bound[j] < least ? j : first;
            least = bound[j] < least ? bound[j] : least;
        }
    /* That least bound's candidate first, then the others while their bound is within the
     * best distance so far (the order changes no reading, only what is skipped). */
    if (first >= 0) {
        double dj = exact_distance(seen, first, c, w->radius);
        if (dj < d) {
            d = dj;
            limit = d < limit ? d : limit;
        }
    }
    for (int k = 0; k < words; k++)
        for (uint64_t bits = passed[k]; bits; bits &= bits - 1) {
            int j = 64 * k + __builtin_ctzll(bits);
            if (j == first || bound[j] > limit)
                continue;
            double dj = exact_distance(seen, j, c, w->radius);
            if (dj < d) {
                d = dj;
                limit = d < limit ? d : limit;
            }
        }
    return d;
}

/* The walls' distance to the cone, where any apex may be near a wall. */
static inline double walls_distance(const neatm_world *w, const cone *c, int near_wall)
{
    return near_wall ? cone_to_walls(c, w->def.width, w->def.height) : INFINITY;
}

/* Every cone of a robot with few candidates (the grid's neighbours): the walls first (their
 * distance limits the scan), then one plain pass. The cone never leaves this function, so
 * that it stays in registers (passed to a function that is not inlined, it was built in
 * memory, which cost env1_fixed 10%). */
static void sense_few(neatm_world *w, const sim_robot *me, const sim_body *body,
                      double nearest, double wall_gap, double *values)
{
    for (int s = 0; s < body->morphology.n_sensors; s++) {
        const sim_sensor *ss = &body->sensors[s];
        int near_wall = wall_gap <= ss->range;
        values[s] = 0.0;
        if (nearest > ss->range && !near_wall)
            continue; /* nothing in reach: no need to build the cone */
        cone c;
        sim_robot_cone_to(me, ss, w->radius, &c);
        double d = walls_distance(w, &c, near_wall);
        /* Beyond the range every distance reads 0: nothing there needs to be looked at. */
        double limit = d < ss->range ? d : ss->range;
        d = scan_few(&w->seen, &c, w->radius, d, limit);
        values[s] = response(ss->type, &w->def, d, ss->range);
    }
}

/* Every cone of a robot with many candidates: the walls first, then the wide cones of a
 * sorting body near to far, the others through the filter. */
static void sense_many(neatm_world *w, const sim_robot *me, const sim_body *body,
                       double nearest, double wall_gap, int sorted, double *values)
{
    for (int s = 0; s < body->morphology.n_sensors; s++) {
        const sim_sensor *ss = &body->sensors[s];
        int near_wall = wall_gap <= ss->range;
        values[s] = 0.0;
        if (nearest > ss->range && !near_wall)
            continue;
        cone c;
        sim_robot_cone_to(me, ss, w->radius, &c);
        double d = walls_distance(w, &c, near_wall);
        double limit = d < ss->range ? d : ss->range;
        d = sorted && ss->wide ? scan_sorted(&w->seen, &c, w->radius, d, limit)
                               : scan_filtered(w, &c, d, limit);
        values[s] = response(ss->type, &w->def, d, ss->range);
    }
}

/* The sensors whose type sees no object (the light sensor: lib/sensor_light.c) read what
 * their own sense says of where they are; the scans above gave them 0. */
static void sense_by_pose(const neatm_world *w, const sim_robot *me, const sim_body *body,
                          double *values)
{
    for (int s = 0; s < body->morphology.n_sensors; s++) {
        const sim_sensor *ss = &body->sensors[s];
        const neatm_sensor_type_info *row = sensor_rows[ss->type];
        if (!row->sense)
            continue;
        cone c;
        sim_robot_cone_to(me, ss, w->radius, &c);
        neatm_sensor_pose pose = {c.ax, c.ay, c.ux, c.uy,
                                  0.5 * body->morphology.fov[ss->type], ss->range};
        values[s] = row->sense(&w->def, &pose);
    }
}

void sim_sense(neatm_world *w, int i, const grid_entry *near_robots, int n_near_robots,
               const grid_entry *near_blocks, int n_near_blocks, double *values)
{
    const sim_robot *me = &w->robots[i];
    double r = w->radius;
    double nearest = near_robots ? sim_gather_near(w, me, i, near_robots, n_near_robots,
                                                   near_blocks, n_near_blocks)
                                 : sim_gather_all(w, i);
    const sim_body *body = sim_body_of(w, i);
    int n_sensors = body->morphology.n_sensors;
    /* How close any apex on the rim comes to a wall. */
    double wall_gap = me->x < me->y ? me->x : me->y;
    if (w->def.width - me->x < wall_gap)
        wall_gap = w->def.width - me->x;
    if (w->def.height - me->y < wall_gap)
        wall_gap = w->def.height - me->y;
    wall_gap -= r + BOUND_SLACK;
    if (w->seen.n < SIM_FILTER_MIN_CANDIDATES) {
        sense_few(w, me, body, nearest, wall_gap, values);
    } else {
        int sorted = body->sorted && w->seen.n > SIM_SORT_MIN_CANDIDATES;
        if (sorted)
            sim_order(&w->seen, body->max_range, w->vector);
        sense_many(w, me, body, nearest, wall_gap, sorted, values);
    }
    sense_by_pose(w, me, body, values);
    const neatm_sim_def *def = &w->def;
    int in_zone = me->x >= def->zone_x0 && me->x <= def->zone_x1 && me->y >= def->zone_y0 &&
                  me->y <= def->zone_y1;
    values[n_sensors] = in_zone ? 1.0 : 0.0;
}
