/* Scenario tests of the gathering simulator: one per rule, robots and blocks placed by hand. */
#include "helpers.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static neatm_sim_def empty_def(void)
{
    neatm_sim_def d = neatm_default_sim_def();
    d.robots = 0;
    d.blocks[0] = d.blocks[1] = d.blocks[2] = 0;
    d.max_step = 0.013; /* Table I's d_max: the scenarios' distances are worked out for it */
    return d;
}

/* Straight ahead at d_max/2: both wheels at 2 * 0.75 - 1 = half speed. */
static void forward(void *ctx, int robot, const double *sensors, int n, double *out)
{
    (void)ctx;
    (void)robot;
    (void)sensors;
    (void)n;
    out[0] = 0.75;
    out[1] = 0.75;
}

static void run_steps(neatm_world *w, int n, neatm_controller_fn f)
{
    for (int i = 0; i < n; i++)
        neatm_world_step(w, f, NULL);
}

static neatm_world *scene(neatm_sim_def d)
{
    neatm_morphology m = neatm_khepera_morphology();
    return neatm_world_create_empty(&d, &m);
}

START_TEST(one_robot_moves_a_small_block_but_not_a_medium_one)
{
    for (int type = 0; type < 2; type++) {
        neatm_world *w = scene(empty_def());
        double h = type == 0 ? 0.005 : 0.0075;
        ck_assert_int_eq(neatm_world_add_block(w, type, 0.5, 0.5), 0);
        ck_assert_int_eq(neatm_world_add_robot(w, 0.5 - h - 0.002 - 0.003, 0.5, 0.0), 0);
        run_steps(w, 3, forward);
        ck_assert_int_eq(neatm_world_robot(w, 0).block, 0);
        run_steps(w, 50, forward);
        neatm_block_state b = neatm_world_block(w, 0);
        if (type == 0)
            ck_assert_double_lt(b.y, 0.5 - 0.2); /* pushed south toward the zone */
        else
            ck_assert_double_eq(b.y, 0.5); /* waits for help */
        neatm_world_destroy(w);
    }
}
END_TEST

START_TEST(two_on_one_side_move_a_medium_block_three_a_large_one)
{
    for (int type = 1; type <= 2; type++) {
        neatm_world *w = scene(empty_def());
        double h = type == 1 ? 0.0075 : 0.01;
        neatm_world_add_block(w, type, 0.5, 0.5);
        /* type + 1 robots on the west side, then check the block only moves with all. */
        for (int k = 0; k < type; k++)
            ck_assert_int_ge(neatm_world_add_robot(w, 0.5 - h - 0.005, 0.5 - h + 0.0025 + 0.005 * k,
                                                   0.0), 0);
        run_steps(w, 30, forward);
        ck_assert_int_eq(neatm_world_block(w, 0).attached, type);
        ck_assert_double_eq(neatm_world_block(w, 0).y, 0.5); /* one short: no motion */
        ck_assert_int_ge(neatm_world_add_robot(w, 0.5 - h - 0.005, 0.5 - h + 0.0025 + 0.005 * type,
                                               0.0), 0);
        run_steps(w, 30, forward);
        ck_assert_int_eq(neatm_world_block(w, 0).attached, type + 1);
        ck_assert_double_lt(neatm_world_block(w, 0).y, 0.5 - 0.1);
        neatm_world_destroy(w);
    }
}
END_TEST

START_TEST(a_robot_cannot_attach_on_a_second_side)
{
    neatm_sim_def d = empty_def();
    d.sensing = NEATM_SENSING_SEQUENTIAL; /* robot 0 grips first, as it moves first */
    neatm_world *w = scene(d);
    neatm_world_add_block(w, 1, 0.5, 0.5); /* medium, half 0.0075 */
    neatm_world_add_robot(w, 0.5 - 0.0075 - 0.004, 0.5, 0.0);    /* west, facing east */
    neatm_world_add_robot(w, 0.5, 0.5 + 0.0075 + 0.004, -M_PI / 2); /* north, facing south */
    run_steps(w, 20, forward);
    neatm_block_state b = neatm_world_block(w, 0);
    ck_assert_int_eq(b.sticky_side, 2); /* west, fixed by the first robot */
    ck_assert_int_eq(b.attached, 1);
    ck_assert_int_eq(neatm_world_robot(w, 0).block, 0);
    ck_assert_int_eq(neatm_world_robot(w, 1).block, -1);
    ck_assert_double_eq(b.y, 0.5);
    neatm_world_destroy(w);
}
END_TEST

static double gap_to_block(neatm_world *w, int robot, int block, double h)
{
    neatm_robot_state r = neatm_world_robot(w, robot);
    neatm_block_state b = neatm_world_block(w, block);
    double dx = fabs(r.x - b.x) - h, dy = fabs(r.y - b.y) - h;
    dx = dx > 0 ? dx : 0;
    dy = dy > 0 ? dy : 0;
    return sqrt(dx * dx + dy * dy) - 0.002;
}

START_TEST(nothing_passes_through_blocks_walls_or_robots)
{
    for (int hash = 0; hash < 2; hash++) {
        neatm_sim_def d = empty_def();
        d.max_step = 0.05; /* 25 robot diameters a step: tunnelling would show */
        d.spatial_hash = hash;
        neatm_world *w = scene(d);
        neatm_world_add_block(w, 0, 0.5, 0.5);
        neatm_world_add_robot(w, 0.4, 0.5, 0.0);        /* toward the block */
        neatm_world_add_robot(w, 0.1, 0.8, M_PI);       /* toward the west wall */
        neatm_world_add_robot(w, 0.3, 0.3, 0.0);        /* head on with the next */
        neatm_world_add_robot(w, 0.33, 0.3, M_PI);
        neatm_world_add_robot(w, 0.9, 0.9, M_PI / 4);   /* into the north-east corner */
        for (int s = 0; s < 40; s++) {
            neatm_world_step(w, forward, NULL);
            ck_assert_double_ge(gap_to_block(w, 0, 0, 0.005), 0.0);
            neatm_robot_state r1 = neatm_world_robot(w, 1), r4 = neatm_world_robot(w, 4);
            ck_assert_double_ge(r1.x, 0.002);
            ck_assert_double_le(r4.x, 1.0 - 0.002);
            ck_assert_double_le(r4.y, 1.0 - 0.002);
            neatm_robot_state a = neatm_world_robot(w, 2), b = neatm_world_robot(w, 3);
            ck_assert_double_ge(hypot(a.x - b.x, a.y - b.y), 0.004);
            ck_assert_double_lt(a.x, b.x); /* never swapped sides */
        }
        ck_assert_double_lt(neatm_world_robot(w, 0).x, 0.5);
        ck_assert_double_lt(neatm_world_robot(w, 1).x, 0.0021); /* reached the wall */
        neatm_world_destroy(w);
    }
}
END_TEST

START_TEST(a_gathered_block_counts_once_and_is_not_attached_again)
{
    neatm_sim_def d = empty_def();
    neatm_world *w = scene(d);
    neatm_world_add_block(w, 0, 0.5, 0.12);                 /* small, just north of the zone */
    neatm_world_add_block(w, 2, 0.9, 0.9);                  /* a large one nobody moves */
    neatm_world_add_robot(w, 0.5, 0.12 + 0.005 + 0.004, -M_PI / 2); /* north of it, facing south */
    run_steps(w, 40, forward);
    neatm_block_state b = neatm_world_block(w, 0);
    ck_assert(b.gathered);
    ck_assert_double_le(b.y + 0.005, 0.1);
    ck_assert_int_eq(neatm_world_robot(w, 0).block, -1); /* let go */
    neatm_fitness f = neatm_world_fitness(w);
    ck_assert_double_eq(f.value_gathered, 1.0);
    /* The robot keeps driving into it: it stays free, and the block counts once. */
    run_steps(w, 200, forward);
    ck_assert_int_eq(neatm_world_robot(w, 0).block, -1);
    ck_assert_double_eq(neatm_world_fitness(w).value_gathered, 1.0);
    ck_assert_double_ge(gap_to_block(w, 0, 0, 0.005), 0.0); /* and is still an obstacle */
    neatm_world_destroy(w);
}
END_TEST

/* One sensor, to look through. */
static neatm_morphology one_sensor(neatm_sensor_type type, double fov, double range)
{
    neatm_morphology m;
    m.n_sensors = 1;
    m.sensors[0].type = type;
    m.sensors[0].bearing = 0.0;
    m.sensors[0].orientation = 0.0;
    m.fov[0] = m.fov[1] = fov;
    m.range[0] = m.range[1] = range;
    return m;
}

static double read_sensor(neatm_world *w, int robot, int which)
{
    double v[NEATM_MAX_SENSORS + 1];
    neatm_world_sense(w, robot, v);
    return v[which];
}

START_TEST(a_sensor_sees_inside_its_cone_only)
{
    neatm_sim_def d = empty_def();
    neatm_morphology m = one_sensor(NEATM_SENSOR_ULTRASONIC, 1.0, 0.1);
    neatm_world *w = neatm_world_create_empty(&d, &m);
    neatm_world_add_robot(w, 0.5, 0.5, 0.0);
    neatm_world_add_robot(w, 0.55, 0.5, 0.0);
    /* Apex at 0.502, nearest point of the other at 0.548: d = 0.046, linear response. */
    ck_assert_double_eq_tol(read_sensor(w, 0, 0), 1.0 - 0.046 / 0.1, 1e-12);
    neatm_world_destroy(w);

    /* Off the axis by 0.6 rad (half the FOV is 0.5, the disc subtends 0.04): unseen. */
    w = neatm_world_create_empty(&d, &m);
    neatm_world_add_robot(w, 0.5, 0.5, 0.0);
    neatm_world_add_robot(w, 0.502 + 0.05 * cos(0.6), 0.5 + 0.05 * sin(0.6), 0.0);
    ck_assert_double_eq(read_sensor(w, 0, 0), 0.0);
    neatm_world_destroy(w);

    /* Inside the FOV but past the range: unseen. */
    w = neatm_world_create_empty(&d, &m);
    neatm_world_add_robot(w, 0.5, 0.5, 0.0);
    neatm_world_add_robot(w, 0.5 + 0.002 + 0.1 + 0.0021, 0.5, 0.0);
    ck_assert_double_eq(read_sensor(w, 0, 0), 0.0);
    neatm_world_destroy(w);

    /* A block straight ahead, IR: min(1, (d0/d)^2) with d0 = 0.05 * range. */
    neatm_morphology ir = one_sensor(NEATM_SENSOR_IR, 0.2, 0.1);
    w = neatm_world_create_empty(&d, &ir);
    neatm_world_add_robot(w, 0.5, 0.5, 0.0);
    neatm_world_add_block(w, 0, 0.5 + 0.002 + 0.02 + 0.005, 0.5);
    ck_assert_double_eq_tol(read_sensor(w, 0, 0), (0.005 / 0.02) * (0.005 / 0.02), 1e-12);
    /* A block whose near corner pokes into the cone's edge is seen at that edge. */
    neatm_world_destroy(w);
    w = neatm_world_create_empty(&d, &m);
    neatm_world_add_robot(w, 0.5, 0.5, 0.0);
    neatm_world_add_block(w, 0, 0.56, 0.5 + 0.03 + 0.005 - 0.001);
    ck_assert_double_gt(read_sensor(w, 0, 0), 0.0);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(walls_are_seen_and_the_ground_sensor_reads_the_zone)
{
    neatm_sim_def d = empty_def();
    neatm_morphology m = one_sensor(NEATM_SENSOR_ULTRASONIC, 1.0, 0.1);
    neatm_world *w = neatm_world_create_empty(&d, &m);
    neatm_world_add_robot(w, 0.05, 0.5, M_PI);   /* facing the west wall, apex at 0.048 */
    neatm_world_add_robot(w, 0.5, 0.05, 0.0);    /* in the zone, facing east: nothing seen */
    neatm_world_add_robot(w, 0.5, 0.102, 0.0);   /* just outside the zone */
    ck_assert_double_eq_tol(read_sensor(w, 0, 0), 1.0 - 0.048 / 0.1, 1e-12);
    ck_assert_double_eq(read_sensor(w, 1, 0), 0.0);
    ck_assert_double_eq(read_sensor(w, 0, 1), 0.0); /* ground */
    ck_assert_double_eq(read_sensor(w, 1, 1), 1.0);
    ck_assert_double_eq(read_sensor(w, 2, 1), 0.0);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(fitness_is_equation_2)
{
    /* All gathered early: 100 * vc/vt + 20 * (1 - se/st), and the lifetime ends. */
    neatm_sim_def d = empty_def();
    d.steps = 1000;
    neatm_world *w = scene(d);
    neatm_world_add_block(w, 0, 0.5, 0.2);
    neatm_world_add_robot(w, 0.5, 0.2 + 0.005 + 0.004, -M_PI / 2);
    /* Step 1 the robot closes the 0.002 gap and grips; from then the block goes d_max = 0.013
     * a step toward y = 0.1 - 1.25 * 0.005 and is in once its top is at 0.1: after 9 pushes
     * (0.2 - 8 * 0.013 = 0.096 is still out by 0.001). */
    ck_assert_int_eq(neatm_world_run(w, forward, NULL), 9);
    neatm_fitness f = neatm_world_fitness(w);
    ck_assert(f.all_gathered);
    ck_assert_double_eq_tol(f.raw, 100.0 + 20.0 * (1.0 - 9 / 1000.0), 1e-12); /* 119.82 */
    ck_assert_double_eq_tol(f.normalized, 119.82 / 120.0, 1e-12);
    ck_assert_double_eq(f.task_performance, 100.0);
    neatm_world_destroy(w);

    /* A small block in (value 1), a medium one left (value 2): 100/3, no bonus. */
    w = scene(d);
    neatm_world_add_block(w, 0, 0.5, 0.2);
    neatm_world_add_block(w, 1, 0.9, 0.9);
    neatm_world_add_robot(w, 0.5, 0.2 + 0.005 + 0.004, -M_PI / 2);
    run_steps(w, 9, forward); /* the small one is in, as above: still no time bonus */
    ck_assert_double_eq_tol(neatm_world_fitness(w).raw, 100.0 / 3.0, 1e-12);
    ck_assert_int_eq(neatm_world_run(w, forward, NULL), 1000);
    f = neatm_world_fitness(w);
    ck_assert(!f.all_gathered);
    ck_assert_double_eq_tol(f.raw, 100.0 / 3.0, 1e-12);
    ck_assert_double_eq_tol(f.task_performance, 100.0 / 3.0, 1e-12);
    neatm_world_destroy(w);
}
END_TEST

/* Fixed motor outputs, from ctx. */
static void constant(void *ctx, int robot, const double *sensors, int n, double *out)
{
    const double *o = ctx;
    (void)robot;
    (void)sensors;
    (void)n;
    out[0] = o[0];
    out[1] = o[1];
}

/* One step of a lone robot at (0.5, 0.5) with heading h and motor outputs o, under the
 * earlier (vector) motion model, which these cases pin; tests/test_motion.c has the default. */
static neatm_robot_state one_step(double h, double o0, double o1)
{
    neatm_sim_def d = empty_def();
    d.motion = NEATM_MOTION_VECTOR;
    neatm_world *w = scene(d);
    neatm_world_add_robot(w, 0.5, 0.5, h);
    double o[2] = {o0, o1};
    neatm_world_step(w, constant, o);
    neatm_robot_state r = neatm_world_robot(w, 0);
    neatm_world_destroy(w);
    return r;
}

START_TEST(the_second_output_moves_sideways_and_the_robot_faces_its_motion)
{
    /* o2 = 1: d_max / 2 = 0.0065 to the robot's left, now facing there. */
    neatm_robot_state r = one_step(0.0, 0.5, 1.0);
    ck_assert_double_eq_tol(r.x, 0.5, 1e-15);
    ck_assert_double_eq_tol(r.y, 0.5065, 1e-15);
    ck_assert_double_eq_tol(r.heading, M_PI / 2, 1e-12);
    /* Forward and right alike: 0.00325 each way, heading -45 degrees. */
    r = one_step(0.0, 0.75, 0.25);
    ck_assert_double_eq_tol(r.x, 0.50325, 1e-15);
    ck_assert_double_eq_tol(r.y, 0.49675, 1e-15);
    ck_assert_double_eq_tol(r.heading, -M_PI / 4, 1e-12);
    /* Facing north, 0.0065 forward and 0.00325 left: to (-0.00325, 0.0065), heading
     * atan2(2, -1) = 2.0344439357957027. */
    r = one_step(M_PI / 2, 1.0, 0.75);
    ck_assert_double_eq_tol(r.x, 0.49675, 1e-15);
    ck_assert_double_eq_tol(r.y, 0.5065, 1e-15);
    ck_assert_double_eq_tol(r.heading, 2.0344439357957027, 1e-12);
    /* Outputs outside [0, 1] count as the nearest bound (3 -> 1, -2 -> 0); NaN as 0.5. */
    r = one_step(0.0, 3.0, -2.0);
    ck_assert_double_eq_tol(r.x, 0.5065, 1e-15);
    ck_assert_double_eq_tol(r.y, 0.4935, 1e-15);
    r = one_step(0.0, NAN, 0.5);
    ck_assert_double_eq(r.x, 0.5);
    ck_assert_double_eq(r.y, 0.5);
}
END_TEST

START_TEST(a_robot_gives_up_waiting_after_wait_for_help)
{
    neatm_sim_def d = empty_def();
    d.wait_for_help = 10;
    neatm_world *w = scene(d);
    neatm_world_add_block(w, 1, 0.5, 0.5);
    neatm_world_add_robot(w, 0.5 - 0.0075 - 0.004, 0.5, 0.0);
    /* It grips in step 1 and waits from then on: 10 steps of waiting are allowed, the 11th
     * is one too many. */
    run_steps(w, 10, forward);
    ck_assert_int_eq(neatm_world_robot(w, 0).block, 0);
    run_steps(w, 1, forward);
    ck_assert_int_eq(neatm_world_robot(w, 0).block, -1);
    run_steps(w, 20, forward); /* still pressed against it: it does not join again */
    ck_assert_int_eq(neatm_world_robot(w, 0).block, -1);
    neatm_world_destroy(w);
}
END_TEST

/* A deterministic controller that reacts to what it senses. */
static void reactive(void *ctx, int robot, const double *sensors, int n, double *out)
{
    (void)ctx;
    double a = 0.3 * sin(robot * 1.7);
    for (int i = 0; i < n; i++)
        a += (i % 2 ? 0.7 : -0.9) * sensors[i];
    out[0] = 0.8 - 0.3 * sensors[0];
    out[1] = 1.0 / (1.0 + exp(-3.0 * a));
}

/* specs/swarm.spec's world (500 robots, 25 times environment 1), with the Khepera body and
 * with long sensors that reach across grid cells: the hash changes nothing. */
START_TEST(a_swarm_is_the_same_with_the_hash_on_or_off)
{
    neatm_sim_def d = neatm_default_sim_def();
    d.width = d.height = 5.0;
    d.zone_x0 = 1.25;
    d.zone_x1 = 3.75;
    d.zone_y1 = 0.5;
    d.robots = 500;
    d.blocks[1] = 125;
    d.blocks[2] = 250;
    d.steps = 200;
    neatm_morphology bodies[2] = {neatm_khepera_morphology(), neatm_khepera_morphology()};
    bodies[1].range[NEATM_SENSOR_IR] = 0.6;
    bodies[1].fov[NEATM_SENSOR_IR] = 2.0;
    neatm_status err = {0};
    for (int b = 0; b < 2; b++) {
        d.spatial_hash = 1;
        neatm_world *on = neatm_world_create(&d, &bodies[b], 8, &err);
        d.spatial_hash = 0;
        neatm_world *off = neatm_world_create(&d, &bodies[b], 8, &err);
        ck_assert_ptr_nonnull(on);
        ck_assert_ptr_nonnull(off);
        ck_assert_uint_eq(neatm_world_hash(on), neatm_world_hash(off));
        for (int s = 0; s < d.steps; s++) {
            neatm_world_step(on, reactive, NULL);
            neatm_world_step(off, reactive, NULL);
        }
        ck_assert_uint_eq(neatm_world_hash(on), neatm_world_hash(off));
        ck_assert_int_eq(neatm_world_steps(on), d.steps);
        neatm_world_destroy(on);
        neatm_world_destroy(off);
    }
}
END_TEST

START_TEST(random_layouts_are_valid_and_reproducible)
{
    neatm_sim_def d = neatm_default_sim_def();
    neatm_morphology m = neatm_khepera_morphology();
    neatm_status err = {0};
    for (int inside = 0; inside < 2; inside++) {
        d.robots_in_zone = inside;
        neatm_world *w = neatm_world_create(&d, &m, 5, &err);
        ck_assert_ptr_nonnull(w);
        ck_assert_int_eq(neatm_world_robot_count(w), 20);
        ck_assert_int_eq(neatm_world_block_count(w), 15);
        for (int k = 0; k < 15; k++) {
            neatm_block_state b = neatm_world_block(w, k);
            double h = d.block_size[b.type] / 2;
            ck_assert(b.y - h > 0.1 || b.x + h < 0.25 || b.x - h > 0.75); /* outside the zone */
        }
        for (int i = 0; i < 20; i++) {
            neatm_robot_state r = neatm_world_robot(w, i);
            int in_zone = r.x >= 0.25 && r.x <= 0.75 && r.y <= 0.1;
            ck_assert_int_eq(in_zone, inside);
            for (int j = 0; j < i; j++) {
                neatm_robot_state o = neatm_world_robot(w, j);
                ck_assert_double_ge(hypot(r.x - o.x, r.y - o.y), 0.004);
            }
        }
        neatm_world_destroy(w);
    }
    neatm_world *a = neatm_world_create(&d, &m, 9, &err);
    neatm_world *b = neatm_world_create(&d, &m, 9, &err);
    neatm_world *c = neatm_world_create(&d, &m, 10, &err);
    ck_assert_uint_eq(neatm_world_hash(a), neatm_world_hash(b));
    ck_assert_uint_ne(neatm_world_hash(a), neatm_world_hash(c));
    neatm_world_destroy(a);
    neatm_world_destroy(b);
    neatm_world_destroy(c);

    d.robots = 10000; /* the most a def may have, and more than the arena holds */
    d.width = d.height = 0.3;
    d.zone_x0 = 0.05;
    d.zone_x1 = 0.25;
    d.zone_y1 = 0.05;
    ck_assert_ptr_null(neatm_world_create(&d, &m, 1, &err));
    ck_assert_ptr_nonnull(strstr(status_text(&err), "cannot place robot"));
}
END_TEST

START_TEST(same_trajectory_with_the_hash_on_or_off)
{
    neatm_sim_def d = neatm_default_sim_def();
    d.blocks[0] = 10; /* small ones too, so that blocks move */
    neatm_morphology m = neatm_khepera_morphology();
    neatm_status err = {0};
    d.spatial_hash = 1;
    neatm_world *on = neatm_world_create(&d, &m, 21, &err);
    neatm_world *again = neatm_world_create(&d, &m, 21, &err);
    d.spatial_hash = 0;
    neatm_world *off = neatm_world_create(&d, &m, 21, &err);
    int moved_blocks = 0;
    for (int s = 0; s < 3000; s++) {
        neatm_world_step(on, reactive, NULL);
        neatm_world_step(again, reactive, NULL);
        neatm_world_step(off, reactive, NULL);
        if (s % 50 == 0) {
            ck_assert_uint_eq(neatm_world_hash(on), neatm_world_hash(off));
            ck_assert_uint_eq(neatm_world_hash(on), neatm_world_hash(again));
        }
    }
    ck_assert_uint_eq(neatm_world_hash(on), neatm_world_hash(off));
    for (int k = 0; k < neatm_world_block_count(on); k++)
        moved_blocks += neatm_world_block(on, k).attached > 0 || neatm_world_block(on, k).gathered;
    ck_assert_int_gt(moved_blocks, 0); /* the scenario exercised attachment */
    neatm_world_destroy(on);
    neatm_world_destroy(again);
    neatm_world_destroy(off);
}
END_TEST

START_TEST(no_more_robots_attach_than_a_block_needs)
{
    /* Three robots reach the west side of a medium block (2 needed) in the same step: the
     * third, last in index order, finds it full. */
    neatm_sim_def d = empty_def();
    d.sensing = NEATM_SENSING_SEQUENTIAL;
    neatm_world *w = scene(d);
    neatm_world_add_block(w, 1, 0.5, 0.5);
    for (int k = 0; k < 3; k++)
        ck_assert_int_eq(neatm_world_add_robot(w, 0.5 - 0.0075 - 0.003, 0.495 + 0.005 * k, 0.0), k);
    run_steps(w, 1, forward);
    ck_assert_int_eq(neatm_world_block(w, 0).attached, 2);
    ck_assert_int_eq(neatm_world_robot(w, 0).block, 0);
    ck_assert_int_eq(neatm_world_robot(w, 1).block, 0);
    ck_assert_int_eq(neatm_world_robot(w, 2).block, -1);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(each_sensor_type_has_its_own_range_and_fov)
{
    /* An IR (range 0.05, FOV 0.2) and an ultrasonic sensor (0.1, 1.0), both straight ahead
     * at the rim point (0.502, 0.5). */
    neatm_sim_def d = empty_def();
    neatm_morphology m = one_sensor(NEATM_SENSOR_IR, 0.2, 0.05);
    m.n_sensors = 2;
    m.sensors[1] = m.sensors[0];
    m.sensors[1].type = NEATM_SENSOR_ULTRASONIC;
    m.fov[NEATM_SENSOR_ULTRASONIC] = 1.0;
    m.range[NEATM_SENSOR_ULTRASONIC] = 0.1;
    /* A robot 0.07 ahead: past the IR range, inside the ultrasonic one. */
    neatm_world *w = neatm_world_create_empty(&d, &m);
    neatm_world_add_robot(w, 0.5, 0.5, 0.0);
    neatm_world_add_robot(w, 0.502 + 0.07 + 0.002, 0.5, 0.0);
    ck_assert_double_eq(read_sensor(w, 0, 0), 0.0);
    ck_assert_double_eq_tol(read_sensor(w, 0, 1), 1.0 - 0.07 / 0.1, 1e-12);
    neatm_world_destroy(w);
    /* A robot 0.03 away, 0.3 rad off the axis (its disc subtends 0.0625): outside the IR
     * cone (half 0.1), inside the ultrasonic one (half 0.5). */
    w = neatm_world_create_empty(&d, &m);
    neatm_world_add_robot(w, 0.5, 0.5, 0.0);
    neatm_world_add_robot(w, 0.502 + 0.032 * cos(0.3), 0.5 + 0.032 * sin(0.3), 0.0);
    ck_assert_double_eq(read_sensor(w, 0, 0), 0.0);
    ck_assert_double_eq_tol(read_sensor(w, 0, 1), 1.0 - 0.03 / 0.1, 1e-12);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(a_robot_does_not_see_itself)
{
    /* A sensor facing along the rim (orientation pi/2) with a wide cone looks across its own
     * body: alone in the arena it reads nothing. */
    neatm_sim_def d = empty_def();
    neatm_morphology m = one_sensor(NEATM_SENSOR_ULTRASONIC, 1.0, 0.1);
    m.sensors[0].orientation = M_PI / 2;
    neatm_world *w = neatm_world_create_empty(&d, &m);
    neatm_world_add_robot(w, 0.5, 0.5, 0.0);
    ck_assert_double_eq(read_sensor(w, 0, 0), 0.0);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(svg_draws_every_object)
{
    neatm_sim_def d = neatm_default_sim_def();
    neatm_morphology m = neatm_khepera_morphology();
    neatm_status err = {0};
    char *text = NULL;
    size_t len = 0;
    neatm_world *w = neatm_world_create(&d, &m, 3, &err);
    FILE *f = open_memstream(&text, &len);
    ck_assert_int_eq(neatm_world_svg(w, f), 0);
    fclose(f);
    int robots = 0, blocks = 0, cones = 0;
    for (char *p = text; (p = strstr(p, "class=\"")) != NULL; p++) {
        robots += !strncmp(p, "class=\"robot\"", 13);
        blocks += !strncmp(p, "class=\"block\"", 13);
        cones += !strncmp(p, "class=\"cone\"", 12);
    }
    ck_assert_int_eq(robots, 20);
    ck_assert_int_eq(blocks, 15);
    ck_assert_int_eq(cones, 20 * 6);
    ck_assert_ptr_nonnull(strstr(text, "</svg>"));
    /* Cones first, cut at the walls, then blocks and robots over them. */
    char *clip = strstr(text, "<g clip-path=\"url(#arena)\">"), *end = strstr(text, "</g>");
    ck_assert_ptr_nonnull(clip);
    ck_assert_ptr_nonnull(end);
    ck_assert(clip < strstr(text, "class=\"cone\""));
    ck_assert(end < strstr(text, "class=\"block\""));
    ck_assert_ptr_null(strstr(end, "class=\"cone\""));
    /* A legend of every colour: zone, the block types present, gathered, robot, holding, the
     * two sensor types; no title unless asked. */
    int swatches = 0;
    for (char *p = text; (p = strstr(p, "class=\"swatch\"")) != NULL; p++)
        swatches++;
    int types = 0;
    for (int t = 0; t < NEATM_BLOCK_TYPES; t++)
        types += d.blocks[t] > 0;
    ck_assert_int_eq(swatches, 1 + types + 3 + 2);
    ck_assert_ptr_nonnull(strstr(text, ">3 IR cones a robot: FOV "));
    ck_assert_ptr_nonnull(strstr(text, ">3 ultrasonic cones a robot: FOV "));
    ck_assert_ptr_nonnull(strstr(text, ">gathering zone<"));
    ck_assert_ptr_nonnull(strstr(text, ">step 0 of "));
    ck_assert_ptr_null(strstr(text, "class=\"title\""));
    free(text);
    text = NULL;
    f = open_memstream(&text, &len);
    ck_assert_int_eq(neatm_world_svg_titled(w, "runs/<odd> & co", f), 0);
    fclose(f);
    ck_assert_ptr_nonnull(strstr(text, "font-weight=\"bold\">runs/&lt;odd&gt; &amp; co</text>"));
    free(text);
    neatm_world_destroy(w);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("sim");
    TCase *tc = tcase_create("sim");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, one_robot_moves_a_small_block_but_not_a_medium_one);
    tcase_add_test(tc, two_on_one_side_move_a_medium_block_three_a_large_one);
    tcase_add_test(tc, a_robot_cannot_attach_on_a_second_side);
    tcase_add_test(tc, nothing_passes_through_blocks_walls_or_robots);
    tcase_add_test(tc, a_gathered_block_counts_once_and_is_not_attached_again);
    tcase_add_test(tc, a_sensor_sees_inside_its_cone_only);
    tcase_add_test(tc, walls_are_seen_and_the_ground_sensor_reads_the_zone);
    tcase_add_test(tc, fitness_is_equation_2);
    tcase_add_test(tc, the_second_output_moves_sideways_and_the_robot_faces_its_motion);
    tcase_add_test(tc, a_robot_gives_up_waiting_after_wait_for_help);
    tcase_add_test(tc, random_layouts_are_valid_and_reproducible);
    tcase_add_test(tc, same_trajectory_with_the_hash_on_or_off);
    tcase_add_test(tc, a_swarm_is_the_same_with_the_hash_on_or_off);
    tcase_add_test(tc, no_more_robots_attach_than_a_block_needs);
    tcase_add_test(tc, each_sensor_type_has_its_own_range_and_fov);
    tcase_add_test(tc, a_robot_does_not_see_itself);
    tcase_add_test(tc, svg_draws_every_object);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
