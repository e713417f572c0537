/* The simulator's boundary checks, like Box2D's B2_CHECK_DEF and b2IsValidFloat: the public
 * entry points call these first, so that a bad def, body, position or index is refused with a
 * reason and never reaches the world's arrays. */
#ifndef NEATM_SIM_CHECK_H
#define NEATM_SIM_CHECK_H

#include "neatm/sim.h"

#include <math.h>

/* The one table of the simulator's limits, each as min, max, min_open, max_open (an open bound
 * is excluded). neatm_sim_def_check and neatm_morphology_check read it, and so do the spec
 * schema's rows for the same fields, so that a spec that loads always makes a world. */
#define SIM_LIMIT_ARENA 0, INFINITY, 1, 1          /* width, height: finite, > 0 */
#define SIM_LIMIT_FINITE -INFINITY, INFINITY, 1, 1 /* the zone's corners (then: in the arena) */
#define SIM_LIMIT_COUNT 0, 10000, 0, 0             /* robots, blocks of one type: each robot
                                                    * senses the others every step (paper: 20, 15) */
#define SIM_LIMIT_BLOCK_SIZE 0, INFINITY, 1, 1     /* (then: fits the arena) */
#define SIM_LIMIT_BLOCK_NEEDED 1, 100000, 0, 0     /* no more than the most robots */
#define SIM_LIMIT_BLOCK_VALUE 0, 1e9, 0, 0         /* the total stays finite */
#define SIM_LIMIT_ROBOT_DIAMETER 0, 0.1, 1, 0      /* (then: fits the arena) */
#define SIM_LIMIT_GRIP_DISTANCE 0, 0.1, 0, 0
#define SIM_LIMIT_MAX_STEP 0, 1, 1, 0
#define SIM_LIMIT_MOTION 0, 1, 0, 0                /* a neatm_motion */
#define SIM_LIMIT_WHEEL_BASE 0, 0.1, 1, 0
#define SIM_LIMIT_SENSING 0, 1, 0, 0               /* a neatm_sensing */
#define SIM_LIMIT_IR_RESPONSE 0, 1, 0, 0           /* a neatm_ir_response */
#define SIM_LIMIT_GRIP 0, 1, 0, 0                  /* a neatm_grip */
#define SIM_LIMIT_GRIP_WIDTH 0, 0.1, 1, 0
#define SIM_LIMIT_STEPS 1, 1e6, 0, 0               /* the paper: 10^4 */
#define SIM_LIMIT_WAIT_FOR_HELP -1, 1e6, 0, 0      /* -1: forever */
#define SIM_LIMIT_ENERGY_CAPACITY 0, 1e9, 0, 0   /* steps of idle drain; 0: no battery */
#define SIM_LIMIT_ENERGY_COST 0, 1e6, 0, 0       /* each coefficient of a body's cost */
#define SIM_LIMIT_FOV 0, M_PI + 1e-9, 1, 0         /* pi, with room for pi written in decimal */
#define SIM_LIMIT_RANGE 0, 1, 1, 0
#define SIM_LIMIT_BEARING -M_PI - 1e-9, M_PI + 1e-9, 0, 0          /* pi written in decimal */
#define SIM_LIMIT_ORIENTATION -M_PI / 2 - 1e-9, M_PI / 2 + 1e-9, 0, 0

/* Both neatm_sim_def_check and neatm_morphology_check: 0, or -1 with the first reason. */
int sim_check_defs(const neatm_sim_def *def, const neatm_morphology *m, neatm_status *status);
/* May a robot be placed at this pose, a block of this type at (x, y)? */
int sim_pose_ok(double x, double y, double heading);
int sim_block_ok(int type, double x, double y);
/* Is i a robot (k a block) of w? Never for a NULL world. */
int sim_has_robot(const neatm_world *w, int i);
int sim_has_block(const neatm_world *w, int k);
/* What the accessors answer for an index outside the world (or a NULL world). */
neatm_robot_state sim_no_robot(void);
neatm_block_state sim_no_block(void);
/* NaN for every sensor value; writes nothing when w or values is NULL. */
void sim_no_sense(const neatm_world *w, double *values);

#endif
