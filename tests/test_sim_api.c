/* The simulator's public boundary (Box2D's B2_CHECK_DEF): a bad def, body, position, index or
 * NULL is refused with a reason that names the field, never simulated. One case per attack. */
#include "helpers.h"
#include "spec_schema.h"
#include "tasks.h"
#include "util.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* One bad value written into a default def: the check must refuse it naming field. */
typedef struct def_attack {
    const char *field;
    size_t offset;
    int is_int;
    double value;
} def_attack;

#define INT_ATTACK(field, member, value) {field, offsetof(neatm_sim_def, member), 1, value}
#define REAL_ATTACK(field, member, value) {field, offsetof(neatm_sim_def, member), 0, value}

static const def_attack def_attacks[] = {
    INT_ATTACK("robots", robots, -1),
    INT_ATTACK("robots", robots, 100001),
    INT_ATTACK("blocks[0]", blocks[0], -1),
    INT_ATTACK("blocks[2]", blocks[2], -5),
    REAL_ATTACK("width", width, -1),
    REAL_ATTACK("width", width, 0),
    REAL_ATTACK("width", width, NAN),
    REAL_ATTACK("height", height, INFINITY),
    REAL_ATTACK("width", width, 1e12),          /* more than 1e6 robot diameters across */
    REAL_ATTACK("robot_diameter", robot_diameter, 0),
    REAL_ATTACK("robot_diameter", robot_diameter, -0.004),
    REAL_ATTACK("robot_diameter", robot_diameter, NAN),
    REAL_ATTACK("block_size[0]", block_size[0], 0),
    REAL_ATTACK("block_size[1]", block_size[1], -0.015),
    REAL_ATTACK("block_size[2]", block_size[2], NAN),
    REAL_ATTACK("block_size[2]", block_size[2], 2.0), /* larger than the arena */
    REAL_ATTACK("zone_x0", zone_x0, 0.8),       /* inverted: x0 beyond x1 = 0.75 */
    REAL_ATTACK("zone_y0", zone_y0, 0.1),       /* empty: y0 = y1 */
    REAL_ATTACK("zone_x0", zone_x0, -0.1),      /* outside the arena */
    REAL_ATTACK("zone_y1", zone_y1, 1.5),
    REAL_ATTACK("zone_x1", zone_x1, NAN),
    REAL_ATTACK("max_step", max_step, -0.013),
    REAL_ATTACK("max_step", max_step, 0),
    REAL_ATTACK("max_step", max_step, NAN),
    INT_ATTACK("steps", steps, -1),
    INT_ATTACK("steps", steps, 0),
    REAL_ATTACK("grip_distance", grip_distance, -0.002),
    REAL_ATTACK("grip_distance", grip_distance, NAN),
    INT_ATTACK("block_needed[0]", block_needed[0], 0),
    INT_ATTACK("block_needed[1]", block_needed[1], -2),
    REAL_ATTACK("block_value[1]", block_value[1], -1),
    REAL_ATTACK("block_value[2]", block_value[2], NAN),
    REAL_ATTACK("block_value[0]", block_value[0], INFINITY),
    INT_ATTACK("wait_for_help", wait_for_help, -2),
};

#define N_DEF_ATTACKS ((int)(sizeof def_attacks / sizeof def_attacks[0]))

static neatm_sim_def attacked_def(const def_attack *a)
{
    neatm_sim_def d = neatm_default_sim_def();
    char *slot = (char *)&d + a->offset;
    if (a->is_int)
        *(int *)slot = (int)a->value;
    else
        *(double *)slot = a->value;
    return d;
}

/* The check refused, and its reason names field. */
static void expect_refused(int status, const char *why, const char *field)
{
    ck_assert_msg(status == -1, "%s: accepted", field);
    ck_assert_msg(strstr(why, field) != NULL, "%s: the reason '%s' does not name it", field, why);
}

START_TEST(the_defaults_pass_every_check)
{
    neatm_sim_def d = neatm_default_sim_def();
    neatm_morphology m = neatm_khepera_morphology();
    neatm_status err = {0};
    ck_assert_int_eq(neatm_sim_def_check(&d, &err), 0);
    ck_assert_int_eq(neatm_morphology_check(&m, &err), 0);
    ck_assert_int_eq(neatm_sim_def_check(&d, NULL), 0);
    neatm_world *w = neatm_world_create(&d, &m, 1, &err);
    ck_assert_ptr_nonnull(w);
    neatm_world_destroy(w);
    w = neatm_world_create_empty(&d, &m);
    ck_assert_ptr_nonnull(w);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(a_bad_sim_def_is_refused_naming_the_field)
{
    const def_attack *a = &def_attacks[_i];
    neatm_sim_def d = attacked_def(a);
    neatm_morphology m = neatm_khepera_morphology();
    neatm_status err = {0};
    expect_refused(neatm_sim_def_check(&d, &err), err.message, a->field);
    err = (neatm_status){0};
    neatm_world *w = neatm_world_create(&d, &m, 1, &err);
    neatm_world_destroy(w);
    expect_refused(w ? 0 : -1, err.message, a->field);
    w = neatm_world_create_empty(&d, &m);
    ck_assert_msg(w == NULL, "%s: create_empty accepted", a->field);
    ck_assert_int_eq(neatm_sim_def_check(&d, NULL), -1); /* no room for a reason: fine */
}
END_TEST

/* One bad value written into the Khepera body. */
typedef enum morph_slot { N_SENSORS, TYPE, BEARING, ORIENTATION, FOV, RANGE } morph_slot;

typedef struct morph_attack {
    const char *field;
    morph_slot slot;
    int index;            /* the sensor, or the sensor type for FOV and range */
    double value;
} morph_attack;

/* Khepera sensor 3 is IR (type 0), sensor 0 ultrasonic (type 1). */
static const morph_attack morph_attacks[] = {
    {"n_sensors", N_SENSORS, 0, -1},
    {"n_sensors", N_SENSORS, 0, NEATM_MAX_SENSORS + 1},
    {"sensors[4].type", TYPE, 4, NEATM_MAX_SENSOR_TYPES}, /* no type has that index */
    {"sensors[0].type", TYPE, 0, -1},
    {"sensors[1].bearing", BEARING, 1, NAN},
    {"sensors[2].bearing", BEARING, 2, INFINITY},
    {"sensors[5].orientation", ORIENTATION, 5, NAN},
    {"sensors[0].orientation", ORIENTATION, 0, 3.14159265358979}, /* faces into its robot */
    {"sensors[0].orientation", ORIENTATION, 0, -1.6},
    {"sensors[3].bearing", BEARING, 3, 4.0},
    {"sensors[3].bearing", BEARING, 3, -3.2},
    {"fov[0]", FOV, 0, 0},
    {"fov[1]", FOV, 1, -1},
    {"fov[1]", FOV, 1, 3.2},
    {"fov[0]", FOV, 0, NAN},
    {"range[0]", RANGE, 0, 0},
    {"range[1]", RANGE, 1, 1.5},
    {"range[1]", RANGE, 1, NAN},
};

#define N_MORPH_ATTACKS ((int)(sizeof morph_attacks / sizeof morph_attacks[0]))

static neatm_morphology attacked_body(const morph_attack *a)
{
    neatm_morphology m = neatm_khepera_morphology();
    switch (a->slot) {
    case N_SENSORS:
        m.n_sensors = (int)a->value;
        break;
    case TYPE:
        m.sensors[a->index].type = (neatm_sensor_type)(int)a->value;
        break;
    case BEARING:
        m.sensors[a->index].bearing = a->value;
        break;
    case ORIENTATION:
        m.sensors[a->index].orientation = a->value;
        break;
    case FOV:
        m.fov[a->index] = a->value;
        break;
    case RANGE:
        m.range[a->index] = a->value;
        break;
    }
    return m;
}

START_TEST(a_bad_morphology_is_refused_naming_the_field)
{
    const morph_attack *a = &morph_attacks[_i];
    neatm_morphology m = attacked_body(a);
    neatm_sim_def d = neatm_default_sim_def();
    neatm_status err = {0};
    expect_refused(neatm_morphology_check(&m, &err), err.message, a->field);
    err = (neatm_status){0};
    neatm_world *w = neatm_world_create(&d, &m, 1, &err);
    neatm_world_destroy(w);
    expect_refused(w ? 0 : -1, err.message, a->field);
    w = neatm_world_create_empty(&d, &m);
    ck_assert_msg(w == NULL, "%s: create_empty accepted", a->field);
    FILE *devnull = fopen("/dev/null", "w");
    ck_assert_int_eq(neatm_morphology_svg(&m, devnull), -1);
    fclose(devnull);
}
END_TEST

START_TEST(fov_and_range_of_an_unused_type_are_not_read)
{
    neatm_morphology m = neatm_khepera_morphology();
    m.n_sensors = 3; /* the ultrasonic ones only */
    m.fov[NEATM_SENSOR_IR] = 0.0;
    m.range[NEATM_SENSOR_IR] = 0.0;
    ck_assert_int_eq(neatm_morphology_check(&m, NULL), 0);
    m.n_sensors = 0;
    m.fov[NEATM_SENSOR_ULTRASONIC] = NAN;
    ck_assert_int_eq(neatm_morphology_check(&m, NULL), 0);
}
END_TEST

/* neatm_morphology_svg's text, via a temporary file; caller frees. */
static char *body_svg(const neatm_morphology *m)
{
    FILE *f = tmpfile();
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq(neatm_morphology_svg(m, f), 0);
    long n = ftell(f);
    rewind(f);
    char *text = calloc((size_t)n + 1, 1);
    ck_assert_uint_eq(fread(text, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    return text;
}

/* Does text print a NaN ("nan", "-nan"), as a word, not inside one ("dominant")? */
static int prints_nan(const char *text)
{
    for (const char *p = strstr(text, "nan"); p; p = strstr(p + 1, "nan"))
        if (p == text || !isalpha((unsigned char)p[-1]))
            return 1;
    return 0;
}

/* The body's picture writes the FOV and range of the types in use only (another's may be
 * anything), and no scale when there are no cones to measure. */
START_TEST(a_body_picture_names_only_what_it_draws)
{
    neatm_morphology m = neatm_khepera_morphology();
    m.n_sensors = 3; /* the ultrasonic ones only */
    m.fov[NEATM_SENSOR_IR] = NAN;
    char *svg = body_svg(&m);
    ck_assert_ptr_nonnull(strstr(svg, ">ultrasonic: FOV 69.9"));
    ck_assert_ptr_null(strstr(svg, "IR:"));
    ck_assert(!prints_nan(svg));
    free(svg);
    m.n_sensors = 0;
    svg = body_svg(&m);
    ck_assert_ptr_nonnull(strstr(svg, ">0 sensors;"));
    ck_assert_ptr_null(strstr(svg, "scale:"));
    ck_assert_ptr_null(strstr(svg, "scale-bar"));
    free(svg);
}
END_TEST

/* The sensor numbers' places in a body picture, in the order written; returns how many. */
static int sensor_numbers(const char *svg, double *x, double *y, int *number, int max)
{
    int n = 0;
    for (const char *p = strstr(svg, "class=\"sensor-number\""); p && n < max;
         p = strstr(p + 1, "class=\"sensor-number\"")) {
        ck_assert_int_eq(sscanf(p, "class=\"sensor-number\" x=\"%lf\" y=\"%lf\"", &x[n], &y[n]),
                         2);
        const char *text = strchr(p, '>');
        ck_assert_int_eq(sscanf(text + 1, "%d", &number[n]), 1);
        n++;
    }
    return n;
}

/* Sensors at nearly one bearing (evolution packs them so) get numbers that do not overlap;
 * sensors far apart keep theirs just inside the rim at their bearing. */
START_TEST(a_body_pictures_sensor_numbers_do_not_overlap)
{
    neatm_morphology m = neatm_khepera_morphology();
    m.n_sensors = 9;
    for (int s = 0; s < m.n_sensors; s++) {
        m.sensors[s].type = s % 2 ? NEATM_SENSOR_IR : NEATM_SENSOR_ULTRASONIC;
        m.sensors[s].bearing = 0.3 + 0.02 * s;
        m.sensors[s].orientation = 0.0;
    }
    char *svg = body_svg(&m);
    double x[NEATM_MAX_SENSORS], y[NEATM_MAX_SENSORS];
    int number[NEATM_MAX_SENSORS];
    ck_assert_int_eq(sensor_numbers(svg, x, y, number, NEATM_MAX_SENSORS), 9);
    for (int i = 0; i < 9; i++) {
        ck_assert_int_eq(number[i], i + 1);
        for (int j = 0; j < i; j++)
            ck_assert_msg(hypot(x[i] - x[j], y[i] - y[j]) >= 12.0,
                          "numbers %d and %d overlap: (%g, %g) and (%g, %g)", j + 1, i + 1,
                          x[j], y[j], x[i], y[i]);
    }
    free(svg);
    /* The fixed body's sensors are far apart: each number just inside the rim at its
     * bearing, 40 px from the centre (0.8 of the 50 px body), unless it would sit on the
     * heading bar (a sensor straight ahead), and none on the bar. */
    m = neatm_khepera_morphology();
    svg = body_svg(&m);
    double cx, cy;
    const char *circle = strstr(svg, "<circle cx=\"");
    ck_assert_ptr_nonnull(circle);
    ck_assert_int_eq(sscanf(circle, "<circle cx=\"%lf\" cy=\"%lf\"", &cx, &cy), 2);
    int n = sensor_numbers(svg, x, y, number, NEATM_MAX_SENSORS);
    ck_assert_int_eq(n, m.n_sensors);
    for (int i = 0; i < n; i++) {
        double dx = x[i] - cx, dy = y[i] - cy;
        ck_assert_msg(fabs(dx) >= 9.0 || dy >= 6.0, "number %d on the heading bar", i + 1);
        if (fabs(m.sensors[i].bearing) > 0.3)
            ck_assert_msg(fabs(hypot(dx, dy) - 40.0) < 0.5, "number %d %g px from the centre",
                          i + 1, hypot(dx, dy));
        for (int j = 0; j < i; j++)
            ck_assert(hypot(x[i] - x[j], y[i] - y[j]) >= 12.0);
    }
    free(svg);
}
END_TEST

START_TEST(the_angle_limits_take_their_ends)
{
    /* pi and pi/2 written in decimal are inside (as the genome reader has them). */
    neatm_morphology m = neatm_khepera_morphology();
    m.sensors[0].bearing = 3.14159265359;
    m.sensors[1].bearing = -3.14159265359;
    m.sensors[2].orientation = 1.5707963268;
    m.sensors[3].orientation = -1.5707963268;
    ck_assert_int_eq(neatm_morphology_check(&m, NULL), 0);
}
END_TEST

START_TEST(robots_in_zone_need_a_zone_they_fit)
{
    neatm_status err = {0};
    neatm_sim_def d = neatm_default_sim_def();
    d.robots_in_zone = 1;
    ck_assert_int_eq(neatm_sim_def_check(&d, &err), 0);
    d.zone_y1 = 0.003; /* thinner than the robot's 0.004 */
    ck_assert_int_eq(neatm_sim_def_check(&d, &err), -1);
    ck_assert_msg(strstr(err.message, "robots_in_zone") &&
                      strstr(err.message, "narrower than a robot"),
                  "%s", err.message);
    d.robots = 0; /* no robots to place: nothing to refuse */
    ck_assert_int_eq(neatm_sim_def_check(&d, &err), 0);
    d.robots = 20;
    d.robots_in_zone = 0; /* outside the zone, any zone will do */
    ck_assert_int_eq(neatm_sim_def_check(&d, &err), 0);
}
END_TEST

START_TEST(a_failed_placement_with_no_room_for_a_reason_says_nothing)
{
    /* A NULL status: the layout fails (far too many large blocks) and nothing is
     * written through the NULL pointer. */
    neatm_sim_def d = neatm_default_sim_def();
    d.blocks[NEATM_BLOCK_LARGE] = 5000;
    neatm_morphology m = neatm_khepera_morphology();
    ck_assert_ptr_null(neatm_world_create(&d, &m, 1, NULL));
    d.blocks[NEATM_BLOCK_LARGE] = 0;
    d.robots = 10000;
    d.robot_diameter = 0.01; /* 79% of the arena: more than random placement can pack */
    ck_assert_ptr_null(neatm_world_create(&d, &m, 1, NULL));
}
END_TEST

START_TEST(null_defs_are_refused)
{
    neatm_sim_def d = neatm_default_sim_def();
    neatm_morphology m = neatm_khepera_morphology();
    neatm_status err = {0};
    expect_refused(neatm_sim_def_check(NULL, &err), err.message, "def");
    expect_refused(neatm_morphology_check(NULL, &err), err.message, "morphology");
    err = (neatm_status){0};
    ck_assert_ptr_null(neatm_world_create(NULL, &m, 1, &err));
    ck_assert_ptr_nonnull(strstr(status_text(&err), "def"));
    err = (neatm_status){0};
    ck_assert_ptr_null(neatm_world_create(&d, NULL, 1, &err));
    ck_assert_ptr_nonnull(strstr(status_text(&err), "morphology"));
    ck_assert_ptr_null(neatm_world_create(NULL, &m, 1, NULL)); /* no room for a reason */
    ck_assert_ptr_null(neatm_world_create_empty(NULL, &m));
    ck_assert_ptr_null(neatm_world_create_empty(&d, NULL));
}
END_TEST

static neatm_world *empty_world(void)
{
    neatm_sim_def d = neatm_default_sim_def();
    neatm_morphology m = neatm_khepera_morphology();
    return neatm_world_create_empty(&d, &m);
}

/* A pose with one non-finite coordinate: refused, the world stays empty. */
static const double bad_poses[][3] = {
    {NAN, 0.5, 0.0}, {0.5, NAN, 0.0}, {0.5, 0.5, NAN},
    {INFINITY, 0.5, 0.0}, {0.5, -INFINITY, 0.0}, {0.5, 0.5, INFINITY},
};

#define N_BAD_POSES ((int)(sizeof bad_poses / sizeof bad_poses[0]))

START_TEST(a_robot_at_a_non_finite_pose_is_refused)
{
    neatm_world *w = empty_world();
    const double *p = bad_poses[_i];
    ck_assert_int_eq(neatm_world_add_robot(w, p[0], p[1], p[2]), -1);
    ck_assert_int_eq(neatm_world_robot_count(w), 0);
    neatm_world_destroy(w);
}
END_TEST

/* A block of an unknown type or at a non-finite place: refused, the world stays empty. */
static const struct {
    int type;
    double x, y;
} bad_blocks[] = {
    {-1, 0.5, 0.5}, {3, 0.5, 0.5}, {INT_MAX, 0.5, 0.5},
    {0, NAN, 0.5}, {1, 0.5, NAN}, {2, INFINITY, 0.5}, {0, 0.5, -INFINITY},
};

#define N_BAD_BLOCKS ((int)(sizeof bad_blocks / sizeof bad_blocks[0]))

START_TEST(a_block_of_unknown_type_or_at_a_non_finite_place_is_refused)
{
    neatm_world *w = empty_world();
    ck_assert_int_eq(neatm_world_add_block(w, bad_blocks[_i].type, bad_blocks[_i].x,
                                           bad_blocks[_i].y), -1);
    ck_assert_int_eq(neatm_world_block_count(w), 0);
    neatm_world_destroy(w);
}
END_TEST

static void expect_no_robot(neatm_robot_state r)
{
    ck_assert(isnan(r.x) && isnan(r.y) && isnan(r.heading));
    ck_assert_int_eq(r.block, -1);
}

static void expect_no_block(neatm_block_state b)
{
    ck_assert(isnan(b.x) && isnan(b.y));
    ck_assert_int_eq(b.type, -1);
    ck_assert_int_eq(b.gathered, 0);
    ck_assert_int_eq(b.attached, 0);
    ck_assert_int_eq(b.sticky_side, -1);
}

/* Indices just outside and far outside a world of two robots and two blocks. */
static const int bad_indices[] = {-1, 2, INT_MIN, INT_MAX, 1000};

#define N_BAD_INDICES ((int)(sizeof bad_indices / sizeof bad_indices[0]))

START_TEST(an_index_outside_the_world_reads_nothing)
{
    neatm_world *w = empty_world();
    ck_assert_int_eq(neatm_world_add_robot(w, 0.5, 0.5, 0.0), 0);
    ck_assert_int_eq(neatm_world_add_robot(w, 0.6, 0.5, 0.0), 1);
    ck_assert_int_eq(neatm_world_add_block(w, 0, 0.3, 0.5), 0);
    ck_assert_int_eq(neatm_world_add_block(w, 1, 0.3, 0.7), 1);
    int i = bad_indices[_i];
    expect_no_robot(neatm_world_robot(w, i));
    expect_no_block(neatm_world_block(w, i));
    double v[NEATM_MAX_SENSORS + 1];
    neatm_world_sense(w, i, v);
    for (int s = 0; s < neatm_morphology_inputs(neatm_world_morphology(w)); s++)
        ck_assert_msg(isnan(v[s]), "value %d is %g", s, v[s]);
    neatm_world_destroy(w);
}
END_TEST

static void never_called(void *ctx, int robot, const double *sensors, int n, double *out)
{
    (void)ctx;
    (void)robot;
    (void)sensors;
    (void)n;
    (void)out;
    ck_abort_msg("a controller was called for a NULL world");
}

START_TEST(a_null_world_gets_the_documented_answer_everywhere)
{
    neatm_world_destroy(NULL);
    ck_assert_int_eq(neatm_world_add_robot(NULL, 0.5, 0.5, 0.0), -1);
    ck_assert_int_eq(neatm_world_add_block(NULL, 0, 0.5, 0.5), -1);
    neatm_world_step(NULL, never_called, NULL);
    ck_assert_int_eq(neatm_world_run(NULL, never_called, NULL), -1);
    ck_assert_int_eq(neatm_world_done(NULL), 1);
    ck_assert_int_eq(neatm_world_robot_count(NULL), 0);
    ck_assert_int_eq(neatm_world_block_count(NULL), 0);
    ck_assert_int_eq(neatm_world_steps(NULL), 0);
    expect_no_robot(neatm_world_robot(NULL, 0));
    expect_no_block(neatm_world_block(NULL, 0));
    double v[2] = {7.0, 7.0};
    neatm_world_sense(NULL, 0, v);
    ck_assert(v[0] == 7.0 && v[1] == 7.0); /* nothing written */
    neatm_fitness f = neatm_world_fitness(NULL);
    ck_assert(f.raw == 0.0 && f.normalized == 0.0 && f.task_performance == 0.0);
    ck_assert(f.value_gathered == 0.0 && f.value_total == 0.0);
    ck_assert(f.steps == 0 && f.all_gathered == 0);
    ck_assert_ptr_null(neatm_world_def(NULL));
    ck_assert_ptr_null(neatm_world_morphology(NULL));
    ck_assert_uint_eq(neatm_world_hash(NULL), 0);
    ck_assert_int_eq(neatm_morphology_inputs(NULL), 0);
    FILE *devnull = fopen("/dev/null", "w");
    ck_assert_int_eq(neatm_world_svg(NULL, devnull), -1);
    ck_assert_int_eq(neatm_morphology_svg(NULL, devnull), -1);
    fclose(devnull);

    /* A real world with a NULL controller, output stream or values. */
    neatm_world *w = empty_world();
    ck_assert_int_eq(neatm_world_add_robot(w, 0.5, 0.5, 0.0), 0);
    neatm_world_step(w, NULL, NULL);
    ck_assert_int_eq(neatm_world_steps(w), 0);
    ck_assert_int_eq(neatm_world_run(w, NULL, NULL), -1);
    neatm_world_sense(w, 0, NULL);
    ck_assert_int_eq(neatm_world_svg(w, NULL), -1);
    neatm_morphology m = neatm_khepera_morphology();
    ck_assert_int_eq(neatm_morphology_svg(&m, NULL), -1);
    neatm_world_destroy(w);
}
END_TEST

/* The spec keys that set a bounded simulator field, and where in the def or body. */
static const char *const sim_keys[] = {
    "sim.robots", "sim.small_blocks", "sim.medium_blocks", "sim.large_blocks", "sim.steps",
    "sim.max_step", "sim.robot_diameter", "sim.grip_distance", "sim.wait_for_help",
};
static const char *const body_keys[] = {
    "neatm.fov_min", "neatm.fov_max", "neatm.range_min", "neatm.range_max",
};

/* Does the simulator take v for the spec key's field? */
static int sim_takes(const spec_key *key, double v)
{
    neatm_spec spec = neatm_gathering_spec();
    char *slot = (char *)neatm_spec_params(&spec) + key->offset;
    if (key->type == SPEC_INT)
        *(int *)slot = (int)v;
    else
        *(double *)slot = v;
    return neatm_sim_def_check(&neatm_gathering_of(&spec)->sim, NULL) == 0;
}

/* Does the simulator take v as every sensor's FOV (or range)? */
static int body_takes(const spec_key *key, double v)
{
    neatm_morphology m = neatm_khepera_morphology();
    double *slot = strstr(key->path, "fov") ? m.fov : m.range;
    slot[0] = slot[1] = v;
    return neatm_morphology_check(&m, NULL) == 0;
}

/* At and beyond each bound, the simulator answers as the spec schema does. */
static void expect_same_bounds(const spec_key *key, int (*takes)(const spec_key *, double))
{
    double below = key->type == SPEC_INT ? key->min - 1 : nextafter(key->min, -INFINITY);
    double above = key->type == SPEC_INT ? key->max + 1 : nextafter(key->max, INFINITY);
    ck_assert_msg(takes(key, key->min) == !key->min_open, "%s at its min %g", key->path, key->min);
    ck_assert_msg(takes(key, key->max) == !key->max_open, "%s at its max %g", key->path, key->max);
    ck_assert_msg(!takes(key, below), "%s below its min", key->path);
    ck_assert_msg(!takes(key, above), "%s above its max", key->path);
}

START_TEST(the_spec_schema_and_the_simulator_share_their_limits)
{
    for (size_t k = 0; k < sizeof sim_keys / sizeof sim_keys[0]; k++) {
        const spec_key *key = spec_schema_find_task(task_gathering(), sim_keys[k]);
        ck_assert_ptr_nonnull(key);
        expect_same_bounds(key, sim_takes);
    }
    for (size_t k = 0; k < sizeof body_keys / sizeof body_keys[0]; k++) {
        const spec_key *key = spec_schema_find_task(task_gathering(), body_keys[k]);
        ck_assert_ptr_nonnull(key);
        expect_same_bounds(key, body_takes);
    }
}
END_TEST

/* A value each key allows alone, but the def as a whole does not: the loader says so. */
START_TEST(the_spec_loader_runs_the_sim_def_check)
{
    char *dir = make_temp_dir();
    char *path = neatm_path_join(dir, "t.spec");
    write_text(path, "task: gathering\n");
    const char *overrides[] = {"sim.robot_diameter=1e-7"}; /* 1e7 robots across */
    neatm_spec spec;
    neatm_diag diag = {0};
    ck_assert_int_eq(neatm_spec_load(path, overrides, 1, &spec, &diag), -1);
    ck_assert_int_eq(diag.count, 1);
    ck_assert_msg(strstr(status_text(&diag.records[0]), "robot_diameter"), "got '%s'",
                  status_text(&diag.records[0]));
    neatm_diag_free(&diag);
    ck_assert_int_eq(neatm_spec_load(path, NULL, 0, &spec, &diag), 0);
    remove_tree(dir);
    free(path);
    free(dir);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("sim_api");
    TCase *tc = tcase_create("sim_api");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, the_defaults_pass_every_check);
    tcase_add_loop_test(tc, a_bad_sim_def_is_refused_naming_the_field, 0, N_DEF_ATTACKS);
    tcase_add_loop_test(tc, a_bad_morphology_is_refused_naming_the_field, 0, N_MORPH_ATTACKS);
    tcase_add_test(tc, fov_and_range_of_an_unused_type_are_not_read);
    tcase_add_test(tc, a_body_picture_names_only_what_it_draws);
    tcase_add_test(tc, a_body_pictures_sensor_numbers_do_not_overlap);
    tcase_add_test(tc, the_angle_limits_take_their_ends);
    tcase_add_test(tc, robots_in_zone_need_a_zone_they_fit);
    tcase_add_test(tc, a_failed_placement_with_no_room_for_a_reason_says_nothing);
    tcase_add_test(tc, null_defs_are_refused);
    tcase_add_loop_test(tc, a_robot_at_a_non_finite_pose_is_refused, 0, N_BAD_POSES);
    tcase_add_loop_test(tc, a_block_of_unknown_type_or_at_a_non_finite_place_is_refused, 0,
                        N_BAD_BLOCKS);
    tcase_add_loop_test(tc, an_index_outside_the_world_reads_nothing, 0, N_BAD_INDICES);
    tcase_add_test(tc, a_null_world_gets_the_documented_answer_everywhere);
    tcase_add_test(tc, the_spec_schema_and_the_simulator_share_their_limits);
    tcase_add_test(tc, the_spec_loader_runs_the_sim_def_check);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
