/* The collective gathering simulator (paper sections III-IV, docs/model.md sections 1-5): a
 * continuous, kinematic 2D world of disc robots and square blocks. It knows nothing of NEAT:
 * a controller is any function from sensor values to two motor outputs.
 *
 * Bad input is refused at the boundary, never simulated: a def or morphology outside the limits
 * noted on its fields, a non-finite position, an unknown type. A NULL world (or other NULL
 * pointer) and an index outside [0, count) are refused too, with the value each function
 * documents; nothing reads past the world's arrays. */
#ifndef NEATM_SIM_H
#define NEATM_SIM_H

#include "neatm/export.h"
#include "neatm/status.h"

#include <stdint.h>
#include <stdio.h>

#include "neatm/body.h"

/* Block types, small to large, indices into neatm_block_types(). */
#define NEATM_BLOCK_TYPES 3
typedef struct neatm_block_type_info {
    const char *name;            /* in files and spec keys: "small" */
    const char *colour;          /* in pictures, and in their legends */
    const char *colour_name;
} neatm_block_type_info;
NEATM_API const neatm_block_type_info *neatm_block_types(int type);

enum { NEATM_BLOCK_SMALL = 0, NEATM_BLOCK_MEDIUM = 1, NEATM_BLOCK_LARGE = 2 };

/* How a robot's two outputs move it (docs/model.md, 2). */
typedef enum neatm_motion {
    /* Two wheel motors: o1, o2 drive the left and right wheels at max_step * (2o - 1); the robot
     * moves along the chord of the arc and turns by (vR - vL) / wheel_base. The default. */
    NEATM_MOTION_DIFFERENTIAL = 0,
    /* The earlier model, for comparison only: displacement max_step * (o1 - 0.5, o2 - 0.5) in
     * the robot's frame, the robot turning to face it. */
    NEATM_MOTION_VECTOR = 1
} neatm_motion;

/* When robots sense and in what order they move (docs/model.md 2.1). */
typedef enum neatm_sensing {
    /* Every free robot senses and decides on the world as it was when the step began; then
     * the robots move one at a time, each move swept against the others' current positions,
     * in an order drawn every step from the world's order stream (neatm_world_seed_order).
     * The authors' code (MASON steppables, physics after every robot's step). The default. */
    NEATM_SENSING_SNAPSHOT = 0,
    /* Each free robot in index order senses, decides and moves: it sees where the robots
     * before it moved in this step. The earlier model. */
    NEATM_SENSING_SEQUENTIAL = 1
} neatm_sensing;

/* What an IR sensor reads at distance d within its range (docs/model.md 3.5). */
typedef enum neatm_ir_response {
    /* 1 up to 5% of the range, then (0.05 range / d)^2: the paper's "squared Euclidean norm,
     * bounded by a minimum observation distance". The default. */
    NEATM_IR_INVERSE_SQUARE = 0,
    /* The authors' code: min(1, 6.64 Gamma(2.5, 2) density of 200 d / range), the distance in
     * millimetres of a 0.2 m Khepera IR sensor: 0 at contact, 1 near 1.5% of the range, 0.19
     * at 5%, 0.004 at 10%. */
    NEATM_IR_GAMMA = 1
} neatm_ir_response;

/* Which blocks a free robot may grip (docs/model.md 4.1). */
typedef enum neatm_grip {
    /* Any block whose square lies within grip_distance of the robot's rim. The default. */
    NEATM_GRIP_ANY = 0,
    /* Only a block ahead: its square meets the box in front of the robot, grip_distance deep
     * from the rim and grip_width wide (the authors' pickup sensor). */
    NEATM_GRIP_AHEAD = 1
} neatm_grip;

/* The limits neatm_sim_def_check holds a def to are noted on its fields. */
typedef struct neatm_sim_def {
    double width, height;                    /* the arena, [0, width] x [0, height]; finite, > 0,
                                              * at most 1e6 robot diameters */
    double zone_x0, zone_y0, zone_x1, zone_y1; /* the gathering zone: 0 <= zone_x0 < zone_x1
                                              * <= width, 0 <= zone_y0 < zone_y1 <= height */
    int robots;                              /* [0, 10000] */
    int blocks[NEATM_BLOCK_TYPES];           /* how many small, medium, large; [0, 10000] */
    double block_size[NEATM_BLOCK_TYPES];    /* side lengths; > 0, fits the arena */
    int block_needed[NEATM_BLOCK_TYPES];     /* robots needed to move one; [1, 100000] */
    double block_value[NEATM_BLOCK_TYPES];   /* [0, 1e9] */
    double robot_diameter;                   /* (0, 0.1], fits the arena */
    double grip_distance;                    /* attach when this close to a block; [0, 0.1] */
    double max_step;                         /* d_max, distance per step; (0, 1] */
    int motion;                              /* a neatm_motion */
    double wheel_base;                       /* distance between the wheels; (0, 0.1] */
    int steps;                               /* lifetime; [1, 1e6] */
    int wait_for_help;                       /* steps an attached robot waits; -1: forever;
                                              * [-1, 1e6] */
    int robots_in_zone;                      /* place robots inside the zone, not outside */
    int spatial_hash;                        /* use the grid; results are the same without */
    int sensing;                             /* a neatm_sensing */
    int ir_response;                         /* a neatm_ir_response */
    int grip;                                /* a neatm_grip */
    double grip_width;                       /* NEATM_GRIP_AHEAD's box width; (0, 0.1] */
    /* A battery per robot (paper VI's "reducing robot lifetime", docs/model.md 11): it holds
     * energy_capacity steps of idle drain (0: no battery, the paper); each step a robot costs
     * 1 + neatm_body_cost; a robot out of energy stops where it is, lets go of its block and
     * stays an obstacle. Capacity [0, 1e9], each coefficient [0, 1e6]. */
    double energy_capacity;
    double energy_per_sensor;                /* per cone sensor per step */
    double energy_per_range;                 /* per sensor per unit of its range per step */
    double energy_per_fov;                   /* per sensor per radian of its FOV per step */
} neatm_sim_def;

/* Paper Table I, with two wheel motors and d_max 0.0013 (Table I: 0.013; docs/model.md 2.6):
 * unit square, zone 0.5 x 0.1 on the south wall, 20 robots, environment 1's
 * blocks (0 small, 5 medium, 10 large), 10000 steps. */
NEATM_API neatm_sim_def neatm_default_sim_def(void);
/* Is def a world the simulator can run? 0 if so; else -1 and the reason, naming the field (e.g.
 * "robot_diameter = -1 is out of range: must be in (0, 0.1]"), in status (which may be NULL). The
 * spec loader runs it, so a spec that loads always makes a valid def. */
NEATM_API int neatm_sim_def_check(const neatm_sim_def *def, neatm_status *status);

typedef struct neatm_world neatm_world;

/* Computes a robot's two motor outputs in (0, 1) from its sensor values. Called once per free
 * robot per step, robots in index order (under NEATM_SENSING_SNAPSHOT all of them before any
 * moves). */
typedef void (*neatm_controller_fn)(void *ctx, int robot, const double *sensors, int n,
                                    double *outputs);

/* A world with robots and blocks placed at random from seed, non-overlapping, blocks outside
 * the zone and robots outside it (or inside, per def). NULL if def or m is NULL or fails its
 * check, or if they cannot be placed; then status says why (status
 * may be NULL).
 * def and morphology are copied. */
NEATM_API neatm_world *neatm_world_create(const neatm_sim_def *def, const neatm_morphology *m,
                                uint64_t seed, neatm_status *status);
/* A team of several bodies: robot i has bodies[i % n_bodies] (heterogeneous teams; a single
 * body is neatm_world_create). n_bodies in [1, NEATM_MAX_BODIES]; every body is checked. */
#define NEATM_MAX_BODIES 64
NEATM_API neatm_world *neatm_world_create_team(const neatm_sim_def *def,
                                               const neatm_morphology *bodies, int n_bodies,
                                               uint64_t seed, neatm_status *status);
NEATM_API neatm_world *neatm_world_create_empty_team(const neatm_sim_def *def,
                                                     const neatm_morphology *bodies,
                                                     int n_bodies);
/* A world with nothing in it, for placing by hand. NULL if def or m is NULL or fails its check
 * (neatm_sim_def_check and neatm_morphology_check say why). */
NEATM_API neatm_world *neatm_world_create_empty(const neatm_sim_def *def, const neatm_morphology *m);
/* Does nothing for NULL. */
NEATM_API void neatm_world_destroy(neatm_world *w);
/* Restarts the stream that draws the move order of NEATM_SENSING_SNAPSHOT's steps. A placed
 * world's stream starts from its layout seed; an empty one's from 0. Lifetimes on one layout
 * then differ by this seed alone. Does nothing for NULL. */
NEATM_API void neatm_world_seed_order(neatm_world *w, uint64_t seed);
/* Place by hand; return the new index, or -1 if it would overlap something or a wall, if a
 * coordinate or the heading is not finite, if type is not a block type, or if w is NULL. */
NEATM_API int neatm_world_add_robot(neatm_world *w, double x, double y, double heading);
NEATM_API int neatm_world_add_block(neatm_world *w, int type, double x, double y);

/* One step of every robot and block; nothing for a NULL world or controller. */
NEATM_API void neatm_world_step(neatm_world *w, neatm_controller_fn controller, void *ctx);
/* Steps until the lifetime ends or every block is gathered; returns the steps taken, or -1
 * for a NULL world or controller. */
NEATM_API int neatm_world_run(neatm_world *w, neatm_controller_fn controller, void *ctx);
/* 1 when the lifetime is over or every block is in, and for a NULL world (nothing to step). */
NEATM_API int neatm_world_done(const neatm_world *w);

typedef struct neatm_robot_state {
    double x, y, heading;
    int block;                /* attached block, or -1 */
} neatm_robot_state;

typedef struct neatm_block_state {
    double x, y;              /* centre */
    int type;
    int gathered;
    int attached;             /* robots attached now */
    int sticky_side;          /* -1 none yet; 0 east, 1 north, 2 west, 3 south */
} neatm_block_state;

typedef struct neatm_fitness {
    double raw;               /* paper equation (2), 0..120 */
    double normalized;        /* raw / 120 */
    double task_performance;  /* 100 * value gathered / total value */
    double value_gathered, value_total;
    int steps;                /* steps elapsed */
    int all_gathered;
} neatm_fitness;

/* The share of its battery robot has left, in [0, 1]; 1 without a battery, NaN for an index
 * outside [0, count) or a NULL world. */
NEATM_API double neatm_world_robot_energy(const neatm_world *w, int robot);
/* The team's mean of neatm_world_robot_energy; 1 with no robots, NaN for a NULL world. */
NEATM_API double neatm_world_mean_energy(const neatm_world *w);

/* Counts and steps elapsed; 0 for a NULL world. */
NEATM_API int neatm_world_robot_count(const neatm_world *w);
NEATM_API int neatm_world_block_count(const neatm_world *w);
NEATM_API int neatm_world_steps(const neatm_world *w);
/* Robot-steps simulated so far: the steps in which a robot acted (sensed, decided and moved),
 * not counting a robot holding a block or with its battery empty; 0 for a NULL world. */
NEATM_API long long neatm_world_robot_steps_acted(const neatm_world *w);
/* An index outside [0, count), or a NULL world, gives NaN coordinates and heading, and -1 for
 * the robot's block and the block's type and sticky side (0 attached, not gathered). */
NEATM_API neatm_robot_state neatm_world_robot(const neatm_world *w, int robot);
NEATM_API neatm_block_state neatm_world_block(const neatm_world *w, int block);
/* The sensor values robot would read now: neatm_morphology_inputs() of its body's. A robot
 * index outside [0, count) gives NaN for each of the first body's inputs; a NULL world or
 * values writes nothing. */
NEATM_API void neatm_world_sense(neatm_world *w, int robot, double *values);
/* All zero for a NULL world. */
NEATM_API neatm_fitness neatm_world_fitness(const neatm_world *w);
/* The world's copies; NULL for a NULL world. neatm_world_morphology is the first body;
 * neatm_world_robot_morphology a robot's own (NULL for an index outside). */
NEATM_API const neatm_sim_def *neatm_world_def(const neatm_world *w);
NEATM_API const neatm_morphology *neatm_world_morphology(const neatm_world *w);
NEATM_API const neatm_morphology *neatm_world_robot_morphology(const neatm_world *w, int robot);
/* The bodies of the team; 0 for a NULL world. */
NEATM_API int neatm_world_body_count(const neatm_world *w);
/* A 64-bit hash of every position, heading and attachment: equal states, equal hashes. 0 for
 * a NULL world. */
NEATM_API uint64_t neatm_world_hash(const neatm_world *w);

/* An SVG picture of the world: zone, blocks by type and state, robots with heading and
 * sensor cones (like the paper's Figure 1, right), the step and what is gathered above it, a
 * legend of every colour beside it. -1 on a write error or a NULL argument. */
NEATM_API int neatm_world_svg(const neatm_world *w, FILE *out);
/* The same under a title (NULL for none). */
NEATM_API int neatm_world_svg_titled(const neatm_world *w, const char *title, FILE *out);
/* A robot body with its sensor cones, heading up (like the paper's Figure 1, left). -1 on a
 * write error, a NULL argument or a morphology that fails its check. */
NEATM_API int neatm_morphology_svg(const neatm_morphology *m, FILE *out);

#endif
