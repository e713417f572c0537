/* Exact geometry for the simulator: swept motion (time of first contact) and the nearest
 * point of a shape inside a sensor cone. Motions are p + t*v for t in [0, 1]; NO_HIT is
 * returned when nothing is touched on the way. */
#ifndef NEATM_SIM_GEOM_H
#define NEATM_SIM_GEOM_H

#define NO_HIT 2.0

/* A point moving by v against a circle of radius R at (cx, cy). Starting on or inside the
 * circle counts as a hit at 0 only when moving inward, so touching objects can part. */
double sweep_circle(double px, double py, double vx, double vy, double cx, double cy, double R);
/* A point moving by v against the axis-aligned box |x - cx| <= hx, |y - cy| <= hy. */
double sweep_box(double px, double py, double vx, double vy, double cx, double cy, double hx,
                 double hy);
/* A disc of radius r moving by v against the square of half side h at (cx, cy): the point
 * against the square grown by r with rounded corners. */
double sweep_disc_square(double px, double py, double vx, double vy, double r, double cx,
                         double cy, double h);

/* A cone: apex, unit axis, unit edge directions (axis turned by -+half angle), cos of the
 * half angle, length. */
typedef struct cone {
    double ax, ay;
    double ux, uy;
    double e1x, e1y, e2x, e2y;
    double cos_half;
    double range;
} cone;

/* Distance from the apex to the nearest point of a shape inside the cone, or a value above
 * the range when the cone misses it. The shapes are convex and the cone is convex (half angle
 * at most pi/2), so the nearest point is either the shape's own nearest point (if the cone
 * holds its direction) or lies on one of the cone's two edges. */
double cone_to_disc(const cone *c, double cx, double cy, double r);
double cone_to_square(const cone *c, double cx, double cy, double h);
/* The outside of the arena [0, w] x [0, h]: its four walls. */
double cone_to_walls(const cone *c, double w, double h);

#endif
