/* Double pole balancing (lib/task_pole.c): the cart's physics, exposed for the unit tests. */
#ifndef NEATM_TASK_POLE_H
#define NEATM_TASK_POLE_H

#include "neatm/network.h"

/* The state, in the order of NEAT's own code: cart position (m) and velocity, long pole
 * angle (rad from upright) and angular velocity, short pole angle and angular velocity. */
enum { POLE_X, POLE_X_DOT, POLE_THETA1, POLE_THETA1_DOT, POLE_THETA2, POLE_THETA2_DOT,
       POLE_STATE };

#define POLE_TAU 0.01          /* seconds per Runge-Kutta step; the network acts every 2 */
#define POLE_FORCE_MAG 10.0    /* newtons: the force is (output - 0.5) * 2 * this */

/* d/dt of the state under a force (newtons): Wieland's equations as in NEAT's own code. */
void pole_derivatives(const double *s, double force, double *ds);
/* One fourth-order Runge-Kutta step of POLE_TAU seconds, in place. */
void pole_rk4(double *s, double force);
/* Whether the cart has left the track (|x| > 2.4 m) or a pole has fallen past 36 degrees. */
int pole_failed(const double *s);

/* The start state of every evolution trial (and of the 100,000-step test): the long pole at
 * 0.07 rad, everything else 0. */
void pole_start_state(double *s);
/* Start k (0 <= k < 625) of the generalisation test. */
void pole_generalisation_state(int k, double *s);
/* Steps (of at most max_steps) the network keeps both poles up from s, which it changes.
 * velocities: the network sees them (6 inputs) or not (3). jiggle, if not NULL, receives the
 * sum of |x| + |x'| + |theta1| + |theta1'| over the last 100 steps balanced (fewer if fewer).
 * A network of another shape balances 0 steps. */
int pole_balance(neatm_network *net, int velocities, double *s, int max_steps, double *jiggle);
/* The non-Markov fitness of a trial of 1000 steps: Gruau et al.'s 0.1 f1 + 0.9 f2. */
double pole_damping_fitness(int steps, double jiggle);

#endif
