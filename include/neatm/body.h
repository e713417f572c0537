/* The robot's body (docs/model.md section 3, Sensors): its cone sensors, one struct for the
 * simulator, the fixed body and the genome's sensor genes, and the sensor types, one row each
 * in one table (lib/sensor_types.c) that owns everything about a type: its names, what it
 * reads, its defaults in a spec, its colours in pictures. A new type is a file with its row
 * (lib/sensor_light.c is one) and a line in that table. */
#ifndef NEATM_BODY_H
#define NEATM_BODY_H

#include "neatm/export.h"
#include "neatm/status.h"

#include <stddef.h>

#define NEATM_MAX_SENSORS 16

/* Room for this many sensor types in every per-type array; neatm_sensor_type_count() says how
 * many the library has. */
#define NEATM_MAX_SENSOR_TYPES 8

/* The paper's two types keep the indices that files of genome format 1 and every result so
 * far give them; a later type's index is its place in the table (neatm_sensor_type_named). */
typedef enum neatm_sensor_type {
    NEATM_SENSOR_IR = 0,
    NEATM_SENSOR_ULTRASONIC = 1
} neatm_sensor_type;
#define NEATM_PAPER_SENSOR_TYPES 2

struct neatm_sim_def;

/* Where a cone sensor is, in the arena: its apex, the unit vector of its axis, half its FOV
 * and its range. */
typedef struct neatm_sensor_pose {
    double x, y, ux, uy, half_fov, range;
} neatm_sensor_pose;

typedef struct neatm_sensor_type_info {
    const char *name;            /* in files (genomes, summary.json, HTML) and spec keys: "ir" */
    const char *label;           /* in words: "IR" */
    const char *colour;          /* in pictures, and in their legends */
    const char *colour_name;
    const char *response;        /* what it reads, in words (docs/model.md 3) */
    double fov_max, range_max;   /* the simulator's limits: FOV in (0, fov_max], range in
                                  * (0, range_max] */
    double cone_fill, cone_edge; /* opacity of its cones in the replay page: short, narrow
                                  * cones are drawn stronger, or they vanish */
    /* What it reads with the nearest robot, block or wall of its cone at distance d <= range.
     * NULL for a type that sees no object: it has sense instead. */
    double (*read)(const struct neatm_sim_def *def, double d, double range);
    /* What a type that sees no object reads from where it is. */
    double (*sense)(const struct neatm_sim_def *def, const neatm_sensor_pose *pose);
    /* Its spec defaults (the keys neatm.start_NAME, neatm.add_NAME, neatm.NAME_weight_sigma):
     * sensors of a start body, the probability that a new sensor is of this type (the paper's
     * two: neatm.add_ir, ultrasonic the rest), a new sensor's links ~ N(0, weight_sigma). */
    int start;
    double add;
    double weight_sigma;
    const char *source;          /* where those values come from, for `neatm help spec` */
} neatm_sensor_type_info;

/* How many sensor types the library has, at most NEATM_MAX_SENSOR_TYPES. */
NEATM_API int neatm_sensor_type_count(void);
/* The row of a type, or NULL for an index outside [0, neatm_sensor_type_count()). */
NEATM_API const neatm_sensor_type_info *neatm_sensor_types(int type);
/* The type of that name, or -1. */
NEATM_API int neatm_sensor_type_named(const char *name);

typedef struct neatm_sensor {
    neatm_sensor_type type;
    double bearing;      /* position on the rim, radians from the heading, [-pi, pi]; finite */
    double orientation;  /* facing, radians from the outward normal there, [-pi/2, pi/2]; finite */
} neatm_sensor;

/* A robot body: its cone sensors, with one FOV and one range per sensor type, plus the ground
 * sensor (always present, reported after the cone sensors). */
typedef struct neatm_morphology {
    int n_sensors;       /* [0, NEATM_MAX_SENSORS] */
    neatm_sensor sensors[NEATM_MAX_SENSORS];
    double fov[NEATM_MAX_SENSOR_TYPES];   /* per type, (0, pi] (pi + 1e-9 for pi written out);
                                           * types in use only */
    double range[NEATM_MAX_SENSOR_TYPES]; /* per type, (0, 1] of the environment size; types
                                           * in use only */
} neatm_morphology;

/* The fixed Khepera III-like body (docs/model.md section 3, Sensors): ultrasonic at 0, +90,
 * -90 degrees, IR at +40, -40, 180 degrees, all facing outward; IR FOV 0.2 rad range 0.05,
 * ultrasonic 1.22 rad 0.1. */
NEATM_API neatm_morphology neatm_khepera_morphology(void);
/* Inputs a controller receives: one per cone sensor, then the ground sensor. 0 for NULL. */
NEATM_API int neatm_morphology_inputs(const neatm_morphology *m);
/* Is m a body the simulator accepts? 0 if so; else -1 and the reason, naming the field (e.g.
 * "fov[0] = 0 is out of range: must be in (0, 3.14159]"), in status (which may be NULL). */
NEATM_API int neatm_morphology_check(const neatm_morphology *m, neatm_status *status);
/* What a body costs per step beyond the idle drain of 1, in the battery's units: the sum over
 * its cone sensors of energy_per_sensor + energy_per_range * range + energy_per_fov * FOV,
 * each at its own type's FOV and range. 0 for a NULL argument. */
NEATM_API double neatm_body_cost(const struct neatm_sim_def *def, const neatm_morphology *m);

#endif
