/* Two wheel motors (docs/model.md 2), in exact numbers: each scenario's expected pose is worked
 * out here from the geometry of the arc, not by the simulator's own code. */
#include "helpers.h"

#include <math.h>

#define D 0.013          /* Table I's d_max */
#define B 0.003          /* the wheel base: 0.75 of the robot diameter 0.004 */
#define EXACT 1e-12

typedef struct wheels {
    double left, right;  /* the two outputs, in (0, 1) */
} wheels;

static void drive(void *ctx, int robot, const double *sensors, int n, double *out)
{
    const wheels *w = ctx;
    (void)robot;
    (void)sensors;
    (void)n;
    out[0] = w->left;
    out[1] = w->right;
}

static neatm_world *one_robot(double max_step, double x, double y, double heading)
{
    neatm_sim_def d = neatm_default_sim_def();
    d.robots = 0;
    d.blocks[0] = d.blocks[1] = d.blocks[2] = 0;
    d.max_step = max_step;
    neatm_morphology m = neatm_khepera_morphology();
    neatm_world *w = neatm_world_create_empty(&d, &m);
    ck_assert_int_eq(neatm_world_add_robot(w, x, y, heading), 0);
    return w;
}

static void steps(neatm_world *w, int n, wheels *how)
{
    for (int i = 0; i < n; i++)
        neatm_world_step(w, drive, how);
}

/* The difference of two headings, in (-pi, pi]. */
static double turn_between(double a, double b)
{
    return atan2(sin(a - b), cos(a - b));
}

START_TEST(the_default_model_is_two_wheel_motors)
{
    neatm_sim_def d = neatm_default_sim_def();
    ck_assert_int_eq(d.motion, NEATM_MOTION_DIFFERENTIAL);
    ck_assert_double_eq(d.max_step, 0.0013); /* docs/model.md 2.6: the study's choice */
    ck_assert_double_eq_tol(d.wheel_base, 0.75 * d.robot_diameter, EXACT);
}
END_TEST

START_TEST(both_wheels_forward_drive_straight_ahead)
{
    neatm_world *w = one_robot(D, 0.5, 0.5, 0.0);
    wheels full = {1.0, 1.0};
    steps(w, 10, &full);
    neatm_robot_state r = neatm_world_robot(w, 0);
    ck_assert_double_eq_tol(r.x, 0.5 + 10 * D, EXACT);
    ck_assert_double_eq_tol(r.y, 0.5, EXACT);
    ck_assert_double_eq_tol(r.heading, 0.0, EXACT);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(both_wheels_back_drive_straight_backwards)
{
    neatm_world *w = one_robot(D, 0.5, 0.5, M_PI / 2); /* facing north */
    wheels back = {0.25, 0.25};                        /* each wheel at -d_max/2 */
    steps(w, 8, &back);
    neatm_robot_state r = neatm_world_robot(w, 0);
    ck_assert_double_eq_tol(r.x, 0.5, EXACT);
    ck_assert_double_eq_tol(r.y, 0.5 - 8 * 0.5 * D, EXACT);
    ck_assert_double_eq_tol(r.heading, M_PI / 2, EXACT);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(opposite_wheels_spin_in_place)
{
    neatm_world *w = one_robot(D, 0.5, 0.5, 0.3);
    wheels spin = {0.0, 1.0}; /* left back, right forward: turns left by 2 d_max / b a step */
    steps(w, 3, &spin);
    neatm_robot_state r = neatm_world_robot(w, 0);
    ck_assert_double_eq(r.x, 0.5);
    ck_assert_double_eq(r.y, 0.5);
    ck_assert_double_eq_tol(turn_between(r.heading, 0.3 + 3 * (2 * D / B)), 0.0, 1e-9);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(unequal_wheels_drive_an_arc_on_its_circle)
{
    /* vL = d/2, vR = d: the robot turns left by w = (d/2)/b a step and runs along a circle of
     * radius R = ((vL + vR)/2) / w, each step a chord of it. */
    double d = 0.0013, h0 = 0.4, x0 = 0.5, y0 = 0.5;
    neatm_world *w = one_robot(d, x0, y0, h0);
    wheels arc = {0.75, 1.0};
    double turn = 0.5 * d / B, radius = 0.75 * d / turn;
    double cx = x0 - radius * sin(h0), cy = y0 + radius * cos(h0);
    steps(w, 7, &arc);
    neatm_robot_state r = neatm_world_robot(w, 0);
    double h = h0 + 7 * turn;
    ck_assert_double_eq_tol(r.x, cx + radius * sin(h), EXACT);
    ck_assert_double_eq_tol(r.y, cy - radius * cos(h), EXACT);
    ck_assert_double_eq_tol(turn_between(r.heading, h), 0.0, EXACT);
    /* 7 chords of 0.2167 rad each: the robot has come 1.52 rad round, not along a line. */
    ck_assert_double_gt(hypot(r.x - x0, r.y - y0), 0.5 * radius);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(a_wall_cuts_the_move_short_but_the_heading_still_turns)
{
    /* Facing the east wall from 0.001 away: the chord would take it 0.0128 further. */
    double x0 = 1.0 - 0.002 - 0.001;
    neatm_world *w = one_robot(D, x0, 0.5, 0.0);
    wheels veer = {1.0, 0.95};
    double left = D, right = D * 0.9, turn = (right - left) / B;
    steps(w, 1, &veer);
    neatm_robot_state r = neatm_world_robot(w, 0);
    ck_assert_double_le(r.x, 1.0 - 0.002);
    ck_assert_double_gt(r.x, 1.0 - 0.002 - 1e-6); /* stopped at the wall, not short of it */
    ck_assert_double_eq_tol(turn_between(r.heading, turn), 0.0, EXACT);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(the_vector_model_freezes_a_robot_whose_first_output_stays_low)
{
    /* Kept for comparison: with o1 < 0.5 the robot turns round every step and goes nowhere,
     * where two wheel motors would drive it backwards. */
    neatm_world *w = one_robot(D, 0.5, 0.5, 0.0);
    neatm_sim_def d = *neatm_world_def(w);
    neatm_world_destroy(w);
    d.motion = NEATM_MOTION_VECTOR;
    neatm_morphology m = neatm_khepera_morphology();
    w = neatm_world_create_empty(&d, &m);
    neatm_world_add_robot(w, 0.5, 0.5, 0.0);
    wheels low = {0.25, 0.5};
    steps(w, 10000, &low);
    neatm_robot_state r = neatm_world_robot(w, 0);
    ck_assert_double_eq_tol(hypot(r.x - 0.5, r.y - 0.5), 0.0, EXACT);
    neatm_world_destroy(w);

    w = one_robot(D, 0.5, 0.5, 0.0);
    wheels back = {0.25, 0.25};
    steps(w, 50, &back);
    ck_assert_double_eq_tol(neatm_world_robot(w, 0).x, 0.5 - 50 * 0.5 * D, EXACT);
    neatm_world_destroy(w);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("motion");
    TCase *tc = tcase_create("motion");
    tcase_add_test(tc, the_default_model_is_two_wheel_motors);
    tcase_add_test(tc, both_wheels_forward_drive_straight_ahead);
    tcase_add_test(tc, both_wheels_back_drive_straight_backwards);
    tcase_add_test(tc, opposite_wheels_spin_in_place);
    tcase_add_test(tc, unequal_wheels_drive_an_arc_on_its_circle);
    tcase_add_test(tc, a_wall_cuts_the_move_short_but_the_heading_still_turns);
    tcase_add_test(tc, the_vector_model_freezes_a_robot_whose_first_output_stays_low);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
