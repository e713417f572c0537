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

#endif
