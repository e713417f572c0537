/* The light sensor (docs/model.md 3.13): it sees the gathering zone alone, through robots and
 * blocks, as if the zone were lit. It reads 1 - d / range, d the distance from its apex to the
 * nearest point of the zone inside its cone; 1 with its apex in the zone, 0 when no point of
 * the zone lies in the cone within the range. */
#include "sensor_types.h"
#include "neatm/sim.h"

#include <math.h>

/* How far along the ray from (x, y) in direction (dx, dy) it first meets the rectangle
 * [x0, x1] x [y0, y1] (slabs), or INFINITY if it never does. */
static double ray_to_box(double x, double y, double dx, double dy, double x0, double y0,
                         double x1, double y1)
{
    double near = 0.0, far = INFINITY;
    const double origin[2] = {x, y}, dir[2] = {dx, dy}, lo[2] = {x0, y0}, hi[2] = {x1, y1};
    for (int k = 0; k < 2; k++) {
        if (dir[k] == 0.0) {
            if (origin[k] < lo[k] || origin[k] > hi[k])
                return INFINITY;
            continue;
        }
        double a = (lo[k] - origin[k]) / dir[k], b = (hi[k] - origin[k]) / dir[k];
        if (a > b) {
            double t = a;
            a = b;
            b = t;
        }
        near = a > near ? a : near;
        far = b < far ? b : far;
    }
    return near <= far ? near : INFINITY;
}

/* The cone with half angle at most pi/2 is convex, and so is the zone: the nearest point of
 * both is the zone's nearest point when the cone holds it, else on one of the cone's two edge
 * rays, where it is the ray's entry into the zone. */
static double light_sense(const neatm_sim_def *def, const neatm_sensor_pose *p)
{
    double x0 = def->zone_x0, y0 = def->zone_y0, x1 = def->zone_x1, y1 = def->zone_y1;
    double cx = p->x < x0 ? x0 : p->x > x1 ? x1 : p->x;
    double cy = p->y < y0 ? y0 : p->y > y1 ? y1 : p->y;
    double vx = cx - p->x, vy = cy - p->y, d = sqrt(vx * vx + vy * vy);
    double half = p->half_fov < M_PI / 2 ? p->half_fov : M_PI / 2;
    if (!(vx * p->ux + vy * p->uy >= d * cos(half))) {
        double c = cos(half), s = sin(half);
        double e1 = ray_to_box(p->x, p->y, p->ux * c - p->uy * s, p->ux * s + p->uy * c, x0, y0,
                               x1, y1);
        double e2 = ray_to_box(p->x, p->y, p->ux * c + p->uy * s, -p->ux * s + p->uy * c, x0,
                               y0, x1, y1);
        d = e1 < e2 ? e1 : e2;
    }
    return d <= p->range ? 1.0 - d / p->range : 0.0;
}

const neatm_sensor_type_info sensor_light = {
    .name = "light", .label = "light", .colour = "#9467bd", .colour_name = "purple",
    .response = "1 - d / range, d to the nearest point of the gathering zone in the cone "
                "(robots and blocks do not hide it); 0 if none within the range",
    .fov_max = M_PI + 1e-9, .range_max = 1.0, .cone_fill = 0.12, .cone_edge = 0.5,
    .sense = light_sense,
    .start = 0, .add = 0.0, .weight_sigma = 0.2,
    .source = "ours (issue 23: a sensor type added as one file); unused unless a spec starts "
              "or adds it",
};
