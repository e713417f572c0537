/* Double pole balancing (lib/task_pole.c): the physics against hand-computed values and a
 * reference implementation, the tasks' fitness, and a short evolution that solves it. */
#include "genome_internal.h"
#include "helpers.h"
#include "task_pole.h"
#include "tasks.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void zero_state(double *s)
{
    memset(s, 0, POLE_STATE * sizeof *s);
}

START_TEST(upright_and_still_without_force_stays_so)
{
    double s[POLE_STATE], ds[POLE_STATE];
    zero_state(s);
    pole_derivatives(s, 0.0, ds);
    for (int i = 0; i < POLE_STATE; i++)
        ck_assert(ds[i] == 0.0);
    for (int k = 0; k < 10000; k++)
        pole_rk4(s, 0.0);
    for (int i = 0; i < POLE_STATE; i++)
        ck_assert(s[i] == 0.0);
    ck_assert(!pole_failed(s));
}
END_TEST

/* Upright and still, every cosine is 1 and every sine 0, so each pole's effective mass is a
 * quarter of its mass and the hinges' friction is 0: x'' = F / (1 + 0.1/4 + 0.01/4), and each
 * pole's theta'' = -0.75 x'' / half-length. With F = 10 N, by hand: x'' = 10 / 1.0275. */
START_TEST(a_push_from_upright_gives_the_hand_computed_accelerations)
{
    double s[POLE_STATE], ds[POLE_STATE];
    zero_state(s);
    pole_derivatives(s, 10.0, ds);
    ck_assert_double_eq_tol(ds[POLE_X_DOT], 9.73236009732360097, 1e-12);
    ck_assert_double_eq_tol(ds[POLE_THETA1_DOT], -14.5985401459854015, 1e-12);
    ck_assert_double_eq_tol(ds[POLE_THETA2_DOT], -145.985401459854015, 1e-11);
    ck_assert(ds[POLE_X] == 0.0 && ds[POLE_THETA1] == 0.0 && ds[POLE_THETA2] == 0.0);
}
END_TEST

/* The start state (long pole at 0.07 rad), no force. By hand: g sin = -9.8 sin 0.07 =
 * -0.685440; the long pole's force 0.75 * 0.1 * cos 0.07 * that = -0.051282, its mass
 * 0.1 (1 - 0.75 cos^2 0.07) = 0.025367; x'' = -0.051282 / (1 + 0.025367 + 0.0025) = -0.04989;
 * theta1'' = -1.5 (x'' cos 0.07 - 0.685440) = 1.10281; theta2'' = -15 x'' = 0.74838 (the cart
 * rolls back and tips the short pole the other way). */
START_TEST(the_start_state_falls_as_computed_by_hand)
{
    double s[POLE_STATE], ds[POLE_STATE];
    pole_start_state(s);
    ck_assert(s[POLE_THETA1] == 0.07);
    pole_derivatives(s, 0.0, ds);
    ck_assert_double_eq_tol(ds[POLE_X_DOT], -0.04989, 1e-5);
    ck_assert_double_eq_tol(ds[POLE_THETA1_DOT], 1.10281, 1e-5);
    ck_assert_double_eq_tol(ds[POLE_THETA2_DOT], 0.74838, 1e-5);
    /* The same from NEAT's CartPole::step, transliterated (tests/pole_reference.py). */
    ck_assert_double_eq_tol(ds[POLE_X_DOT], -0.04989176577694153, 1e-15);
    ck_assert_double_eq_tol(ds[POLE_THETA1_DOT], 1.1028142271445174, 1e-14);
    ck_assert_double_eq_tol(ds[POLE_THETA2_DOT], 0.74837648665412282, 1e-14);
}
END_TEST

/* One step of 0.01 s against NEAT's CartPole::rk4 (its own arrangement of the four stages),
 * transliterated (tests/pole_reference.py) and run once: from the start state without force,
 * and from a state with every variable moving under a push of 5 N (NEAT's action 0.75). */
START_TEST(one_runge_kutta_step_matches_neats_code)
{
    static const double start_want[POLE_STATE] = {
        -2.4949280932231116e-06, -0.00049905399293443905, 0.070055147944568977,
        0.011031037274709126, 3.7462276830819452e-05, 0.0075018945877069121};
    static const double mixed_want[POLE_STATE] = {
        0.2982417720319322, -0.15165135922498765, 0.053675491258261418,
        0.33519914042697774, -0.08931609384254488, 0.63944272991762241};
    double s[POLE_STATE];
    pole_start_state(s);
    pole_rk4(s, 0.0);
    for (int i = 0; i < POLE_STATE; i++)
        ck_assert_double_eq_tol(s[i], start_want[i], 1e-15);
    double mixed[POLE_STATE] = {0.3, -0.2, 0.05, 0.4, -0.1, 1.5};
    pole_rk4(mixed, 5.0);
    for (int i = 0; i < POLE_STATE; i++)
        ck_assert_double_eq_tol(mixed[i], mixed_want[i], 1e-14);
}
END_TEST

START_TEST(failure_is_the_track_or_36_degrees)
{
    double s[POLE_STATE];
    zero_state(s);
    s[POLE_X] = 2.399;
    s[POLE_THETA1] = 35.9 * M_PI / 180;
    s[POLE_THETA2] = -35.9 * M_PI / 180;
    ck_assert(!pole_failed(s));
    s[POLE_X] = -2.401;
    ck_assert(pole_failed(s));
    s[POLE_X] = 0.0;
    s[POLE_THETA1] = 36.1 * M_PI / 180;
    ck_assert(pole_failed(s));
    s[POLE_THETA1] = 0.0;
    s[POLE_THETA2] = -36.1 * M_PI / 180;
    ck_assert(pole_failed(s));
}
END_TEST

/* Gruau et al.'s 625 starts: 5 values of each of x, x', theta1, theta1', the short pole still
 * and upright. The first is at 5% of every range, the last at 95%, the middle one all 0. */
START_TEST(the_generalisation_starts_are_the_grid)
{
    double s[POLE_STATE];
    pole_generalisation_state(0, s);
    ck_assert_double_eq_tol(s[POLE_X], -1.944, 1e-12);
    ck_assert_double_eq_tol(s[POLE_X_DOT], -1.215, 1e-12);
    ck_assert_double_eq_tol(s[POLE_THETA1], -0.056548368, 1e-12);
    ck_assert_double_eq_tol(s[POLE_THETA1_DOT], -0.135087768, 1e-12);
    pole_generalisation_state(624, s);
    ck_assert_double_eq_tol(s[POLE_X], 1.944, 1e-12);
    ck_assert_double_eq_tol(s[POLE_THETA1_DOT], 0.135087768, 1e-12);
    pole_generalisation_state(312, s); /* 2*125 + 2*25 + 2*5 + 2 */
    for (int i = 0; i < POLE_STATE; i++)
        ck_assert_double_eq_tol(s[i], 0.0, 1e-15);
    /* All distinct: a start differs from the one before in its last-varying variable. */
    double prev[POLE_STATE];
    pole_generalisation_state(0, prev);
    for (int k = 1; k < 625; k++) {
        pole_generalisation_state(k, s);
        ck_assert(memcmp(s, prev, sizeof s) != 0);
        ck_assert(s[POLE_THETA2] == 0.0 && s[POLE_THETA2_DOT] == 0.0);
        memcpy(prev, s, sizeof s);
    }
}
END_TEST

/* A network of inputs and one output, no links: it outputs 0.5, a force of 0. */
static neatm_network *idle_network(int inputs, int recurrent)
{
    neatm_genome *g = bare_genome(inputs, 1);
    neatm_network *net = recurrent ? neatm_network_compile_recurrent(g, 4.9)
                                   : neatm_network_compile(g, 4.9);
    neatm_genome_destroy(g);
    return net;
}

START_TEST(an_idle_network_lets_the_poles_fall)
{
    /* Without force the long pole falls from 4 degrees past 36 in well under 100 actions (2
     * s): the same count as the physics alone gives. */
    neatm_network *net = idle_network(6, 0);
    double s[POLE_STATE], alone[POLE_STATE];
    pole_start_state(s);
    int steps = pole_balance(net, 1, s, 100000, NULL);
    pole_start_state(alone);
    int expect = 0;
    for (;; expect++) {
        pole_rk4(alone, 0.0);
        pole_rk4(alone, 0.0);
        if (pole_failed(alone))
            break;
    }
    ck_assert_int_eq(steps, expect);
    ck_assert_int_gt(steps, 10);
    ck_assert_int_lt(steps, 100);
    /* A network of the wrong shape balances nothing. */
    pole_start_state(s);
    ck_assert_int_eq(pole_balance(net, 0, s, 1000, NULL), 0);
    neatm_network_destroy(net);
}
END_TEST

START_TEST(the_markov_fitness_is_the_steps_balanced)
{
    const neatm_task *task = task_pole_markov();
    ck_assert_str_eq(task->name, "pole_markov");
    ck_assert_int_eq(task->n_inputs, 6);
    ck_assert_int_eq(task->n_outputs, 1);
    neatm_network *net = idle_network(6, 0);
    double s[POLE_STATE];
    pole_start_state(s);
    int steps = pole_balance(net, 1, s, 100000, NULL);
    neatm_trial trial;
    memset(&trial, 0, sizeof trial);
    neatm_eval e = task->evaluate(NULL, net, NULL, &trial);
    ck_assert(e.fitness == steps);
    ck_assert(e.score == steps);
    ck_assert(!e.solved);
    neatm_network_destroy(net);
}
END_TEST

/* Under 100 steps the damping term is 0: the fitness is 0.1 t / 1000. Past 100, the jiggle
 * of the last 100 steps counts: a pole held up longer by pushing earns it. */
START_TEST(the_damping_fitness_is_gruaus)
{
    const neatm_task *task = task_pole_nonmarkov();
    ck_assert_str_eq(task->name, "pole_nonmarkov");
    ck_assert_int_eq(task->n_inputs, 3);
    neatm_network *net = idle_network(3, 1);
    double s[POLE_STATE], jiggle;
    pole_start_state(s);
    int steps = pole_balance(net, 0, s, 1000, &jiggle);
    ck_assert_int_lt(steps, 100);
    neatm_trial trial;
    memset(&trial, 0, sizeof trial);
    neatm_eval e = task->evaluate(NULL, net, NULL, &trial);
    ck_assert_double_eq_tol(e.fitness, 0.1 * steps / 1000.0, 1e-15);
    ck_assert(e.score == steps && !e.solved);
    /* A jiggle by hand: the sum of |x| + |x'| + |theta1| + |theta1'| over the steps. */
    pole_start_state(s);
    double sum = 0.0;
    for (int k = 0; k < steps; k++) {
        pole_rk4(s, 0.0);
        pole_rk4(s, 0.0);
        sum += fabs(s[POLE_X]) + fabs(s[POLE_X_DOT]) + fabs(s[POLE_THETA1]) +
               fabs(s[POLE_THETA1_DOT]);
    }
    ck_assert_double_eq_tol(jiggle, sum, 1e-12);
    neatm_network_destroy(net);
}
END_TEST

/* f = 0.1 f1 + 0.9 f2: f1 = t / 1000, f2 = 0.75 / jiggle past 100 steps, else 0. By hand. */
START_TEST(past_100_steps_the_damping_term_counts)
{
    ck_assert_double_eq_tol(pole_damping_fitness(50, 3.0), 0.005, 1e-15);
    ck_assert_double_eq_tol(pole_damping_fitness(100, 3.0), 0.01, 1e-15);
    ck_assert_double_eq_tol(pole_damping_fitness(101, 7.5), 0.0101 + 0.09, 1e-15);
    ck_assert_double_eq_tol(pole_damping_fitness(1000, 7.5), 0.19, 1e-15);
    ck_assert_double_eq_tol(pole_damping_fitness(1000, 0.75), 1.0, 1e-15);
    /* A jiggle of 0 (no real run has one) gives a large but finite fitness. */
    ck_assert(isfinite(pole_damping_fitness(1000, 0.0)));
}
END_TEST

/* A solution evolved by an early version of this task (no hidden node; the output feeds
 * itself back, which is all the memory it has): it balances the 100,000 steps and 211 of the
 * 625 generalisation starts, jiggling the cart as it goes (a damping fitness of only 0.11). */
static neatm_genome *jiggling_solver(void)
{
    neatm_genome *g = bare_genome(3, 1);
    neatm_genome_add_conn(g, 0, 0, 4, 0x1.d49755960641cp-1, 1, 0);
    neatm_genome_add_conn(g, 1, 1, 4, -0x1.7bd2b1d5cde76p+1, 1, 0);
    neatm_genome_add_conn(g, 2, 2, 4, -0x1p+3, 1, 0);
    neatm_genome_add_conn(g, 3, 3, 4, 0x1.46d9c83c181ddp+2, 1, 0);
    neatm_genome_add_conn(g, 48, 4, 4, -0x1.209b67355b058p+0, 1, 0);
    return g;
}

START_TEST(the_nonmarkov_solution_test_is_the_long_run_and_generalisation)
{
    const neatm_task *task = task_pole_nonmarkov();
    ck_assert(task->solution_test != NULL);
    ck_assert(task_pole_markov()->solution_test == NULL);
    neatm_genome *g = jiggling_solver();
    neatm_network *net = neatm_network_compile_recurrent(g, 4.9);
    neatm_trial trial;
    memset(&trial, 0, sizeof trial);
    neatm_eval e = task->evaluate(NULL, net, g, &trial);
    ck_assert(e.score == 1000 && !e.solved); /* the evaluation never decides */
    ck_assert_double_eq_tol(e.fitness, 0.10999, 1e-5);
    /* Run after the evaluation: the test resets the network's memory itself. It returns the
     * starts held. */
    ck_assert_int_eq(task->solution_test(NULL, net, g), 211);
    double s[POLE_STATE];
    int passed = 0;
    for (int k = 0; k < 625; k++) {
        pole_generalisation_state(k, s);
        neatm_network_reset(net);
        passed += pole_balance(net, 0, s, 1000, NULL) == 1000;
    }
    ck_assert_int_eq(passed, 211);
    neatm_network_destroy(net);
    /* Without its loop it is no solution: the memory is what balances. */
    neatm_genome_remove_conn(g, 4);
    net = neatm_network_compile_recurrent(g, 4.9);
    ck_assert(!task->solution_test(NULL, net, g));
    neatm_network_destroy(net);
    neatm_network *idle = idle_network(3, 1);
    ck_assert(!task->solution_test(NULL, idle, NULL));
    neatm_network_destroy(idle);
    neatm_genome_destroy(g);
}
END_TEST

/* The whole harness on the Markov task: a small run is solved, stops at that generation and
 * records the evaluations it took, as XOR does. */
START_TEST(a_short_markov_run_is_solved_and_stops)
{
    char *dir = make_temp_dir();
    neatm_spec spec = neatm_default_spec();
    ck_assert_int_eq(neatm_spec_set_task(&spec, "pole_markov"), 0);
    spec.runs = 1;
    spec.generations = 200;
    spec.seed = 3;
    spec.threads = 2;
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    char *path = neatm_path_join(dir, "summary.json");
    char *summary = read_text(path);
    ck_assert_ptr_nonnull(summary);
    ck_assert_ptr_nonnull(strstr(summary, "\"task\": \"pole_markov\""));
    ck_assert_ptr_nonnull(strstr(summary, "\"solved_runs\": 1,"));
    long long evaluations;
    int generations;
    const char *rec = strstr(summary, "\"generations\": ");
    ck_assert_int_eq(sscanf(rec, "\"generations\": %d", &generations), 1);
    ck_assert_int_lt(generations, spec.generations);
    rec = strstr(summary, "\"evaluations\": ");
    ck_assert_int_eq(sscanf(rec, "\"evaluations\": %lld", &evaluations), 1);
    /* The first solver is counted within its generation: past the generations before it. */
    ck_assert_int_gt(evaluations, (long long)(generations - 1) * spec.neat.population);
    ck_assert_int_le(evaluations, (long long)generations * spec.neat.population);
    free(summary);
    free(path);
    remove_tree(dir);
    free(dir);
}
END_TEST

/* Run 17 of specs/pole_nonmarkov.spec (docs/results/pole/runs): in generation 7 the genome
 * NEAT's rule puts forward (neat.solution_candidate) passes the solution test, after 7,030
 * evaluations, holding 203 of the 625 starts. The run stops there and that genome is the
 * run's champion, marked solved, though the evaluations never mark one. */
START_TEST(a_nonmarkov_solution_is_the_runs_champion)
{
    char *dir = make_temp_dir();
    char *spec_path = neatm_path_join(SOURCE_ROOT, "specs/pole_nonmarkov.spec");
    neatm_spec spec;
    neatm_diag diag = {0};
    ck_assert_int_eq(neatm_spec_load(spec_path, NULL, 0, &spec, &diag), 0);
    spec.runs = 18;
    spec.threads = 2;
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    opt.only_method = "neat";
    opt.only_run = 17;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    char *record_path = neatm_path_join(dir, "neat/run-17/run.txt");
    char *record = read_text(record_path);
    ck_assert_ptr_nonnull(record);
    ck_assert_ptr_nonnull(strstr(record, "\nsolved 1\nevaluations 7030\nsolve_generation 7\n"));
    char *genome_path = neatm_path_join(dir, "neat/run-17/champion.genome");
    neatm_status err = {0};
    neatm_genome *champion = neatm_genome_load(genome_path, &err);
    ck_assert_msg(champion != NULL, "%s", status_text(&err));
    ck_assert_int_eq(champion->solved, 1);
    neatm_network *net = neatm_network_compile_recurrent(champion, spec.neat.slope);
    net->bias = spec.neat.bias_value; /* NEAT's 0.5 */
    ck_assert_int_eq(task_pole_nonmarkov()->solution_test(NULL, net, champion), 203);
    net->bias = 1.0; /* the same weights on our bias of 1: another network, no solution */
    ck_assert_int_eq(task_pole_nonmarkov()->solution_test(NULL, net, champion), 0);
    neatm_network_destroy(net);
    neatm_genome_destroy(champion);
    free(genome_path);
    free(record);
    free(record_path);
    free(spec_path);
    remove_tree(dir);
    free(dir);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("pole");
    TCase *tc = tcase_create("pole");
    tcase_add_test(tc, upright_and_still_without_force_stays_so);
    tcase_add_test(tc, a_push_from_upright_gives_the_hand_computed_accelerations);
    tcase_add_test(tc, the_start_state_falls_as_computed_by_hand);
    tcase_add_test(tc, one_runge_kutta_step_matches_neats_code);
    tcase_add_test(tc, failure_is_the_track_or_36_degrees);
    tcase_add_test(tc, the_generalisation_starts_are_the_grid);
    tcase_add_test(tc, an_idle_network_lets_the_poles_fall);
    tcase_add_test(tc, the_markov_fitness_is_the_steps_balanced);
    tcase_add_test(tc, the_damping_fitness_is_gruaus);
    tcase_add_test(tc, past_100_steps_the_damping_term_counts);
    tcase_add_test(tc, the_nonmarkov_solution_test_is_the_long_run_and_generalisation);
    tcase_add_test(tc, a_short_markov_run_is_solved_and_stops);
    tcase_add_test(tc, a_nonmarkov_solution_is_the_runs_champion);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
