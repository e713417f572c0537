/* Robot bodies and what their sensors read. */
#include "sim_internal.h"

#include <math.h>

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

void sim_sense(const neatm_world *w, int i, const int *robots, int n_robots, const int *blocks,
               int n_blocks, double *values)
{
    const sim_robot *me = &w->robots[i];
    double r = w->radius;
    for (int s = 0; s < w->morphology.n_sensors; s++) {
        const sim_sensor *ss = &w->sensors[s];
        /* Rotate the body-frame directions by the heading (a complex product). */
        cone c;
        c.ax = me->x + r * (me->hx * ss->rim_x - me->hy * ss->rim_y);
        c.ay = me->y + r * (me->hy * ss->rim_x + me->hx * ss->rim_y);
        c.ux = me->hx * ss->axis_x - me->hy * ss->axis_y;
        c.uy = me->hy * ss->axis_x + me->hx * ss->axis_y;
        c.e1x = me->hx * ss->e1_x - me->hy * ss->e1_y;
        c.e1y = me->hy * ss->e1_x + me->hx * ss->e1_y;
        c.e2x = me->hx * ss->e2_x - me->hy * ss->e2_y;
        c.e2y = me->hy * ss->e2_x + me->hx * ss->e2_y;
        c.cos_half = ss->cos_half;
        c.range = ss->range;
        double d = cone_to_walls(&c, w->def.width, w->def.height);
        for (int k = 0; k < n_robots; k++) {
            int j = robots[k];
            if (j == i)
                continue;
            double dj = cone_to_disc(&c, w->robots[j].x, w->robots[j].y, r);
            if (dj < d)
                d = dj;
        }
        for (int k = 0; k < n_blocks; k++) {
            const sim_block *b = &w->blocks[blocks[k]];
            double db = cone_to_square(&c, b->x, b->y, b->half);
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
