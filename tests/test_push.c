/* Pushing (docs/model.md 4): a group makes progress or stays where it is, never oscillating;
 * and a controller may read sensors through the public API in the middle of a step. */
#include "helpers.h"

#include <math.h>

static void stand_still(void *ctx, int robot, const double *sensors, int n, double *out)
{
    (void)ctx;
    (void)robot;
    (void)sensors;
    (void)n;
    out[0] = out[1] = 0.5;
}

static neatm_world *empty_world(neatm_sim_def d)
{
    d.robots = 0;
    d.blocks[0] = d.blocks[1] = d.blocks[2] = 0;
    d.max_step = 0.013; /* Table I's d_max: the scenarios' distances are worked out for it */
    neatm_morphology m = neatm_khepera_morphology();
    return neatm_world_create_empty(&d, &m);
}

START_TEST(a_block_blocked_by_another_slides_round_it_and_is_gathered)
{
    /* A small block pushed south onto a large one that lies in the zone: the straight way is
     * blocked, so it slides east until it clears the large block, then goes on south. An
     * earlier rule chose the side afresh each step and slid x 0.5 -> 0.513 -> 0.5 forever. */
    neatm_world *w = empty_world(neatm_default_sim_def());
    ck_assert_int_eq(neatm_world_add_block(w, NEATM_BLOCK_LARGE, 0.5, 0.085), 0);
    ck_assert_int_eq(neatm_world_add_block(w, NEATM_BLOCK_SMALL, 0.5, 0.13), 1);
    ck_assert_int_eq(neatm_world_add_robot(w, 0.5, 0.138, -M_PI / 2), 0);
    double last_x = 0.5;
    int gathered_at = -1;
    for (int s = 1; s <= 100 && gathered_at < 0; s++) {
        neatm_world_step(w, stand_still, NULL);
        neatm_block_state b = neatm_world_block(w, 1);
        ck_assert_double_ge(b.x, last_x); /* never back the way it came */
        last_x = b.x;
        if (b.gathered)
            gathered_at = s;
    }
    ck_assert_int_gt(gathered_at, 0);
    /* Two slides of d_max east take it clear of the large block (east edge 0.51). */
    ck_assert_double_eq_tol(neatm_world_block(w, 1).x, 0.5 + 2 * 0.013, 1e-9);
    ck_assert_double_eq(neatm_world_block(w, 0).x, 0.5); /* nobody pushed the large one */
    neatm_world_destroy(w);
}
END_TEST

START_TEST(a_block_jammed_in_a_corner_stays_where_it_is)
{
    /* A small block in the south-west corner, a large block touching its east side, pushed from
     * the north: the way to the zone (east) is blocked, so is the slide east, and the slide west
     * ends at the wall at once. Coming straight back from there gains nothing, so the group
     * stays; an earlier rule bounced it between the wall and the large block forever. */
    neatm_world *w = empty_world(neatm_default_sim_def());
    ck_assert_int_eq(neatm_world_add_block(w, NEATM_BLOCK_SMALL, 0.0051, 0.0062), 0);
    ck_assert_int_eq(neatm_world_add_block(w, NEATM_BLOCK_LARGE, 0.0203, 0.0102), 1);
    ck_assert_int_eq(neatm_world_add_robot(w, 0.0051, 0.0142, -M_PI / 2), 0);
    for (int s = 0; s < 10; s++)
        neatm_world_step(w, stand_still, NULL);
    neatm_block_state before = neatm_world_block(w, 0);
    neatm_robot_state pusher = neatm_world_robot(w, 0);
    ck_assert_int_eq(before.attached, 1);
    for (int s = 0; s < 500; s++) {
        neatm_world_step(w, stand_still, NULL);
        neatm_block_state b = neatm_world_block(w, 0);
        neatm_robot_state r = neatm_world_robot(w, 0);
        ck_assert_double_eq(b.x, before.x);
        ck_assert_double_eq(b.y, before.y);
        ck_assert_double_eq(r.x, pusher.x);
        ck_assert_double_eq(r.y, pusher.y);
    }
    ck_assert_int_eq(neatm_world_block(w, 0).gathered, 0);
    ck_assert_int_eq(neatm_world_block(w, 0).attached, 1);
    neatm_world_destroy(w);
}
END_TEST

/* Drives straight ahead at full speed, reading its own sensors through the public API first, as
 * a controller that wants other robots' readings might. */
typedef struct probing {
    neatm_world *w;
    double values[NEATM_MAX_SENSORS + 1];
} probing;

static void probe_then_drive(void *ctx, int robot, const double *sensors, int n, double *out)
{
    probing *p = ctx;
    (void)sensors;
    (void)n;
    neatm_world_sense(p->w, robot, p->values);
    out[0] = out[1] = 1.0;
}

START_TEST(sensing_from_inside_a_controller_leaves_the_step_alone)
{
    neatm_sim_def d = neatm_default_sim_def();
    d.wait_for_help = 0; /* it lets go at once and is pressed against the block again */
    neatm_world *w = empty_world(d);
    ck_assert_int_eq(neatm_world_add_block(w, NEATM_BLOCK_LARGE, 0.9, 0.9), 0);
    ck_assert_int_eq(neatm_world_add_block(w, NEATM_BLOCK_LARGE, 0.5, 0.5), 1);
    ck_assert_int_eq(neatm_world_add_robot(w, 0.47, 0.5, 0.0), 0);
    probing p = {w, {0}};
    for (int s = 0; s < 30; s++) {
        neatm_world_step(w, probe_then_drive, &p);
        /* The block's west face is at 0.49: the robot's east edge never passes it. */
        ck_assert_double_le(neatm_world_robot(w, 0).x + 0.002, 0.49);
    }
    ck_assert_double_gt(neatm_world_robot(w, 0).x + 0.002, 0.49 - 1e-6); /* it got there */
    neatm_world_destroy(w);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("push");
    TCase *tc = tcase_create("push");
    tcase_add_test(tc, a_block_blocked_by_another_slides_round_it_and_is_gathered);
    tcase_add_test(tc, a_block_jammed_in_a_corner_stays_where_it_is);
    tcase_add_test(tc, sensing_from_inside_a_controller_leaves_the_step_alone);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
