/* The simulator's public boundary (Box2D's B2_CHECK_DEF): a bad def, body, position, index or
 * NULL is refused with a reason that names the field, never simulated. One case per attack. */
#include "helpers.h"

#include <math.h>
#include <stddef.h>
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
static void expect_refused(int status, const char *err, const char *field)
{
    ck_assert_msg(status == -1, "%s: accepted", field);
    ck_assert_msg(strstr(err, field) != NULL, "%s: the reason '%s' does not name it", field, err);
}

START_TEST(the_defaults_pass_every_check)
{
    neatm_sim_def d = neatm_default_sim_def();
    neatm_morphology m = neatm_khepera_morphology();
    char err[256] = "";
    ck_assert_int_eq(neatm_sim_def_check(&d, err, sizeof err), 0);
    ck_assert_int_eq(neatm_morphology_check(&m, err, sizeof err), 0);
    ck_assert_int_eq(neatm_sim_def_check(&d, NULL, 0), 0);
    neatm_world *w = neatm_world_create(&d, &m, 1, err, sizeof err);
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
    char err[256] = "";
    expect_refused(neatm_sim_def_check(&d, err, sizeof err), err, a->field);
    err[0] = '\0';
    neatm_world *w = neatm_world_create(&d, &m, 1, err, sizeof err);
    neatm_world_destroy(w);
    expect_refused(w ? 0 : -1, err, a->field);
    w = neatm_world_create_empty(&d, &m);
    ck_assert_msg(w == NULL, "%s: create_empty accepted", a->field);
    ck_assert_int_eq(neatm_sim_def_check(&d, NULL, 0), -1); /* no room for a reason: fine */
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
    {"sensors[4].type", TYPE, 4, 2},
    {"sensors[0].type", TYPE, 0, -1},
    {"sensors[1].bearing", BEARING, 1, NAN},
    {"sensors[2].bearing", BEARING, 2, INFINITY},
    {"sensors[5].orientation", ORIENTATION, 5, NAN},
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
    char err[256] = "";
    expect_refused(neatm_morphology_check(&m, err, sizeof err), err, a->field);
    err[0] = '\0';
    neatm_world *w = neatm_world_create(&d, &m, 1, err, sizeof err);
    neatm_world_destroy(w);
    expect_refused(w ? 0 : -1, err, a->field);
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
    ck_assert_int_eq(neatm_morphology_check(&m, NULL, 0), 0);
    m.n_sensors = 0;
    m.fov[NEATM_SENSOR_ULTRASONIC] = NAN;
    ck_assert_int_eq(neatm_morphology_check(&m, NULL, 0), 0);
}
END_TEST

START_TEST(null_defs_are_refused)
{
    neatm_sim_def d = neatm_default_sim_def();
    neatm_morphology m = neatm_khepera_morphology();
    char err[256] = "";
    expect_refused(neatm_sim_def_check(NULL, err, sizeof err), err, "def");
    expect_refused(neatm_morphology_check(NULL, err, sizeof err), err, "morphology");
    err[0] = '\0';
    ck_assert_ptr_null(neatm_world_create(NULL, &m, 1, err, sizeof err));
    ck_assert_ptr_nonnull(strstr(err, "def"));
    err[0] = '\0';
    ck_assert_ptr_null(neatm_world_create(&d, NULL, 1, err, sizeof err));
    ck_assert_ptr_nonnull(strstr(err, "morphology"));
    ck_assert_ptr_null(neatm_world_create(NULL, &m, 1, NULL, 0)); /* no room for a reason */
    ck_assert_ptr_null(neatm_world_create_empty(NULL, &m));
    ck_assert_ptr_null(neatm_world_create_empty(&d, NULL));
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
    tcase_add_test(tc, null_defs_are_refused);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
