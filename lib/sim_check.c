/* Checks at the simulator's public boundary: defs, bodies, poses and indices. Every test is
 * written so that NaN fails it. */
#include "sim_check.h"
#include "util.h"
#include "sim_internal.h"

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

typedef struct limit {
    double min, max;
    int min_open, max_open;
} limit;

static int within(double x, const limit *l)
{
    int low = l->min_open ? x > l->min : x >= l->min;
    int high = l->max_open ? x < l->max : x <= l->max;
    return low && high;
}

/* Writes the reason when there is room for one; always -1. */
static int check_value(const char *name, double x, const limit *l, neatm_status *status)
{
    if (within(x, l))
        return 0;
    if (isinf(l->min) && isinf(l->max))
        return neatm_error(status, "%s = %g is not a finite number", name, x);
    return neatm_error(status, "%s = %g is out of range: must be in %s%g, %g%s", name, x,
                  l->min_open ? "(" : "[", l->min, l->max, l->max_open ? ")" : "]");
}

/* A bounded field of neatm_sim_def, by name as the reasons give it. */
typedef struct def_field {
    const char *name;
    size_t offset;
    int is_int;
    limit bounds;
} def_field;

#define INT_FIELD(name, member, lim) {name, offsetof(neatm_sim_def, member), 1, {lim}}
#define REAL_FIELD(name, member, lim) {name, offsetof(neatm_sim_def, member), 0, {lim}}

static const def_field def_fields[] = {
    REAL_FIELD("width", width, SIM_LIMIT_ARENA),
    REAL_FIELD("height", height, SIM_LIMIT_ARENA),
    REAL_FIELD("zone_x0", zone_x0, SIM_LIMIT_FINITE),
    REAL_FIELD("zone_y0", zone_y0, SIM_LIMIT_FINITE),
    REAL_FIELD("zone_x1", zone_x1, SIM_LIMIT_FINITE),
    REAL_FIELD("zone_y1", zone_y1, SIM_LIMIT_FINITE),
    INT_FIELD("robots", robots, SIM_LIMIT_COUNT),
    INT_FIELD("blocks[0]", blocks[0], SIM_LIMIT_COUNT),
    INT_FIELD("blocks[1]", blocks[1], SIM_LIMIT_COUNT),
    INT_FIELD("blocks[2]", blocks[2], SIM_LIMIT_COUNT),
    REAL_FIELD("block_size[0]", block_size[0], SIM_LIMIT_BLOCK_SIZE),
    REAL_FIELD("block_size[1]", block_size[1], SIM_LIMIT_BLOCK_SIZE),
    REAL_FIELD("block_size[2]", block_size[2], SIM_LIMIT_BLOCK_SIZE),
    INT_FIELD("block_needed[0]", block_needed[0], SIM_LIMIT_BLOCK_NEEDED),
    INT_FIELD("block_needed[1]", block_needed[1], SIM_LIMIT_BLOCK_NEEDED),
    INT_FIELD("block_needed[2]", block_needed[2], SIM_LIMIT_BLOCK_NEEDED),
    REAL_FIELD("block_value[0]", block_value[0], SIM_LIMIT_BLOCK_VALUE),
    REAL_FIELD("block_value[1]", block_value[1], SIM_LIMIT_BLOCK_VALUE),
    REAL_FIELD("block_value[2]", block_value[2], SIM_LIMIT_BLOCK_VALUE),
    REAL_FIELD("robot_diameter", robot_diameter, SIM_LIMIT_ROBOT_DIAMETER),
    REAL_FIELD("grip_distance", grip_distance, SIM_LIMIT_GRIP_DISTANCE),
    REAL_FIELD("max_step", max_step, SIM_LIMIT_MAX_STEP),
    INT_FIELD("motion", motion, SIM_LIMIT_MOTION),
    REAL_FIELD("wheel_base", wheel_base, SIM_LIMIT_WHEEL_BASE),
    INT_FIELD("sensing", sensing, SIM_LIMIT_SENSING),
    INT_FIELD("ir_response", ir_response, SIM_LIMIT_IR_RESPONSE),
    INT_FIELD("grip", grip, SIM_LIMIT_GRIP),
    REAL_FIELD("grip_width", grip_width, SIM_LIMIT_GRIP_WIDTH),
    INT_FIELD("steps", steps, SIM_LIMIT_STEPS),
    INT_FIELD("wait_for_help", wait_for_help, SIM_LIMIT_WAIT_FOR_HELP),
    REAL_FIELD("energy_capacity", energy_capacity, SIM_LIMIT_ENERGY_CAPACITY),
    REAL_FIELD("energy_per_sensor", energy_per_sensor, SIM_LIMIT_ENERGY_COST),
    REAL_FIELD("energy_per_range", energy_per_range, SIM_LIMIT_ENERGY_COST),
    REAL_FIELD("energy_per_fov", energy_per_fov, SIM_LIMIT_ENERGY_COST),
};

#define N_DEF_FIELDS ((int)(sizeof def_fields / sizeof def_fields[0]))

static int check_fields(const neatm_sim_def *def, neatm_status *status)
{
    for (int i = 0; i < N_DEF_FIELDS; i++) {
        const def_field *f = &def_fields[i];
        const char *slot = (const char *)def + f->offset;
        double x = f->is_int ? *(const int *)slot : *(const double *)slot;
        if (check_value(f->name, x, &f->bounds, status))
            return -1;
    }
    return 0;
}

static int check_zone_axis(const char *lo_name, double lo, const char *hi_name, double hi,
                           const char *side_name, double side, neatm_status *status)
{
    if (0.0 <= lo && lo < hi && hi <= side)
        return 0;
    return neatm_error(status,
                       "%s = %g, %s = %g: the zone must have 0 <= %s < %s <= %s (%g)",
                       lo_name, lo, hi_name, hi, lo_name, hi_name, side_name, side);
}

/* The rules between fields, once each field is within its limits. */
static int check_layout(const neatm_sim_def *d, neatm_status *status)
{
    if (check_zone_axis("zone_x0", d->zone_x0, "zone_x1", d->zone_x1, "width", d->width, status) ||
        check_zone_axis("zone_y0", d->zone_y0, "zone_y1", d->zone_y1, "height", d->height, status))
        return -1;
    /* Robots placed inside the zone must fit in it (docs/model.md 1.10). */
    if (d->robots_in_zone && d->robots > 0 &&
        (d->robot_diameter > d->zone_x1 - d->zone_x0 || d->robot_diameter > d->zone_y1 - d->zone_y0))
        return neatm_error(status,
                           "robots_in_zone: the zone (%g x %g) is narrower than a robot "
                           "(robot_diameter = %g)",
                           d->zone_x1 - d->zone_x0, d->zone_y1 - d->zone_y0, d->robot_diameter);
    double shorter = d->width < d->height ? d->width : d->height;
    if (d->robot_diameter > shorter)
        return neatm_error(status, "robot_diameter = %g does not fit the arena (%g x %g)",
                      d->robot_diameter, d->width, d->height);
    for (int t = 0; t < NEATM_BLOCK_TYPES; t++)
        if (d->block_size[t] > shorter)
            return neatm_error(status,
                               "block_size[%d] = %g does not fit the arena (%g x %g)", t,
                               d->block_size[t], d->width, d->height);
    /* Grid cells are at least a robot across, and a cell index must fit 32 bits (the layout's
     * Z-order keys): a million diameters leaves room to spare. */
    int wide = d->width >= d->height;
    double longer = wide ? d->width : d->height;
    if (longer > 1e6 * d->robot_diameter)
        return neatm_error(status, "%s = %g spans more than 1e6 robot diameters "
                                     "(robot_diameter = %g)",
                      wide ? "width" : "height", longer, d->robot_diameter);
    return 0;
}

int neatm_sim_def_check(const neatm_sim_def *def, neatm_status *status)
{
    if (!def)
        return neatm_error(status, "the sim def is NULL");
    if (check_fields(def, status))
        return -1;
    return check_layout(def, status);
}

/* The limits sim.h documents, as the genome reader holds them (lib/genome.c): a front
 * sensor turned by more than pi/2 would see through its own robot. */
static const limit bearing_limit = {SIM_LIMIT_BEARING};
static const limit orientation_limit = {SIM_LIMIT_ORIENTATION};

static int check_sensor(const neatm_sensor *s, int i, neatm_status *status)
{
    char name[64];
    int type = (int)s->type;
    if (!neatm_sensor_types(type)) {
        char known[256] = "";
        for (int t = 0; t < neatm_sensor_type_count(); t++) {
            size_t n = strlen(known);
            snprintf(known + n, sizeof known - n, "%s%d %s", t ? ", " : "", t,
                     neatm_sensor_types(t)->label);
        }
        return neatm_error(status, "sensors[%d].type = %d is not a sensor type (%s)", i,
                           type, known);
    }
    snprintf(name, sizeof name, "sensors[%d].bearing", i);
    if (check_value(name, s->bearing, &bearing_limit, status))
        return -1;
    snprintf(name, sizeof name, "sensors[%d].orientation", i);
    return check_value(name, s->orientation, &orientation_limit, status);
}

int neatm_morphology_check(const neatm_morphology *m, neatm_status *status)
{
    if (!m)
        return neatm_error(status, "the morphology is NULL");
    const limit count = {0, NEATM_MAX_SENSORS, 0, 0};
    if (check_value("n_sensors", m->n_sensors, &count, status))
        return -1;
    int used[NEATM_MAX_SENSOR_TYPES] = {0};
    for (int s = 0; s < m->n_sensors; s++) {
        if (check_sensor(&m->sensors[s], s, status))
            return -1;
        used[m->sensors[s].type] = 1;
    }
    /* Only the types some sensor has: the others' FOV and range are never read. */
    for (int t = 0; t < neatm_sensor_type_count(); t++) {
        char name[32]; /* "range[" and any int */
        const limit fov_limit = {0, neatm_sensor_types(t)->fov_max, 1, 0};
        const limit range_limit = {0, neatm_sensor_types(t)->range_max, 1, 0};
        if (!used[t])
            continue;
        snprintf(name, sizeof name, "fov[%d]", t);
        if (check_value(name, m->fov[t], &fov_limit, status))
            return -1;
        snprintf(name, sizeof name, "range[%d]", t);
        if (check_value(name, m->range[t], &range_limit, status))
            return -1;
    }
    return 0;
}

int sim_check_defs(const neatm_sim_def *def, const neatm_morphology *m, neatm_status *status)
{
    if (neatm_sim_def_check(def, status))
        return -1;
    return neatm_morphology_check(m, status);
}

int sim_pose_ok(double x, double y, double heading)
{
    return isfinite(x) && isfinite(y) && isfinite(heading);
}

int sim_block_ok(int type, double x, double y)
{
    return type >= NEATM_BLOCK_SMALL && type <= NEATM_BLOCK_LARGE && isfinite(x) && isfinite(y);
}

int sim_has_robot(const neatm_world *w, int i)
{
    return w && i >= 0 && i < w->n_robots;
}

int sim_has_block(const neatm_world *w, int k)
{
    return w && k >= 0 && k < w->n_blocks;
}

neatm_robot_state sim_no_robot(void)
{
    neatm_robot_state s = {NAN, NAN, NAN, -1};
    return s;
}

neatm_block_state sim_no_block(void)
{
    neatm_block_state s = {NAN, NAN, -1, 0, 0, -1};
    return s;
}

void sim_no_sense(const neatm_world *w, double *values)
{
    if (!w || !values)
        return;
    for (int s = 0; s < w->bodies[0].n_inputs; s++) /* the first body's count */
        values[s] = NAN;
}
