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

int neatm_morphology_inputs(const neatm_morphology *m)
{
    return m->n_sensors + 1;
}

/* Response curves (DESIGN 5): ultrasonic linear, IR a bounded inverse square. */
static double response(int type, double d, double range)
{
    if (d > range)
        return 0.0;
    if (type == NEATM_SENSOR_ULTRASONIC)
        return 1.0 - d / range;
    double d0 = 0.05 * range;
    if (d <= d0)
        return 1.0;
    double q = d0 / d;
    return q * q;
}

/* Copies of the positions each sensor type can reach, built once per robot step so that
 * every cone of that type loops over a short, contiguous list. */
static void gather_reachable(const neatm_world *w, const sim_robot *me, int self, int type,
                             const grid_entry *near_robots, int n_near_robots,
                             const grid_entry *near_blocks, int n_near_blocks, sim_seen *out)
{
    double r = w->radius, reach = 2.0 * r + w->morphology.range[type];
    /* Branch-free filters: write every candidate, keep it by advancing the count. Whether a
     * neighbour is in reach is a coin toss for the branch predictor. */
    int nr = 0, nb = 0;
    for (int k = 0; k < n_near_robots; k++) {
        const grid_entry *o = &near_robots[k];
        out->robot_xy[2 * nr] = o->x;
        out->robot_xy[2 * nr + 1] = o->y;
        nr += (o->index != self) & (fabs(o->x - me->x) <= reach) & (fabs(o->y - me->y) <= reach);
    }
    for (int k = 0; k < n_near_blocks; k++) {
        const grid_entry *o = &near_blocks[k];
        double gap = reach - r + 1.4142135623730951 * o->half;
        out->block_xyh[3 * nb] = o->x;
        out->block_xyh[3 * nb + 1] = o->y;
        out->block_xyh[3 * nb + 2] = o->half;
        nb += (fabs(o->x - me->x) <= gap) & (fabs(o->y - me->y) <= gap);
    }
    out->n_robots = nr;
    out->n_blocks = nb;
}

void sim_sense(neatm_world *w, int i, const grid_entry *near_robots, int n_near_robots,
               const grid_entry *near_blocks, int n_near_blocks, double *values)
{
    const sim_robot *me = &w->robots[i];
    double r = w->radius;
    sim_seen *seen = w->seen;
    int used[2] = {0, 0};
    for (int s = 0; s < w->morphology.n_sensors; s++)
        used[w->sensors[s].type] = 1;
    for (int t = 0; t < 2; t++)
        if (used[t])
            gather_reachable(w, me, i, t, near_robots, n_near_robots, near_blocks, n_near_blocks,
                             &seen[t]);
    double wall_reach = r + w->max_range;
    int near_wall = me->x <= wall_reach || me->y <= wall_reach ||
                    w->def.width - me->x <= wall_reach || w->def.height - me->y <= wall_reach;
    for (int s = 0; s < w->morphology.n_sensors; s++) {
        const sim_sensor *ss = &w->sensors[s];
        const sim_seen *list = &seen[ss->type];
        values[s] = 0.0;
        if (list->n_robots == 0 && list->n_blocks == 0 && !near_wall)
            continue; /* nothing in reach: no need to build the cone */
        cone c = sim_robot_cone(me, ss, r);
        double d = near_wall ? cone_to_walls(&c, w->def.width, w->def.height) : INFINITY;
        for (int k = 0; k < list->n_robots; k++) {
            double dj = cone_to_disc(&c, list->robot_xy[2 * k], list->robot_xy[2 * k + 1], r);
            if (dj < d)
                d = dj;
        }
        for (int k = 0; k < list->n_blocks; k++) {
            const double *b = &list->block_xyh[3 * k];
            double db = cone_to_square(&c, b[0], b[1], b[2]);
            if (db < d)
                d = db;
        }
        values[s] = response(ss->type, d, ss->range);
    }
    const neatm_sim_def *def = &w->def;
    int in_zone = me->x >= def->zone_x0 && me->x <= def->zone_x1 && me->y >= def->zone_y0 &&
                  me->y <= def->zone_y1;
    values[w->morphology.n_sensors] = in_zone ? 1.0 : 0.0;
}
