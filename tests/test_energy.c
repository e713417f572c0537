/* The cost of a body (docs/model.md 11): a battery per robot and a drain that grows with the
 * sensors. Every expected number is worked out here from the Khepera III-like body's figures
 * (3 ultrasonic: FOV 1.22, range 0.1; 3 IR: FOV 0.2, range 0.05), not by the simulator. */
#include "helpers.h"

#include <math.h>

#define EXACT 1e-12

static void forward(void *ctx, int robot, const double *sensors, int n, double *out)
{
    (void)ctx;
    (void)robot;
    (void)sensors;
    (void)n;
    out[0] = out[1] = 1.0;
}

static neatm_sim_def battery_def(double capacity, double per_sensor, double per_range,
                                 double per_fov)
{
    neatm_sim_def d = neatm_default_sim_def();
    d.robots = 0;
    d.blocks[0] = d.blocks[1] = d.blocks[2] = 0;
    d.energy_capacity = capacity;
    d.energy_per_sensor = per_sensor;
    d.energy_per_range = per_range;
    d.energy_per_fov = per_fov;
    return d;
}

static neatm_world *one_robot(const neatm_sim_def *d)
{
    neatm_morphology m = neatm_khepera_morphology();
    neatm_world *w = neatm_world_create_empty(d, &m);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(neatm_world_add_robot(w, 0.5, 0.5, M_PI / 2), 0);
    return w;
}

START_TEST(no_battery_by_default_and_the_paper_is_unchanged)
{
    neatm_sim_def d = neatm_default_sim_def();
    ck_assert_double_eq(d.energy_capacity, 0.0);
    neatm_morphology m = neatm_khepera_morphology();
    ck_assert_double_eq(neatm_body_cost(&d, &m), 0.0);
    d.robots = 0;
    d.blocks[1] = d.blocks[2] = 0;
    neatm_world *w = one_robot(&d);
    ck_assert_double_eq(neatm_world_robot_energy(w, 0), 1.0);
    ck_assert_int_eq(neatm_world_run(w, forward, NULL), d.steps);
    ck_assert_double_eq(neatm_world_robot_energy(w, 0), 1.0);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(a_body_costs_per_sensor_per_range_and_per_fov)
{
    neatm_morphology m = neatm_khepera_morphology();
    neatm_sim_def d = battery_def(100, 0.25, 0, 0);
    ck_assert_double_eq_tol(neatm_body_cost(&d, &m), 6 * 0.25, EXACT);
    d = battery_def(100, 0, 1, 0);
    ck_assert_double_eq_tol(neatm_body_cost(&d, &m), 3 * 0.1 + 3 * 0.05, EXACT);
    d = battery_def(100, 0, 0, 1);
    ck_assert_double_eq_tol(neatm_body_cost(&d, &m), 3 * 1.22 + 3 * 0.2, EXACT);
    m.n_sensors = 0; /* the ground sensor alone is free */
    ck_assert_double_eq(neatm_body_cost(&d, &m), 0.0);
    ck_assert_double_eq(neatm_body_cost(NULL, &m), 0.0);
}
END_TEST

START_TEST(the_battery_empties_at_the_computed_step_and_the_robot_stops)
{
    /* Drain 1 + 6 * 0.25 = 2.5 a step: 100 lasts exactly 40 steps. */
    neatm_sim_def d = battery_def(100, 0.25, 0, 0);
    neatm_world *w = one_robot(&d);
    double last_y = neatm_world_robot(w, 0).y;
    for (int s = 0; s < 40; s++) {
        ck_assert_int_eq(neatm_world_done(w), 0);
        ck_assert_double_eq_tol(neatm_world_robot_energy(w, 0), (100 - 2.5 * s) / 100, EXACT);
        neatm_world_step(w, forward, NULL);
        double y = neatm_world_robot(w, 0).y;
        ck_assert_double_gt(y, last_y); /* it drives on up to its last step */
        last_y = y;
    }
    ck_assert_double_eq(neatm_world_robot_energy(w, 0), 0.0);
    ck_assert_int_eq(neatm_world_done(w), 1); /* every battery empty: the lifetime is over */
    neatm_world_step(w, forward, NULL);
    ck_assert_double_eq(neatm_world_robot(w, 0).y, last_y);
    ck_assert_int_eq(neatm_world_steps(w), 40);
    neatm_world_destroy(w);

    /* 101 does not divide by 2.5: it acts while energy is left, 41 steps. */
    d = battery_def(101, 0.25, 0, 0);
    w = one_robot(&d);
    ck_assert_int_eq(neatm_world_run(w, forward, NULL), 41);
    ck_assert_double_eq(neatm_world_robot_energy(w, 0), 0.0);
    neatm_world_destroy(w);

    /* Range and FOV: 1 + 3 (0.1 + 1.22) + 3 (0.05 + 0.2) = 5.71 a step; 100 / 5.71 = 17.5. */
    d = battery_def(100, 0, 1, 1);
    w = one_robot(&d);
    ck_assert_int_eq(neatm_world_run(w, forward, NULL), 18);
    neatm_world_destroy(w);
}
END_TEST

/* A body with only its ground sensor: it costs nothing beyond the idle drain. */
static neatm_morphology blind_body(void)
{
    neatm_morphology m = neatm_khepera_morphology();
    m.n_sensors = 0;
    return m;
}

START_TEST(a_robot_out_of_energy_lets_go_stays_put_and_the_others_go_on)
{
    /* Two bodies: robot 0 blind (drain 1: 100 steps), robot 1 the Khepera (drain 1 + 6 * 1.5
     * = 10: 10 steps). A large block needs three: both hold on to it, waiting for help. */
    neatm_sim_def d = battery_def(100, 1.5, 0, 0);
    neatm_morphology bodies[2] = {blind_body(), neatm_khepera_morphology()};
    neatm_world *w = neatm_world_create_empty_team(&d, bodies, 2);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(neatm_world_add_block(w, NEATM_BLOCK_LARGE, 0.5, 0.5), 0);
    /* Both on its south side: the first to take a block sets the side the others join. */
    ck_assert_int_eq(neatm_world_add_robot(w, 0.495, 0.5 - 0.01 - 0.0025, M_PI / 2), 0);
    ck_assert_int_eq(neatm_world_add_robot(w, 0.505, 0.5 - 0.01 - 0.0025, M_PI / 2), 1);
    neatm_world_step(w, forward, NULL);
    ck_assert_int_eq(neatm_world_block(w, 0).attached, 2);
    while (neatm_world_steps(w) < 10)
        neatm_world_step(w, forward, NULL);
    ck_assert_int_eq(neatm_world_robot(w, 1).block, 0); /* its tenth step: still holding */
    ck_assert_double_eq(neatm_world_robot_energy(w, 1), 0.0);
    neatm_robot_state before = neatm_world_robot(w, 1);
    neatm_world_step(w, forward, NULL); /* the battery is met empty: it lets go */
    ck_assert_int_eq(neatm_world_robot(w, 1).block, -1);
    ck_assert_int_eq(neatm_world_block(w, 0).attached, 1);
    ck_assert_int_eq(neatm_world_robot(w, 0).block, 0);
    ck_assert_double_eq_tol(neatm_world_robot_energy(w, 0), (100 - 11.0) / 100, EXACT);
    ck_assert_double_eq_tol(neatm_world_mean_energy(w), (100 - 11.0) / 200, EXACT);
    for (int s = 0; s < 50; s++)
        neatm_world_step(w, forward, NULL);
    neatm_robot_state after = neatm_world_robot(w, 1);
    ck_assert_double_eq(after.x, before.x); /* it never moves again */
    ck_assert_double_eq(after.y, before.y);
    ck_assert_double_eq(after.heading, before.heading);
    ck_assert_int_eq(neatm_world_done(w), 0); /* robot 0 has energy left */
    ck_assert_int_eq(neatm_world_run(w, forward, NULL), 100);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(bad_energy_settings_are_refused)
{
    neatm_status err = {0};
    neatm_sim_def d = battery_def(-1, 0, 0, 0);
    ck_assert_int_ne(neatm_sim_def_check(&d, &err), 0);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "energy_capacity"));
    d = battery_def(100, NAN, 0, 0);
    ck_assert_int_ne(neatm_sim_def_check(&d, &err), 0);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "energy_per_sensor"));
    d = battery_def(100, 0, -0.5, 0);
    ck_assert_int_ne(neatm_sim_def_check(&d, &err), 0);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "energy_per_range"));
    d = battery_def(100, 0, 0, 2e6);
    ck_assert_int_ne(neatm_sim_def_check(&d, &err), 0);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "energy_per_fov"));
    ck_assert(isnan(neatm_world_robot_energy(NULL, 0)));
    ck_assert(isnan(neatm_world_mean_energy(NULL)));
}
END_TEST

int main(void)
{
    Suite *s = suite_create("energy");
    TCase *tc = tcase_create("energy");
    tcase_add_test(tc, no_battery_by_default_and_the_paper_is_unchanged);
    tcase_add_test(tc, a_body_costs_per_sensor_per_range_and_per_fov);
    tcase_add_test(tc, the_battery_empties_at_the_computed_step_and_the_robot_stops);
    tcase_add_test(tc, a_robot_out_of_energy_lets_go_stays_put_and_the_others_go_on);
    tcase_add_test(tc, bad_energy_settings_are_refused);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
