/* The entry points for foreign-function callers (lib/foreign.c): each must do exactly what
 * the library does inside, so that a Python caller gets the run's results. */
#include "genome_internal.h"
#include "helpers.h"

#include <stdlib.h>
#include <string.h>

/* A fitness that tells genomes and trials apart, returned and written through out. */
static neatm_eval toy_eval(const neatm_genome *g, const neatm_trial *trial)
{
    neatm_eval e;
    e.fitness = (double)g->n_conns + neatm_rng_uniform((neatm_rng *)&trial->rng);
    e.score = (double)trial->genome_index;
    e.solved = g->n_conns > 3;
    return e;
}

static neatm_eval toy_returning(void *ctx, neatm_network *net, const neatm_genome *g,
                                neatm_trial *trial)
{
    (void)ctx;
    (void)net;
    return toy_eval(g, trial);
}

static void toy_into(void *ctx, neatm_network *net, const neatm_genome *g, neatm_trial *trial,
                     neatm_eval *out)
{
    (void)net;
    ck_assert(out->fitness == 0.0 && out->score == 0.0 && out->solved == 0);
    *(int *)ctx += 1;
    *out = toy_eval(g, trial);
}

START_TEST(evaluate_into_gives_what_evaluate_gives)
{
    neatm_neat_def def = neatm_default_neat_def();
    def.n_inputs = 2;
    def.n_outputs = 1;
    def.population = 20;
    def.trials = 3;
    neatm_population *a = neatm_population_create(&def, 7);
    neatm_population *b = neatm_population_create(&def, 7);
    int calls = 0;
    for (int gen = 0; gen < 4; gen++) {
        neatm_population_evaluate(a, toy_returning, NULL);
        ck_assert_int_eq(neatm_population_evaluate_into(b, toy_into, &calls), 0);
        for (int i = 0; i < def.population; i++) {
            const neatm_genome *ga = neatm_population_genome(a, i);
            const neatm_genome *gb = neatm_population_genome(b, i);
            ck_assert(ga->fitness == gb->fitness);
            ck_assert(ga->score == gb->score);
            ck_assert_int_eq(ga->solved, gb->solved);
        }
        neatm_population_reproduce(a);
        neatm_population_reproduce(b);
    }
    ck_assert_int_eq(calls, 4 * def.population * def.trials);
    ck_assert_int_eq(neatm_population_evaluate_into(NULL, toy_into, &calls), -1);
    ck_assert_int_eq(neatm_population_evaluate_into(b, NULL, &calls), -1);
    ck_assert_int_eq(calls, 4 * def.population * def.trials);
    neatm_population_destroy(a);
    neatm_population_destroy(b);
}
END_TEST

/* A world laid out and ordered by neatm_replay_seeds and driven by neatm_gathering_controller
 * lives the lifetime neatm_replay re-evaluates. */
START_TEST(layout_seed_and_controller_give_the_replayed_lifetime)
{
    neatm_spec spec = tiny_gathering_spec(6, 2, 300);
    neatm_gathering_params *params = neatm_gathering_edit(&spec);
    params->sim.max_step = 0.013; /* something gets gathered */
    neatm_neat_def def = neatm_experiment_def(&spec, NEATM_METHOD_NEATM);
    neatm_population *pop = neatm_population_create(&def, 11);
    int moved = 0;
    for (int i = 0; i < neatm_population_size(pop); i++) {
        const neatm_genome *g = neatm_population_genome(pop, i);
        neatm_replay_result want;
        /* The replay's picture and neatm_replay_svg's are the first lifetime's end, the
         * second under the source's name. */
        char *drawn = NULL, *titled = NULL;
        size_t len = 0;
        FILE *f = open_memstream(&drawn, &len);
        ck_assert_int_eq(neatm_replay(&spec, g, 99, 3, &want, f, NULL), 0);
        fclose(f);
        f = open_memstream(&titled, &len);
        ck_assert_int_eq(neatm_replay_svg(&spec, g, 99, 3, "genome <7>", f, NULL), 0);
        fclose(f);
        ck_assert_ptr_nonnull(strstr(titled, ">genome &lt;7&gt;, generation 3, lifetime 1 of "));
        ck_assert_ptr_null(strstr(drawn, "genome"));
        const char *state = strstr(drawn, "<text class=\"state\"");
        ck_assert_ptr_nonnull(state);
        ck_assert_str_eq(state, strstr(titled, "<text class=\"state\""));
        char gathered[64];
        snprintf(gathered, sizeof gathered, ">step %d of ", want.epoch[0].steps);
        ck_assert_ptr_nonnull(strstr(state, gathered));
        free(drawn);
        free(titled);
        for (int epoch = 0; epoch < params->epochs; epoch++) {
            neatm_morphology body = neatm_genome_morphology(g);
            uint64_t layout, order;
            ck_assert_int_eq(neatm_replay_seeds(&spec, 99, 3, epoch, &layout, &order), 0);
            ck_assert_uint_eq(layout, neatm_replay_layout_seed(99, 3, epoch));
            neatm_world *w = neatm_world_create(&params->sim, &body, layout, NULL);
            ck_assert_ptr_nonnull(w);
            neatm_world_seed_order(w, order);
            neatm_network *net = neatm_network_compile(g, spec.neat.slope);
            neatm_world_run(w, neatm_gathering_controller, net);
            neatm_fitness got = neatm_world_fitness(w);
            ck_assert(got.raw == want.epoch[epoch].raw);
            ck_assert(got.task_performance == want.epoch[epoch].task_performance);
            ck_assert_int_eq(got.steps, want.epoch[epoch].steps);
            moved |= got.value_gathered > 0;
            neatm_network_destroy(net);
            neatm_world_destroy(w);
        }
    }
    ck_assert_msg(moved, "no team gathered anything: the comparison is empty");
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(the_controller_refuses_what_it_cannot_drive)
{
    double sensors[NEATM_MAX_SENSORS + 2] = {0};
    double out[2] = {0.5, 0.5};
    neatm_gathering_controller(NULL, 0, sensors, 7, out);
    ck_assert(out[0] == 0.5 && out[1] == 0.5);
    neatm_genome *g = bare_genome(7, 2); /* six cone sensors and the ground sensor */
    neatm_network *net = neatm_network_compile(g, 4.9);
    neatm_gathering_controller(net, 0, sensors, 0, out);
    neatm_gathering_controller(net, 0, sensors, NEATM_MAX_SENSORS + 2, out);
    neatm_gathering_controller(net, 0, NULL, 7, out);
    ck_assert(out[0] == 0.5 && out[1] == 0.5);
    neatm_gathering_controller(net, 0, sensors, 8, out); /* the network takes 7 */
    ck_assert(out[0] == 0.5 && out[1] == 0.5);
    neatm_genome_add_conn(g, 1, 1, 8, 3.0, 1, 0); /* ground sensor (input 1) -> output 8 */
    neatm_network_destroy(net);
    net = neatm_network_compile(g, 4.9);
    sensors[6] = 1.0; /* the ground sensor comes last from the simulator */
    neatm_gathering_controller(net, 0, sensors, 7, out);
    ck_assert(out[0] > 0.99 && out[1] == 0.5);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(run_seed_is_the_one_run_txt_records)
{
    neatm_spec spec = tiny_gathering_spec(4, 1, 20);
    spec.runs = 2;
    spec.generations = 1;
    spec.threads = 1;
    char *dir = make_temp_dir();
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    for (int m = 0; m < spec.n_methods; m++) {
        for (int r = 0; r < spec.runs; r++) {
            char path[4200];
            snprintf(path, sizeof path, "%s/%s/run-%02d/run.txt", dir,
                     neatm_method_name(spec.methods[m]), r);
            uint64_t seed = 0;
            int best = 0;
            neatm_status err = {0};
            ck_assert_int_eq(neatm_run_origin(path, &seed, &best, &err), 0);
            ck_assert(seed == neatm_experiment_run_seed(&spec, spec.methods[m], r));
        }
    }
    ck_assert(neatm_experiment_run_seed(NULL, NEATM_METHOD_NEAT, 0) == 0);
    remove_tree(dir);
    free(dir);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("foreign");
    TCase *tc = tcase_create("foreign");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, evaluate_into_gives_what_evaluate_gives);
    tcase_add_test(tc, layout_seed_and_controller_give_the_replayed_lifetime);
    tcase_add_test(tc, the_controller_refuses_what_it_cannot_drive);
    tcase_add_test(tc, run_seed_is_the_one_run_txt_records);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
