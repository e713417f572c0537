/* The gathering task as NEAT and NEAT-M see it: bodies from genomes, shared layouts. */
#include "helpers.h"
#include "neat_internal.h"
#include "task_gathering.h"

#include <math.h>
#include <string.h>

static neatm_spec tiny_spec(void)
{
    return tiny_gathering_spec(12, 3, 300);
}

/* A genome with the Khepera body and no links: bias 0, ground 1, cone sensors 2..7 in the
 * body's order, outputs 8 and 9. */
static neatm_genome *khepera_genome(void)
{
    neatm_genome *g = bare_genome(7, 2);
    neatm_morphology k = neatm_khepera_morphology();
    g->body.n_sensors = 6;
    for (int s = 0; s < 6; s++) {
        g->sensor_genes[s].id = s;
        g->body.sensors[s].type = k.sensors[s].type;
        g->body.sensors[s].bearing = k.sensors[s].bearing;
        g->body.sensors[s].orientation = 0;
        g->sensor_genes[s].node = 2 + s;
    }
    memcpy(g->body.fov, k.fov, sizeof g->body.fov);
    memcpy(g->body.range, k.range, sizeof g->body.range);
    return g;
}

/* Nearly full speed on a slow right curve (the left wheel a little faster): the team sweeps
 * the arena and gathers a small block in a number of steps that depends on the layout. */
static neatm_genome *curving_genome(void)
{
    neatm_genome *g = khepera_genome();
    neatm_genome_add_conn(g, 0, 0, 8, 1.0, 1, 0);
    neatm_genome_add_conn(g, 1, 0, 9, 0.9, 1, 0);
    return g;
}

static neatm_eval evaluate_nothing(void *ctx, neatm_network *net, const neatm_genome *g,
                                   neatm_trial *trial)
{
    neatm_eval e = {0, 0, 0};
    (void)ctx;
    (void)net;
    (void)g;
    (void)trial;
    return e;
}

START_TEST(every_genome_meets_the_same_layouts_in_a_generation)
{
    /* One small block and time to gather it: the fitness (with its time bonus) tells
     * layouts apart. */
    neatm_spec spec = tiny_gathering_spec(12, 3, 1000);
    neatm_sim_def *sim = &neatm_gathering_edit(&spec)->sim;
    sim->blocks[0] = 1;
    sim->blocks[1] = 0;
    sim->max_step = 0.013; /* Table I's: a lifetime of 1000 steps sweeps the arena */
    neatm_neat_def def = neatm_experiment_def(&spec, NEATM_METHOD_NEAT);
    neatm_population *pop = neatm_population_create(&def, 77);
    neatm_population_evaluate(pop, evaluate_nothing, NULL);
    neatm_population_reproduce(pop); /* generation 1: the generation reaches the layouts */
    neatm_genome *g = curving_genome();
    neatm_network *net = neatm_network_compile(g, def.slope);
    /* Its three lifetimes of generation 1, one by one: three different layouts. */
    double life[3], sum = 0.0;
    for (int k = 0; k < 3; k++) {
        gathering_seeds seeds = gathering_lifetime_seeds(neatm_gathering_of(&spec), 77, 1, k);
        life[k] = gathering_lifetime(sim, g, net, seeds, NULL, NULL).normalized;
        sum += life[k];
    }
    ck_assert_double_gt(life[0], 0.5);
    ck_assert(life[0] != life[1] && life[1] != life[2] && life[0] != life[2]);
    /* The same genome at index 0 and 7 of the population gets the mean of exactly those:
     * the k-th lifetime of every genome shares one layout, and the lifetimes differ. */
    neatm_genome_copy(pop->genomes[0], g);
    neatm_genome_copy(pop->genomes[7], g);
    neatm_population_evaluate(pop, task_gathering()->evaluate, neatm_spec_params(&spec));
    ck_assert_double_eq(neatm_population_genome(pop, 0)->fitness, sum / 3);
    ck_assert_double_eq(neatm_population_genome(pop, 7)->fitness, sum / 3);
    /* ... and another generation has other layouts. */
    uint64_t a = gathering_layout_seed(77, 4, 0), b = gathering_layout_seed(77, 4, 1),
             c = gathering_layout_seed(77, 5, 0);
    ck_assert_uint_ne(a, b);
    ck_assert_uint_ne(a, c);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(the_ground_sensor_is_network_input_1)
{
    /* The simulator reports the cone sensors, then the ground; the network's input 1 (node
     * 1) is the ground and inputs 2..7 the cone sensors in body order. */
    neatm_genome *g = khepera_genome();
    neatm_genome_add_conn(g, 0, 1, 8, 1.0, 1, 0);  /* ground -> first output */
    neatm_genome_add_conn(g, 1, 2, 9, 1.0, 1, 0);  /* first cone sensor -> second output */
    neatm_genome_add_conn(g, 2, 7, 9, -2.0, 1, 0); /* last cone sensor -> second output */
    gathering_team team;
    team.net = neatm_network_compile(g, 4.9);
    const double sensors[7] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 1.0};
    double out[2];
    gathering_controller(&team, 0, sensors, 7, out);
    ck_assert_double_eq_tol(out[0], 0.992608458655718027, 1e-15);  /* 1/(1+e^-4.9) */
    ck_assert_double_eq_tol(out[1], 0.00454125624583087365, 1e-15); /* 4.9 (0.1 - 1.2) */
    neatm_network_destroy(team.net);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(methods_get_their_bodies)
{
    neatm_spec spec = tiny_spec();
    neatm_neat_def neat = neatm_experiment_def(&spec, NEATM_METHOD_NEAT);
    neatm_neat_def neatm = neatm_experiment_def(&spec, NEATM_METHOD_NEATM);
    ck_assert_int_eq(neat.morph.mode, NEATM_MORPH_FIXED);
    ck_assert_int_eq(neatm.morph.mode, NEATM_MORPH_EVOLVE);
    ck_assert_int_eq(neat.trials, 3);
    ck_assert_double_eq(neatm.initial_density, neatm_gathering_of(&spec)->neatm_initial_density);
    neatm_population *p1 = neatm_population_create(&neat, 1), *p2 = neatm_population_create(&neatm, 1);
    const neatm_genome *g1 = neatm_population_genome(p1, 0), *g2 = neatm_population_genome(p2, 0);
    ck_assert_int_eq(g1->body.n_sensors, 5); /* the authors' body (docs/model.md 3.8) */
    ck_assert_int_eq(g2->body.n_sensors, 2);
    /* Fully connected NEAT: 6 inputs (ground + 5) to 2 outputs, plus the fixed bias links. */
    ck_assert_int_eq(g1->n_conns, 6 * 2 + 2);
    /* Ultrasonic at 0, +90, -90 degrees, IR at +40, -40, with the code's ranges. */
    neatm_morphology body = neatm_genome_morphology(g1);
    static const int type[5] = {NEATM_SENSOR_ULTRASONIC, NEATM_SENSOR_ULTRASONIC,
                                NEATM_SENSOR_ULTRASONIC, NEATM_SENSOR_IR, NEATM_SENSOR_IR};
    static const double degrees[5] = {0, 90, -90, 40, -40};
    for (int s = 0; s < 5; s++) {
        ck_assert_int_eq(body.sensors[s].type, type[s]);
        ck_assert(body.sensors[s].bearing == degrees[s] * M_PI / 180.0);
        ck_assert(body.sensors[s].orientation == 0.0);
    }
    ck_assert(body.range[NEATM_SENSOR_IR] == 0.005 && body.fov[NEATM_SENSOR_IR] == 0.2);
    ck_assert(body.range[NEATM_SENSOR_ULTRASONIC] == 0.1 &&
              body.fov[NEATM_SENSOR_ULTRASONIC] == 1.22);
    /* fixed_body.ir_at_180 gives the 7-input body of the earlier reading. */
    neatm_gathering_edit(&spec)->fixed_body.ir_at_180 = 1;
    neatm_neat_def seven = neatm_experiment_def(&spec, NEATM_METHOD_NEAT);
    ck_assert_int_eq(seven.morph.fixed.n_sensors, 6);
    ck_assert(seven.morph.fixed.sensors[5].bearing == M_PI && seven.morph.fixed.sensors[5].type == NEATM_SENSOR_IR);
    neatm_population_destroy(p1);
    neatm_population_destroy(p2);
}
END_TEST

START_TEST(a_team_that_never_moves_scores_zero)
{
    /* Outputs pinned at 0.5 (all weights 0, no bias): no block can ever be gathered. */
    neatm_spec spec = tiny_spec();
    neatm_genome *g = khepera_genome();
    neatm_network *net = neatm_network_compile(g, 4.9);
    neatm_fitness f =
        gathering_lifetime(&neatm_gathering_edit(&spec)->sim, g, net, (gathering_seeds){3, 3},
                           NULL, NULL);
    ck_assert_double_eq(f.raw, 0.0);
    ck_assert_int_eq(f.steps, 300);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(a_network_that_does_not_fit_the_body_is_not_run)
{
    /* 40 inputs and 3 outputs, where the simulator has 2 sensor values (one sensor and the
     * ground) and 2 motors: run, the network would read and write past both. */
    neatm_genome *g = bare_genome(40, 3);
    for (int o = 0; o < 3; o++)
        neatm_genome_add_conn(g, o, 0, 41 + o, 1.0, 1, 0);
    gathering_team team;
    team.net = neatm_network_compile(g, 4.9);
    double sensors[2] = {0.3, 0.7}, out[3] = {0.5, 0.5, 0.25};
    gathering_controller(&team, 0, sensors, 2, out);
    ck_assert(out[0] == 0.5 && out[1] == 0.5 && out[2] == 0.25); /* the robot stays put */
    neatm_network_destroy(team.net);
    neatm_genome_destroy(g);
}
END_TEST

/* The cost of a body in generations.csv (docs/model.md 11): NEAT's Khepera body has five
 * cone sensors, so energy.per_sensor 1 drains 1 + 5 = 6 a step. */
static void energy_columns(double capacity, double *values)
{
    neatm_spec spec = tiny_gathering_spec(6, 2, 300);
    neatm_gathering_params *p = neatm_gathering_edit(&spec);
    p->sim.energy_capacity = capacity;
    p->sim.energy_per_sensor = 1.0;
    neatm_neat_def def = neatm_experiment_def(&spec, NEATM_METHOD_NEAT);
    neatm_population *pop = neatm_population_create(&def, 11);
    const neatm_task *task = spec.task;
    neatm_population_evaluate(pop, task->evaluate, p);
    ck_assert_int_eq(task->n_columns, 2);
    ck_assert_str_eq(task->columns[0].name, "mean_energy_left");
    ck_assert_str_eq(task->columns[1].name, "best_body_cost");
    task->generation_values(p, pop, values);
    neatm_population_destroy(pop);
}

START_TEST(the_energy_columns_report_battery_left_and_body_cost)
{
    double v[2];
    energy_columns(0, v); /* no battery: all of it left, and the body still has its cost */
    ck_assert_double_eq(v[0], 1.0);
    ck_assert_double_eq(v[1], 5.0);
    energy_columns(10000, v); /* 300 steps of 6 from 10000: no team gathers all 8 blocks */
    ck_assert_double_eq_tol(v[0], (10000 - 300 * 6.0) / 10000, 1e-12);
    energy_columns(1000, v); /* empty after ceil(1000 / 6) = 167 steps */
    ck_assert_double_eq(v[0], 0.0);
}
END_TEST

/* A recurrent controller of one input (the ground sensor) whose first output feeds back on
 * itself: what it says depends on the robot's past. */
static neatm_network *remembering_network(void)
{
    neatm_genome *g = bare_genome(1, 2);
    ck_assert_int_ge(neatm_genome_add_conn(g, 0, 1, 2, 3.0, 1, 0), 0);
    ck_assert_int_ge(neatm_genome_add_conn(g, 1, 2, 2, -2.0, 1, 0), 0); /* the loop */
    ck_assert_int_ge(neatm_genome_add_conn(g, 2, 1, 3, 1.0, 1, 0), 0);
    neatm_network *net = neatm_network_compile_recurrent(g, 4.9);
    neatm_genome_destroy(g);
    return net;
}

/* Found by helper-9: a team's robots shared their role's one recurrent state, so a robot's
 * answer depended on the robot activated before it. Each keeps its own past now, as if each
 * had its own network (docs/model.md 10 item 11). */
START_TEST(each_robot_of_a_recurrent_team_keeps_its_own_past)
{
    neatm_network *shared = remembering_network();
    neatm_network *own[2] = {remembering_network(), remembering_network()};
    gathering_roles t;
    gathering_roles_begin(&t, &shared, 1, 2);
    ck_assert_ptr_nonnull(t.states);
    for (int step = 0; step < 6; step++)
        for (int robot = 0; robot < 2; robot++) {
            double sensor = robot == 0 ? 1.0 : 0.0; /* one in the zone, one not */
            double got[2], want[2];
            gathering_roles_controller(&t, robot, &sensor, 1, got);
            ck_assert_int_eq(neatm_network_activate(own[robot], &sensor, 1, want, 2), 0);
            ck_assert_msg(got[0] == want[0] && got[1] == want[1],
                          "step %d robot %d: %g, its own network %g", step, robot, got[0],
                          want[0]);
        }
    gathering_roles_end(&t);
    /* A feed-forward team needs no states: the same pass as before. */
    neatm_genome *ff = bare_genome(1, 2);
    neatm_genome_add_conn(ff, 0, 1, 2, 1.0, 1, 0);
    neatm_network *net = neatm_network_compile(ff, 4.9);
    gathering_roles_begin(&t, &net, 1, 20);
    ck_assert_ptr_null(t.states);
    gathering_roles_end(&t);
    neatm_network_destroy(net);
    neatm_genome_destroy(ff);
    neatm_network_destroy(shared);
    neatm_network_destroy(own[0]);
    neatm_network_destroy(own[1]);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("gathering");
    TCase *tc = tcase_create("gathering");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, every_genome_meets_the_same_layouts_in_a_generation);
    tcase_add_test(tc, each_robot_of_a_recurrent_team_keeps_its_own_past);
    tcase_add_test(tc, the_ground_sensor_is_network_input_1);
    tcase_add_test(tc, methods_get_their_bodies);
    tcase_add_test(tc, a_team_that_never_moves_scores_zero);
    tcase_add_test(tc, a_network_that_does_not_fit_the_body_is_not_run);
    tcase_add_test(tc, the_energy_columns_report_battery_left_and_body_cost);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
