/* The authors' model as keys (docs/model.md 2.1, 3.5, 3.8, 4.1, 8.4): sensing at the step's
 * start with a shuffled move order, one layout a run, the Gamma IR curve, gripping only a
 * block ahead, and the 6-input fixed body. Scenario tests in exact numbers, robots placed by
 * hand. */
#include "genome_internal.h"
#include "helpers.h"
#include "task_gathering.h"

#include <math.h>
#include <string.h>

static neatm_sim_def empty_def(neatm_sensing sensing)
{
    neatm_sim_def d = neatm_default_sim_def();
    d.robots = 0;
    d.blocks[0] = d.blocks[1] = d.blocks[2] = 0;
    d.sensing = sensing;
    return d;
}

/* One ultrasonic sensor straight ahead, wide and long enough to see the other robot. */
static neatm_morphology eye(void)
{
    neatm_morphology m;
    memset(&m, 0, sizeof m);
    m.n_sensors = 1;
    m.sensors[0].type = NEATM_SENSOR_ULTRASONIC;
    m.fov[NEATM_SENSOR_ULTRASONIC] = 0.5;
    m.range[NEATM_SENSOR_ULTRASONIC] = 0.5;
    m.fov[NEATM_SENSOR_IR] = 0.5;
    m.range[NEATM_SENSOR_IR] = 0.5;
    return m;
}

/* Full speed ahead, recording what each robot's sensor read, call by call. */
typedef struct recorder {
    int calls;
    int robot[16];
    double reading[16];
} recorder;

static void record_and_go(void *ctx, int robot, const double *sensors, int n, double *out)
{
    recorder *r = ctx;
    (void)n;
    if (r && r->calls < 16) {
        r->robot[r->calls] = robot;
        r->reading[r->calls] = sensors[0];
        r->calls++;
    }
    out[0] = out[1] = 1.0;
}

/* Two robots face each other along y = 0.5 and drive at each other at d_max. */
static neatm_world *facing_pair(neatm_sensing sensing)
{
    neatm_sim_def d = empty_def(sensing);
    neatm_morphology m = eye();
    neatm_world *w = neatm_world_create_empty(&d, &m);
    ck_assert_int_eq(neatm_world_add_robot(w, 0.4, 0.5, 0.0), 0);
    ck_assert_int_eq(neatm_world_add_robot(w, 0.6, 0.5, M_PI), 1);
    return w;
}

START_TEST(snapshot_robots_see_only_step_start_positions)
{
    /* The gap between the rims is 0.2 - 0.004 = 0.196 at the start, 0.0026 less after each
     * step: both readings of a step are 1 - gap / 0.5 of the gap when the step began. */
    neatm_world *w = facing_pair(NEATM_SENSING_SNAPSHOT);
    recorder r = {0};
    const double d = neatm_world_def(w)->max_step;
    for (int step = 0; step < 3; step++)
        neatm_world_step(w, record_and_go, &r);
    ck_assert_int_eq(r.calls, 6);
    for (int step = 0; step < 3; step++) {
        double gap = 0.196 - 2.0 * d * step;
        for (int k = 0; k < 2; k++) {
            ck_assert_int_eq(r.robot[2 * step + k], k); /* decided in index order */
            ck_assert_double_eq_tol(r.reading[2 * step + k], 1.0 - gap / 0.5, 1e-12);
        }
    }
    ck_assert_double_eq_tol(neatm_world_robot(w, 0).x, 0.4 + 3 * d, 1e-15);
    ck_assert_double_eq_tol(neatm_world_robot(w, 1).x, 0.6 - 3 * d, 1e-15);
    neatm_world_destroy(w);
}
END_TEST

START_TEST(sequential_robots_see_the_moves_before_them)
{
    /* The earlier rule: robot 1 senses after robot 0 has moved, d_max nearer. */
    neatm_world *w = facing_pair(NEATM_SENSING_SEQUENTIAL);
    recorder r = {0};
    const double d = neatm_world_def(w)->max_step;
    neatm_world_step(w, record_and_go, &r);
    neatm_world_step(w, record_and_go, &r);
    ck_assert_double_eq_tol(r.reading[0], 1.0 - 0.196 / 0.5, 1e-12);
    ck_assert_double_eq_tol(r.reading[1], 1.0 - (0.196 - d) / 0.5, 1e-12);
    ck_assert_double_eq_tol(r.reading[2], 1.0 - (0.196 - 2 * d) / 0.5, 1e-12);
    ck_assert_double_eq_tol(r.reading[3], 1.0 - (0.196 - 3 * d) / 0.5, 1e-12);
    neatm_world_destroy(w);
}
END_TEST

/* Two robots reach a small block (one robot moves it) from west and east in the same step:
 * the one moved first grips it, the other finds it full. Returns the winner. */
static int race(uint64_t order_seed)
{
    neatm_sim_def d = empty_def(NEATM_SENSING_SNAPSHOT);
    neatm_morphology m = eye();
    neatm_world *w = neatm_world_create_empty(&d, &m);
    double h = 0.005, r = 0.002, gap = 0.0025; /* d_max 0.0013 brings it to 0.0012 < 0.002 */
    ck_assert_int_eq(neatm_world_add_block(w, NEATM_BLOCK_SMALL, 0.5, 0.5), 0);
    ck_assert_int_eq(neatm_world_add_robot(w, 0.5 - h - r - gap, 0.5, 0.0), 0);
    ck_assert_int_eq(neatm_world_add_robot(w, 0.5 + h + r + gap, 0.5, M_PI), 1);
    neatm_world_seed_order(w, order_seed);
    neatm_world_step(w, record_and_go, NULL);
    int a = neatm_world_robot(w, 0).block, b = neatm_world_robot(w, 1).block;
    ck_assert_int_eq(neatm_world_block(w, 0).attached, 1);
    ck_assert((a == 0) != (b == 0));
    neatm_world_destroy(w);
    return a == 0 ? 0 : 1;
}

START_TEST(the_move_order_is_drawn_from_the_order_seed)
{
    int wins[2] = {0, 0};
    for (uint64_t seed = 0; seed < 32; seed++) {
        int winner = race(seed);
        ck_assert_int_eq(race(seed), winner); /* the same seed, the same order */
        wins[winner]++;
    }
    /* Other seeds, other orders: each robot moves first in some of them. */
    ck_assert_int_gt(wins[0], 4);
    ck_assert_int_gt(wins[1], 4);
}
END_TEST

START_TEST(the_order_is_the_same_at_any_thread_count)
{
    /* A NEAT-M population under snapshot sensing: every genome's fitness is the same whether
     * evaluated on 1, 2 or 3 threads (each lifetime's world draws its own order). */
    neatm_spec spec = tiny_gathering_spec(6, 2, 200);
    neatm_gathering_edit(&spec)->sim.max_step = 0.013;
    double first[6] = {0};
    for (int threads = 1; threads <= 3; threads++) {
        neatm_neat_def def = neatm_experiment_def(&spec, NEATM_METHOD_NEATM);
        def.threads = threads;
        neatm_population *pop = neatm_population_create(&def, 5);
        neatm_population_evaluate(pop, spec.task->evaluate, neatm_gathering_edit(&spec));
        for (int i = 0; i < 6; i++) {
            double f = neatm_population_genome(pop, i)->fitness;
            if (threads == 1)
                first[i] = f;
            else
                ck_assert(f == first[i]);
        }
        neatm_population_destroy(pop);
    }
}
END_TEST

START_TEST(per_run_layouts_are_one_layout_with_many_orders)
{
    neatm_spec spec = neatm_gathering_spec();
    neatm_gathering_params *p = neatm_gathering_edit(&spec);
    p->layouts = NEATM_LAYOUTS_PER_RUN;
    gathering_seeds a = gathering_lifetime_seeds(p, 42, 0, 0);
    gathering_seeds b = gathering_lifetime_seeds(p, 42, 7, 3);
    ck_assert_uint_eq(a.layout, b.layout);
    ck_assert_uint_ne(a.order, b.order);
    ck_assert_uint_ne(a.layout, gathering_lifetime_seeds(p, 43, 0, 0).layout); /* runs differ */
    p->layouts = NEATM_LAYOUTS_PER_GENERATION;
    gathering_seeds c = gathering_lifetime_seeds(p, 42, 0, 0);
    gathering_seeds e = gathering_lifetime_seeds(p, 42, 0, 1);
    gathering_seeds g = gathering_lifetime_seeds(p, 42, 1, 0);
    ck_assert_uint_ne(c.layout, e.layout);
    ck_assert_uint_ne(c.layout, g.layout);
    ck_assert_uint_eq(c.order, a.order); /* the orders do not depend on the layouts */
    /* Replay asks the same question through the public API. */
    uint64_t layout, order;
    ck_assert_int_eq(neatm_replay_seeds(&spec, 42, 1, 0, &layout, &order), 0);
    ck_assert_uint_eq(layout, g.layout);
    ck_assert_uint_eq(order, g.order);
    ck_assert_int_eq(neatm_replay_seeds(NULL, 42, 1, 0, &layout, &order), -1);
}
END_TEST

START_TEST(a_per_run_lifetime_differs_from_its_twin_only_by_its_order)
{
    /* The same genome on the run's one layout: the worlds start alike in every lifetime; with
     * snapshot sensing their move orders, and so (here) their ends, differ. */
    neatm_spec spec = tiny_gathering_spec(4, 2, 400);
    neatm_gathering_params *p = neatm_gathering_edit(&spec);
    p->layouts = NEATM_LAYOUTS_PER_RUN;
    p->sim.max_step = 0.013;
    neatm_neat_def def = neatm_experiment_def(&spec, NEATM_METHOD_NEAT);
    neatm_population *pop = neatm_population_create(&def, 3);
    const neatm_genome *genome = neatm_population_genome(pop, 0);
    neatm_network *net = neatm_network_compile(genome, def.slope);
    uint64_t start_hash = 0, end_hash[3] = {0};
    for (int k = 0; k < 3; k++) {
        gathering_seeds s = gathering_lifetime_seeds(p, 9, k, k);
        neatm_morphology body = neatm_genome_morphology(genome);
        neatm_world *w = neatm_world_create(&p->sim, &body, s.layout, NULL);
        ck_assert_ptr_nonnull(w);
        if (k == 0)
            start_hash = neatm_world_hash(w);
        ck_assert_uint_eq(neatm_world_hash(w), start_hash);
        neatm_world_destroy(w);
        neatm_world *end = NULL;
        gathering_lifetime(&p->sim, genome, net, s, &end, NULL);
        end_hash[k] = neatm_world_hash(end);
        neatm_world_destroy(end);
    }
    ck_assert(end_hash[0] != end_hash[1] || end_hash[1] != end_hash[2]);
    neatm_network_destroy(net);
    neatm_population_destroy(pop);
}
END_TEST

/* What one IR sensor straight ahead reads of a wall at distance d from its apex. */
static double ir_reading(neatm_ir_response response, double range, double d)
{
    neatm_sim_def def = empty_def(NEATM_SENSING_SNAPSHOT);
    def.ir_response = response;
    neatm_morphology m = eye();
    m.sensors[0].type = NEATM_SENSOR_IR;
    m.fov[NEATM_SENSOR_IR] = 0.2;
    m.range[NEATM_SENSOR_IR] = range;
    neatm_world *w = neatm_world_create_empty(&def, &m);
    ck_assert_int_eq(neatm_world_add_robot(w, 1.0 - 0.002 - d, 0.5, 0.0), 0); /* facing east */
    double v[2];
    neatm_world_sense(w, 0, v);
    neatm_world_destroy(w);
    return v[0];
}

START_TEST(the_gamma_ir_curve_is_the_authors)
{
    /* min(1, 6.64 x^1.5 e^(-x/2) / (Gamma(2.5) 2^2.5)), x = 200 d / range: at 5% of the range
     * x = 10, at 10% x = 20, at 0.5% x = 1; at 1.5% x = 3, the density's peak, capped at 1. */
    const double norm = tgamma(2.5) * pow(2.0, 2.5);
    double want5 = 6.64 * pow(10.0, 1.5) * exp(-5.0) / norm;
    double want10 = 6.64 * pow(20.0, 1.5) * exp(-10.0) / norm;
    double want_half = 6.64 * exp(-0.5) / norm;
    ck_assert_double_eq_tol(ir_reading(NEATM_IR_GAMMA, 0.1, 0.005), want5, 1e-9);
    ck_assert_double_eq_tol(want5, 0.188, 0.001);
    ck_assert_double_eq_tol(ir_reading(NEATM_IR_GAMMA, 0.1, 0.01), want10, 1e-9);
    ck_assert_double_eq_tol(ir_reading(NEATM_IR_GAMMA, 0.1, 0.0005), want_half, 1e-9);
    ck_assert_double_eq(ir_reading(NEATM_IR_GAMMA, 0.1, 0.0015), 1.0);
    /* The paper's curve at the same distances: 1 within 5% of the range, then (0.05 r / d)^2. */
    ck_assert_double_eq_tol(ir_reading(NEATM_IR_INVERSE_SQUARE, 0.1, 0.005), 1.0, 1e-9);
    ck_assert_double_eq_tol(ir_reading(NEATM_IR_INVERSE_SQUARE, 0.1, 0.01), 0.25, 1e-9);
    ck_assert_double_eq(ir_reading(NEATM_IR_GAMMA, 0.1, 0.2), 0.0); /* beyond the range */
}
END_TEST

static void stand(void *ctx, int robot, const double *sensors, int n, double *out)
{
    (void)ctx;
    (void)robot;
    (void)sensors;
    (void)n;
    out[0] = out[1] = 0.5;
}

/* Does a robot at (x, 0.5) with this heading grip the small block at (0.5, 0.5) after one
 * step standing still? */
static int grips(neatm_grip grip, double x, double heading)
{
    neatm_sim_def d = empty_def(NEATM_SENSING_SNAPSHOT);
    d.grip = grip;
    neatm_morphology m = eye();
    neatm_world *w = neatm_world_create_empty(&d, &m);
    ck_assert_int_eq(neatm_world_add_block(w, NEATM_BLOCK_SMALL, 0.5, 0.5), 0);
    ck_assert_int_eq(neatm_world_add_robot(w, x, 0.5, heading), 0);
    neatm_world_step(w, stand, NULL);
    int gripped = neatm_world_robot(w, 0).block == 0;
    neatm_world_destroy(w);
    return gripped;
}

START_TEST(gripping_ahead_needs_the_block_in_front)
{
    /* West of the block, rim 0.001 from it (grip_distance 0.002). */
    double x = 0.5 - 0.005 - 0.002 - 0.001;
    ck_assert(grips(NEATM_GRIP_ANY, x, 0.0));
    ck_assert(grips(NEATM_GRIP_ANY, x, M_PI));     /* any side of the robot will do */
    ck_assert(grips(NEATM_GRIP_AHEAD, x, 0.0));    /* facing it */
    ck_assert(!grips(NEATM_GRIP_AHEAD, x, M_PI));  /* its back to the block */
    ck_assert(!grips(NEATM_GRIP_AHEAD, x, M_PI / 2)); /* the block beside it */
    /* Turned left by 80 degrees the box's far right corner, at (0.4952, 0.5035), is still in
     * the square's west edge x >= 0.495; by 85 degrees it is at x = 0.4948, outside. */
    ck_assert(grips(NEATM_GRIP_AHEAD, x, 80 * M_PI / 180));
    ck_assert(!grips(NEATM_GRIP_AHEAD, x, 85 * M_PI / 180));
}
END_TEST

START_TEST(the_fixed_body_has_six_inputs_and_the_codes_ranges)
{
    neatm_spec spec = neatm_gathering_spec();
    const neatm_gathering_params *p = neatm_gathering_of(&spec);
    neatm_morphology m = neatm_fixed_morphology(&p->fixed_body);
    ck_assert_int_eq(neatm_morphology_inputs(&m), 6);
    ck_assert(m.range[NEATM_SENSOR_IR] == 0.005 && m.range[NEATM_SENSOR_ULTRASONIC] == 0.1);
    neatm_fixed_body seven = p->fixed_body;
    seven.ir_at_180 = 1;
    neatm_morphology m7 = neatm_fixed_morphology(&seven);
    ck_assert_int_eq(neatm_morphology_inputs(&m7), 7);
    ck_assert(m7.sensors[5].type == NEATM_SENSOR_IR && m7.sensors[5].bearing == M_PI);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("original");
    TCase *tc = tcase_create("original");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, snapshot_robots_see_only_step_start_positions);
    tcase_add_test(tc, sequential_robots_see_the_moves_before_them);
    tcase_add_test(tc, the_move_order_is_drawn_from_the_order_seed);
    tcase_add_test(tc, the_order_is_the_same_at_any_thread_count);
    tcase_add_test(tc, per_run_layouts_are_one_layout_with_many_orders);
    tcase_add_test(tc, a_per_run_lifetime_differs_from_its_twin_only_by_its_order);
    tcase_add_test(tc, the_gamma_ir_curve_is_the_authors);
    tcase_add_test(tc, gripping_ahead_needs_the_block_in_front);
    tcase_add_test(tc, the_fixed_body_has_six_inputs_and_the_codes_ranges);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
