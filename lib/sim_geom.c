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

static int in_cone(const cone *c, double dx, double dy, double len)
{
    return dx * c->ux + dy * c->uy >= len * c->cos_half;
}

/* Distance along a unit ray from the apex to a circle, or INFINITY. */
static double ray_circle(double ax, double ay, double ex, double ey, double cx, double cy,
                         double r)
{
    double dx = ax - cx, dy = ay - cy;
    double b = dx * ex + dy * ey;
    double c = dx * dx + dy * dy - r * r;
    double disc = b * b - c;
    if (disc < 0.0)
        return INFINITY;
    double t = -b - sqrt(disc);
    if (t < 0.0)
        t = -b + sqrt(disc) >= 0.0 ? 0.0 : INFINITY;
    return t;
}

/* Is a disc of radius r at (dx, dy) from the apex wholly outside one of the two half-planes
 * whose intersection is the cone? A cheap, exact-enough rejection: it never rejects a shape
 * that meets the cone. */
static int misses_cone(const cone *c, double dx, double dy, double r)
{
    return (dx * -c->e1y + dy * c->e1x < -r) | (dx * c->e2y - dy * c->e2x < -r);
}

double cone_to_disc(const cone *c, double cx, double cy, double r)
{
    double dx = cx - c->ax, dy = cy - c->ay;
    double d2 = dx * dx + dy * dy, reach = c->range + r;
    if ((d2 > reach * reach) | misses_cone(c, dx, dy, r)) /* one branch, mostly taken */
        return INFINITY;
    double len = sqrt(d2);
    double nearest = len - r;
    if (nearest > c->range)
        return INFINITY;
    if (nearest <= 0.0)
        return 0.0;
    if (in_cone(c, dx, dy, len))
        return nearest;
    double t1 = ray_circle(c->ax, c->ay, c->e1x, c->e1y, cx, cy, r);
    double t2 = ray_circle(c->ax, c->ay, c->e2x, c->e2y, cx, cy, r);
    return t1 < t2 ? t1 : t2;
}

/* Distance along a unit ray from the apex to an axis-aligned square, or INFINITY. */
static double ray_square(const cone *c, double ex, double ey, double cx, double cy, double h)
{
    double t = sweep_box(c->ax, c->ay, ex * c->range, ey * c->range, cx, cy, h, h);
    return t <= 1.0 ? t * c->range : INFINITY;
}

double cone_to_square(const cone *c, double cx, double cy, double h)
{
    if (misses_cone(c, cx - c->ax, cy - c->ay, 1.4142135623730951 * h))
        return INFINITY;
    double qx = c->ax < cx - h ? cx - h : c->ax > cx + h ? cx + h : c->ax;
    double qy = c->ay < cy - h ? cy - h : c->ay > cy + h ? cy + h : c->ay;
    double dx = qx - c->ax, dy = qy - c->ay;
    double d2 = dx * dx + dy * dy;
    if (d2 > c->range * c->range)
        return INFINITY;
    if (d2 == 0.0)
        return 0.0;
    double len = sqrt(d2);
    if (in_cone(c, dx, dy, len))
        return len;
    double t1 = ray_square(c, c->e1x, c->e1y, cx, cy, h);
    double t2 = ray_square(c, c->e2x, c->e2y, cx, cy, h);
    return t1 < t2 ? t1 : t2;
}

/* One wall: the half-plane beyond it, with outward normal (nx, ny) at distance dist. */
static double cone_to_wall(const cone *c, double nx, double ny, double dist)
{
    if (dist > c->range)
        return INFINITY;
    if (nx * c->ux + ny * c->uy >= c->cos_half)
        return dist;
    double best = INFINITY;
    double s1 = c->e1x * nx + c->e1y * ny, s2 = c->e2x * nx + c->e2y * ny;
    if (s1 > 0.0)
        best = dist / s1;
    if (s2 > 0.0 && dist / s2 < best)
        best = dist / s2;
    return best;
}

double cone_to_walls(const cone *c, double w, double h)
{
    double east = w - c->ax, north = h - c->ay;
    if (c->ax > c->range && east > c->range && c->ay > c->range && north > c->range)
        return INFINITY; /* the usual case, decided in four comparisons */
    double d = cone_to_wall(c, -1.0, 0.0, c->ax);
    double k = cone_to_wall(c, 1.0, 0.0, east);
    if (k < d)
        d = k;
    k = cone_to_wall(c, 0.0, -1.0, c->ay);
    if (k < d)
        d = k;
    k = cone_to_wall(c, 0.0, 1.0, north);
    return k < d ? k : d;
}
