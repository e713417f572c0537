/* Exact sensing geometry: the nearest point of a shape inside a sensor cone. Inline, because
 * the sensing loop runs these for every candidate of every cone of every robot-step: a call
 * across files (through the PLT of a shared library) cost more than most of the tests. */
#ifndef NEATM_SIM_CONE_H
#define NEATM_SIM_CONE_H

#include "sim_geom.h"

#include <math.h>

/* A cone: apex, unit axis, unit edge directions (axis turned by -+half angle), cos of the
 * half angle, length. */
typedef struct cone {
    double ax, ay;
    double ux, uy;
    double e1x, e1y, e2x, e2y;
    double cos_half;
    double range;
} cone;

static inline int in_cone(const cone *c, double dx, double dy, double len)
{
    return dx * c->ux + dy * c->uy >= len * c->cos_half;
}

/* Distance along a unit ray from the apex to a circle, or INFINITY. */
static inline double ray_circle(double ax, double ay, double ex, double ey, double cx,
                                double cy, double r)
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
static inline int misses_cone(const cone *c, double dx, double dy, double r)
{
    return (dx * -c->e1y + dy * c->e1x < -r) | (dx * c->e2y - dy * c->e2x < -r);
}

/* Distance from the apex to the nearest point of a shape inside the cone, or a value above
 * the range when the cone misses it. The shapes are convex and the cone is convex (half angle
 * at most pi/2), so the nearest point is either the shape's own nearest point (if the cone
 * holds its direction) or lies on one of the cone's two edges. */
static inline double cone_to_disc(const cone *c, double cx, double cy, double r)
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
static inline double ray_square(const cone *c, double ex, double ey, double cx, double cy,
                                double h)
{
    double t = sweep_box(c->ax, c->ay, ex * c->range, ey * c->range, cx, cy, h, h);
    return t <= 1.0 ? t * c->range : INFINITY;
}

static inline double cone_to_square(const cone *c, double cx, double cy, double h)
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

/* Pairs of doubles (GCC's and Clang's vector extension: SSE2 on x86-64, plain code where
 * there is no such unit). Each lane rounds as the same scalar expression does. */
typedef double sim_v2 __attribute__((vector_size(16)));

/* One wall: the half-plane beyond it at distance dist from the apex, where a is the cone
 * axis's and s1, s2 its edges' components along the wall's outward normal. */
static inline double cone_to_wall(const cone *c, double a, double s1, double s2, double dist)
{
    if (dist > c->range)
        return INFINITY;
    if (a >= c->cos_half)
        return dist;
    double best = INFINITY;
    if (s1 > 0.0)
        best = dist / s1;
    if (s2 > 0.0 && dist / s2 < best)
        best = dist / s2;
    return best;
}

/* The outside of the arena [0, w] x [0, h]: its four walls, outward normals (-1, 0), (1, 0),
 * (0, -1) and (0, 1). A component along a normal is the vector's coordinate or its negation:
 * the same value as the dot product n.v (which adds a product with 0: the same but for the
 * sign of a zero, which no test below sees), without the multiplications. */
static inline double cone_to_walls(const cone *c, double w, double h)
{
    double east = w - c->ax, north = h - c->ay;
    if (c->ax > c->range && east > c->range && c->ay > c->range && north > c->range)
        return INFINITY; /* the usual case, decided in four comparisons */
    double d = cone_to_wall(c, -c->ux, -c->e1x, -c->e2x, c->ax);
    double k = cone_to_wall(c, c->ux, c->e1x, c->e2x, east);
    if (k < d)
        d = k;
    k = cone_to_wall(c, -c->uy, -c->e1y, -c->e2y, c->ay);
    if (k < d)
        d = k;
    k = cone_to_wall(c, c->uy, c->e1y, c->e2y, north);
    return k < d ? k : d;
}

#endif
