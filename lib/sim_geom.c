#include "sim_geom.h"

#include <math.h>

double sweep_circle(double px, double py, double vx, double vy, double cx, double cy, double R)
{
    double dx = px - cx, dy = py - cy;
    double b = dx * vx + dy * vy;
    double c = dx * dx + dy * dy - R * R;
    if (b >= 0.0)
        return NO_HIT; /* moving away (or not at all) */
    if (c <= 0.0)
        return 0.0; /* touching or inside, moving inward */
    double a = vx * vx + vy * vy;
    double disc = b * b - a * c;
    if (disc < 0.0)
        return NO_HIT;
    double t = (-b - sqrt(disc)) / a;
    return t <= 1.0 ? t : NO_HIT;
}

double sweep_box(double px, double py, double vx, double vy, double cx, double cy, double hx,
                 double hy)
{
    double t_enter = -INFINITY, t_exit = INFINITY;
    double p[2] = {px - cx, py - cy}, v[2] = {vx, vy}, h[2] = {hx, hy};
    for (int k = 0; k < 2; k++) {
        if (v[k] == 0.0) {
            if (p[k] < -h[k] || p[k] > h[k])
                return NO_HIT;
            continue;
        }
        double t1 = (-h[k] - p[k]) / v[k], t2 = (h[k] - p[k]) / v[k];
        if (t1 > t2) {
            double s = t1;
            t1 = t2;
            t2 = s;
        }
        if (t1 > t_enter)
            t_enter = t1;
        if (t2 < t_exit)
            t_exit = t2;
    }
    if (t_enter > t_exit || t_exit <= 0.0)
        return NO_HIT; /* missed, behind, or leaving from the boundary */
    if (t_enter < 0.0)
        return 0.0; /* starts inside and goes further in */
    return t_enter <= 1.0 ? t_enter : NO_HIT;
}

double sweep_disc_square(double px, double py, double vx, double vy, double r, double cx,
                         double cy, double h)
{
    /* The rounded square is the union of two crossed rectangles and four corner circles;
     * the first contact with a union is the earliest contact with any part. */
    double t = sweep_box(px, py, vx, vy, cx, cy, h + r, h);
    double t2 = sweep_box(px, py, vx, vy, cx, cy, h, h + r);
    if (t2 < t)
        t = t2;
    for (int sx = -1; sx <= 1; sx += 2) {
        for (int sy = -1; sy <= 1; sy += 2) {
            double tc = sweep_circle(px, py, vx, vy, cx + sx * h, cy + sy * h, r);
            if (tc < t)
                t = tc;
        }
    }
    return t;
}
