/* Heterogeneous teams in the simulator: robot i has body i % n_bodies, senses with it and
 * hands its controller that body's inputs. */
#include "helpers.h"

#include <math.h>

typedef struct seen_inputs {
    int n[8];
} seen_inputs;

static void record(void *ctx, int robot, const double *sensors, int n, double *out)
{
    seen_inputs *s = ctx;
    (void)sensors;
    if (robot < 8)
        s->n[robot] = n;
    out[0] = out[1] = 0.5;
}

static neatm_morphology three_ir(void)
{
    neatm_morphology m = neatm_khepera_morphology();
    m.n_sensors = 3;
    for (int s = 0; s < 3; s++) {
        m.sensors[s].type = NEATM_SENSOR_IR;
        m.sensors[s].bearing = s - 1.0;
        m.sensors[s].orientation = 0.0;
    }
    m.range[NEATM_SENSOR_IR] = 0.5;
    return m;
}

START_TEST(each_role_has_its_own_body)
{
    neatm_sim_def d = neatm_default_sim_def();
    d.robots = 6;
    neatm_morphology bodies[2] = {neatm_khepera_morphology(), three_ir()};
    neatm_status err = {0};
    neatm_world *w = neatm_world_create_team(&d, bodies, 2, 5, &err);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(neatm_world_body_count(w), 2);
    for (int i = 0; i < 6; i++)
        ck_assert_int_eq(neatm_world_robot_morphology(w, i)->n_sensors, i % 2 ? 3 : 6);
    ck_assert_ptr_null(neatm_world_robot_morphology(w, 6));
    seen_inputs s = {{0}};
    neatm_world_step(w, record, &s);
    for (int i = 0; i < 6; i++)
        ck_assert_int_eq(s.n[i], i % 2 ? 4 : 7); /* cone sensors plus the ground sensor */
    /* What a robot senses is its own body's reading. */
    double values[8];
    neatm_world_sense(w, 1, values);
    neatm_world *alone = neatm_world_create(&d, &bodies[1], 5, &err);
    neatm_world_step(alone, record, &s);
    double same[8];
    neatm_world_sense(alone, 1, same);
    for (int k = 0; k < 4; k++)
        ck_assert(values[k] == same[k] || (isnan(values[k]) && isnan(same[k])));
    neatm_world_destroy(alone);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(one_body_is_the_homogeneous_team)
{
    neatm_sim_def d = neatm_default_sim_def();
    neatm_morphology m = neatm_khepera_morphology();
    neatm_status err = {0};
    neatm_world *a = neatm_world_create(&d, &m, 9, &err);
    neatm_world *b = neatm_world_create_team(&d, &m, 1, 9, &err);
    seen_inputs s;
    for (int k = 0; k < 200; k++) {
        neatm_world_step(a, record, &s);
        neatm_world_step(b, record, &s);
    }
    ck_assert_uint_eq(neatm_world_hash(a), neatm_world_hash(b));
    neatm_world_destroy(a);
    neatm_world_destroy(b);
}
END_TEST

START_TEST(a_team_of_bad_bodies_is_refused)
{
    neatm_sim_def d = neatm_default_sim_def();
    neatm_morphology bodies[NEATM_MAX_BODIES + 1];
    for (int k = 0; k <= NEATM_MAX_BODIES; k++)
        bodies[k] = neatm_khepera_morphology();
    neatm_status err = {0};
    ck_assert_ptr_null(neatm_world_create_team(&d, bodies, 0, 1, &err));
    ck_assert_ptr_nonnull(strstr(status_text(&err), "1 to 64 bodies"));
    ck_assert_ptr_null(
        neatm_world_create_team(&d, bodies, NEATM_MAX_BODIES + 1, 1, &err));
    bodies[1].range[0] = 2.0;
    ck_assert_ptr_null(neatm_world_create_team(&d, bodies, 2, 1, &err));
    ck_assert_ptr_nonnull(strstr(status_text(&err), "range[0]"));
    ck_assert_ptr_null(neatm_world_create_team(&d, NULL, 2, 1, &err));
    ck_assert_ptr_nonnull(strstr(status_text(&err), "morphology is NULL"));
    ck_assert_ptr_null(neatm_world_create_empty_team(&d, bodies, 2));
}
END_TEST

int main(void)
{
    Suite *s = suite_create("team");
    TCase *tc = tcase_create("team");
    tcase_add_test(tc, each_role_has_its_own_body);
    tcase_add_test(tc, one_body_is_the_homogeneous_team);
    tcase_add_test(tc, a_team_of_bad_bodies_is_refused);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
