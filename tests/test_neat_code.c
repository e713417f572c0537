/* The rules of NEAT's released code that specs may choose (issue 25; docs/model.md 6.5, 6.9,
 * 6.12, 6.14 to 6.16, 6.23): each test checks a key's rule and the default's, so it fails if
 * either is lost. */
#include "helpers.h"
#include "neat_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


/* A def whose every start genome is a species of its own: weights differ, and c3 is huge. */
static neatm_neat_def singleton_def(int population)
{
    neatm_neat_def def = small_def();
    def.population = population;
    def.c3 = 1000.0;
    def.compat_threshold = 0.5;
    return def;
}

/* Fitness by the genome's place: distinct, and not in index order. */
static neatm_eval eval_scrambled(void *ctx, neatm_network *net, const neatm_genome *g,
                                 neatm_trial *trial)
{
    (void)ctx;
    (void)net;
    (void)g;
    double f = (trial->genome_index * 7) % 12 + 1.0;
    neatm_eval e = {f, f, 0};
    return e;
}

static double fitness_of(const neatm_population *pop, int i)
{
    return neatm_population_genome(pop, i)->fitness;
}

START_TEST(solution_candidates_go_through_the_species_best_first)
{
    neatm_neat_def def = singleton_def(12);
    def.solution_candidate = NEATM_CANDIDATE_SPECIES;
    neatm_population *pop = neatm_population_create(&def, 5);
    ck_assert_int_eq(neatm_population_species_count(pop), 12);
    neatm_population_evaluate(pop, eval_scrambled, NULL);
    /* Every species new, none tried: the best species' champion first. */
    ck_assert_double_eq(fitness_of(pop, neatm_population_solution_candidate(pop)), 12.0);
    /* Later generations in which no species improved (its best of earlier generations what
     * it has now): their champions in order of fitness, 11 down to 1. */
    for (int s = 0; s < pop->n_species; s++)
        pop->species[s].best_fitness = fitness_of(pop, pop->species[s].members[0]);
    double last = 12.0;
    for (int k = 1; k < 12; k++) {
        int c = neatm_population_solution_candidate(pop);
        ck_assert_double_eq(fitness_of(pop, c), 12.0 - k);
        ck_assert_double_lt(fitness_of(pop, c), last);
        last = fitness_of(pop, c);
    }
    /* All tried: the best species' champion again. */
    int best = neatm_population_best_index(pop);
    ck_assert_int_eq(neatm_population_solution_candidate(pop), best);
    /* A species whose champion beats its best of earlier generations is tried again, before
     * better ones that did not improve. */
    for (int s = 0; s < pop->n_species; s++)
        pop->species[s].best_fitness = 100.0;
    int s3 = pop->species_of[3];
    pop->species[s3].best_fitness = fitness_of(pop, 3) - 0.5;
    ck_assert_int_eq(neatm_population_solution_candidate(pop), 3);
    neatm_population_destroy(pop);

    def.solution_candidate = NEATM_CANDIDATE_BEST;
    pop = neatm_population_create(&def, 5);
    neatm_population_evaluate(pop, eval_scrambled, NULL);
    for (int k = 0; k < 3; k++)
        ck_assert_int_eq(neatm_population_solution_candidate(pop),
                         neatm_population_best_index(pop));
    neatm_population_destroy(pop);
}
END_TEST


static neatm_population *read_population(const neatm_neat_def *def, const char *text)
{
    neatm_status err = {0};
    FILE *in = fmemopen((void *)text, strlen(text), "r");
    neatm_population *pop = neat_population_read(def, in, &err);
    fclose(in);
    ck_assert_msg(pop != NULL, "%s", status_text(&err));
    return pop;
}

/* A version 1 text of pop: no threshold line, species records of three fields. */
static char *as_version_1(const char *text)
{
    char *out = malloc(strlen(text) + 1), *w = out;
    for (const char *line = text; *line;) {
        const char *end = strchr(line, '\n');
        size_t n = (size_t)(end - line) + 1;
        if (strncmp(line, "population 2", 12) == 0) {
            w += sprintf(w, "population 1\n");
        } else if (strncmp(line, "threshold ", 10) == 0) {
            /* left out */
        } else if (strncmp(line, "species-record ", 15) == 0) {
            const char *last_space = end;
            while (*last_space != ' ')
                last_space--;
            memcpy(w, line, (size_t)(last_space - line));
            w += last_space - line;
            *w++ = '\n';
        } else {
            memcpy(w, line, n);
            w += n;
        }
        line += n;
    }
    *w = '\0';
    return out;
}

START_TEST(checked_species_and_the_threshold_survive_a_checkpoint)
{
    neatm_neat_def def = small_def();
    def.population = 60;
    def.compat_threshold = 1.0;
    def.solution_candidate = NEATM_CANDIDATE_SPECIES;
    def.species_target = 3;
    neatm_population *pop = neatm_population_create(&def, 8);
    for (int gen = 0; gen < 4; gen++) {
        neatm_population_evaluate(pop, eval_scrambled, NULL);
        for (int k = 0; k < 2; k++)
            neatm_population_solution_candidate(pop);
        neatm_population_reproduce(pop);
    }
    int checked = 0;
    for (int s = 0; s < pop->n_species; s++)
        checked += pop->species[s].checked;
    ck_assert_int_gt(checked, 0);
    ck_assert_double_ne(pop->compat_threshold, def.compat_threshold);
    char *text = population_text(pop);
    neatm_population *back = read_population(&def, text);
    char *again = population_text(back);
    ck_assert_str_eq(again, text);
    /* Both go on alike: the same candidates, the same next generation. */
    neatm_population_evaluate(pop, eval_scrambled, NULL);
    neatm_population_evaluate(back, eval_scrambled, NULL);
    for (int k = 0; k < 5; k++)
        ck_assert_int_eq(neatm_population_solution_candidate(back),
                         neatm_population_solution_candidate(pop));

    /* A version 1 population (before issue 25) reads as none checked, the def's threshold. */
    char *old = as_version_1(text);
    neatm_population *v1 = read_population(&def, old);
    ck_assert_double_eq(v1->compat_threshold, def.compat_threshold);
    for (int s = 0; s < v1->n_species; s++)
        ck_assert_int_eq(v1->species[s].checked, 0);
    ck_assert_int_eq(v1->n_species, back->n_species);
    free(text);
    free(again);
    free(old);
    neatm_population_destroy(pop);
    neatm_population_destroy(back);
    neatm_population_destroy(v1);
}
END_TEST

START_TEST(the_threshold_steps_towards_the_species_target)
{
    neatm_neat_def def = small_def();
    def.population = 50;
    def.compat_threshold = 1.0;
    def.species_target = 10000; /* more than can ever be: it falls, down to 0.3 */
    neatm_population *pop = neatm_population_create(&def, 2);
    double expect[] = {1.0, 0.7, 0.4, 0.3, 0.3};
    for (int gen = 0; gen < 5; gen++) {
        neatm_population_evaluate(pop, eval_scrambled, NULL);
        neatm_population_reproduce(pop); /* the first generation leaves it, as NEAT's code */
        ck_assert_double_eq_tol(pop->compat_threshold, expect[gen], 1e-12);
    }
    neatm_population_destroy(pop);

    def = singleton_def(12);
    def.species_target = 1; /* fewer than there are: it rises */
    def.compat_adjust = 0.25;
    pop = neatm_population_create(&def, 2);
    for (int gen = 0; gen < 3; gen++) {
        neatm_population_evaluate(pop, eval_scrambled, NULL);
        neatm_population_reproduce(pop);
    }
    ck_assert_double_eq_tol(pop->compat_threshold, 1.0, 1e-12);
    neatm_population_destroy(pop);

    def.species_target = 0; /* off: it stays */
    pop = neatm_population_create(&def, 2);
    for (int gen = 0; gen < 3; gen++) {
        neatm_population_evaluate(pop, eval_scrambled, NULL);
        neatm_population_reproduce(pop);
    }
    ck_assert_double_eq(pop->compat_threshold, 0.5);
    neatm_population_destroy(pop);
}
END_TEST

static neatm_genome *two_link_parent(double w1, double w2, double fitness)
{
    neatm_genome *g = bare_genome(2, 1);
    neatm_genome_add_conn(g, 1, 1, 3, w1, 1, 0);
    neatm_genome_add_conn(g, 2, 2, 3, w2, 1, 0);
    g->fitness = fitness;
    return g;
}

START_TEST(an_averaging_crossover_takes_the_mean_weight)
{
    neatm_neat_def def = small_def();
    neatm_genome *a = two_link_parent(1.0, -2.0, 2.0), *b = two_link_parent(3.0, 4.0, 1.0);
    neatm_genome *child = neatm_genome_create();
    neatm_rng rng = neatm_rng_seeded(3);
    def.crossover_average = 1.0;
    for (int k = 0; k < 20; k++) {
        neat_crossover(&def, &rng, a, b, child);
        ck_assert_double_eq(child->weight[0], 2.0);
        ck_assert_double_eq(child->weight[1], 1.0);
    }
    /* Never: each weight is one parent's, and both parents' are seen. */
    def.crossover_average = 0.0;
    int from_b = 0;
    for (int k = 0; k < 40; k++) {
        neat_crossover(&def, &rng, a, b, child);
        ck_assert(child->weight[0] == 1.0 || child->weight[0] == 3.0);
        ck_assert(child->weight[1] == -2.0 || child->weight[1] == 4.0);
        from_b += child->weight[0] == 3.0;
    }
    ck_assert_int_gt(from_b, 5);
    /* Half the time: some children averaged, some not. */
    def.crossover_average = 0.5;
    int averaged = 0;
    for (int k = 0; k < 100; k++) {
        neat_crossover(&def, &rng, a, b, child);
        averaged += child->weight[0] == 2.0;
    }
    ck_assert_int_gt(averaged, 30);
    ck_assert_int_lt(averaged, 70);
    neatm_genome_destroy(a);
    neatm_genome_destroy(b);
    neatm_genome_destroy(child);
}
END_TEST

START_TEST(a_failed_add_link_leaves_a_copy_only_when_asked)
{
    /* The start genome is fully connected and feed-forward with no hidden node: add link finds
     * nothing to add, ever. */
    neatm_neat_def def = small_def();
    def.add_node = 0.0;
    def.add_link = 1.0;
    def.weight_mutation = 1.0;
    neatm_innovations t;
    innovations_init(&t, 4);
    neatm_rng rng = neatm_rng_seeded(9);
    neatm_genome *g = neatm_genome_create(), *before = neatm_genome_create();
    for (int failed_copies = 0; failed_copies < 2; failed_copies++) {
        def.weights_after_failed_structure = !failed_copies;
        int changed = 0;
        for (int k = 0; k < 50; k++) {
            neat_start_genome(&def, &t, &rng, g);
            neatm_genome_copy(before, g);
            neat_mutate(&def, &t, &rng, g);
            ck_assert_int_eq(g->n_conns, before->n_conns);
            for (int c = 0; c < g->n_conns; c++)
                changed += g->weight[c] != before->weight[c];
        }
        if (failed_copies)
            ck_assert_int_eq(changed, 0);
        else
            ck_assert_int_gt(changed, 100);
    }
    neatm_genome_destroy(g);
    neatm_genome_destroy(before);
    innovations_free(&t);
}
END_TEST

/* Genome 0 far ahead: its species (of one member) gets almost all the offspring. */
static neatm_eval eval_one_ahead(void *ctx, neatm_network *net, const neatm_genome *g,
                                 neatm_trial *trial)
{
    (void)ctx;
    (void)net;
    (void)g;
    double f = trial->genome_index == 0 ? 100.0 : 1.0;
    neatm_eval e = {f, f, 0};
    return e;
}

static int same_weights(const neatm_genome *a, const neatm_genome *b)
{
    if (a->n_conns != b->n_conns)
        return 0;
    for (int c = 0; c < a->n_conns; c++)
        if (a->innov[c] != b->innov[c] || a->weight[c] != b->weight[c])
            return 0;
    return 1;
}

START_TEST(elitism_by_offspring_keeps_a_small_species_champion)
{
    for (int by_offspring = 0; by_offspring < 2; by_offspring++) {
        neatm_neat_def def = singleton_def(20);
        def.add_node = 0.0;
        def.add_link = 0.0;
        def.weight_mutation = 1.0; /* every child of a species of one is changed */
        def.elitism_by_offspring = by_offspring;
        neatm_population *pop = neatm_population_create(&def, 4);
        neatm_population_evaluate(pop, eval_one_ahead, NULL);
        neatm_genome *champ = neatm_genome_create();
        neatm_genome_copy(champ, neatm_population_genome(pop, 0));
        neatm_population_reproduce(pop);
        int copies = 0;
        for (int i = 0; i < 20; i++)
            copies += same_weights(champ, neatm_population_genome(pop, i));
        ck_assert_int_eq(copies, by_offspring); /* a species of one member: kept only by count
                                                 * of its offspring */
        neatm_genome_destroy(champ);
        neatm_population_destroy(pop);
    }
}
END_TEST

START_TEST(representatives_are_the_champions_when_asked)
{
    for (int champion = 0; champion < 2; champion++) {
        neatm_neat_def def = small_def();
        def.population = 60;
        def.compat_threshold = 1.0;
        def.representative_champion = champion;
        neatm_population *pop = neatm_population_create(&def, 6);
        int matches = 0, seen = 0;
        for (int gen = 0; gen < 6; gen++) {
            neatm_population_evaluate(pop, eval_scrambled, NULL);
            /* Each species' champion, by id, before it breeds. */
            int n = pop->n_species;
            int *ids = malloc((size_t)n * sizeof *ids);
            neatm_genome **champs = malloc((size_t)n * sizeof *champs);
            for (int s = 0; s < n; s++) {
                const species *sp = &pop->species[s];
                int best = sp->members[0];
                for (int m = 1; m < sp->n_members; m++)
                    if (fitness_of(pop, sp->members[m]) > fitness_of(pop, best))
                        best = sp->members[m];
                ids[s] = sp->id;
                champs[s] = neatm_genome_create();
                neatm_genome_copy(champs[s], pop->genomes[best]);
            }
            neatm_population_reproduce(pop);
            for (int s = 0; s < pop->n_species; s++)
                for (int k = 0; k < n; k++)
                    if (pop->species[s].id == ids[k]) {
                        seen++;
                        matches += same_weights(pop->species[s].representative, champs[k]);
                    }
            for (int s = 0; s < n; s++)
                neatm_genome_destroy(champs[s]);
            free(champs);
            free(ids);
        }
        ck_assert_int_gt(seen, 10);
        if (champion)
            ck_assert_int_eq(matches, seen);
        else
            ck_assert_int_lt(matches, seen / 2);
        neatm_population_destroy(pop);
    }
}
END_TEST

static neatm_eval eval_bias_seen(void *ctx, neatm_network *net, const neatm_genome *g,
                                 neatm_trial *trial)
{
    (void)g;
    (void)trial;
    ck_assert_double_eq(net->bias, *(const double *)ctx);
    neatm_eval e = {1.0, 1.0, 0};
    return e;
}

START_TEST(the_bias_node_has_the_defs_value)
{
    neatm_genome *g = bare_genome(1, 1);
    neatm_genome_add_conn(g, 1, 0, 2, 2.0, 1, 0); /* bias -> output, weight 2 */
    neatm_network *net = neatm_network_compile(g, 4.9);
    double in = 0.0, out;
    ck_assert_double_eq(net->bias, 1.0);
    neatm_network_activate(net, &in, 1, &out, 1);
    ck_assert_double_eq_tol(out, 1.0 / (1.0 + exp(-4.9 * 2.0)), 1e-15);
    net->bias = 0.5;
    neatm_network_activate(net, &in, 1, &out, 1);
    ck_assert_double_eq_tol(out, 1.0 / (1.0 + exp(-4.9 * 1.0)), 1e-15);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);

    neatm_neat_def def = small_def();
    def.population = 10;
    def.threads = 1; /* the check runs in the evaluation */
    def.bias_value = 0.5;
    neatm_population *pop = neatm_population_create(&def, 1);
    neatm_population_evaluate(pop, eval_bias_seen, &def.bias_value);
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(add_node_walks_old_links_first_only_in_small_genomes)
{
    neatm_neat_def def = small_def();
    def.n_inputs = 3;
    neatm_innovations t;
    innovations_init(&t, 5);
    neatm_rng rng = neatm_rng_seeded(21);
    neatm_genome *g = neatm_genome_create();
    for (int walk = 0; walk < 2; walk++) {
        def.split_old_below = walk ? 15 : 0;
        int oldest = 0;
        for (int k = 0; k < 1000; k++) {
            neat_start_genome(&def, &t, &rng, g); /* links 1, 2, 3 from the inputs, 0 bias */
            neat_mutate_add_node(&def, &t, &rng, g); /* the walk may take none (p 0.3^3) */
            oldest += !g->enabled[1]; /* the link from input 1, after the bias's */
        }
        if (walk)
            ck_assert_int_gt(oldest, 650); /* taken with p 0.7 */
        else
            ck_assert_int_lt(oldest, 400); /* one of three */
    }
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

START_TEST(new_keys_at_their_defaults_keep_old_fingerprints)
{
    /* The default spec's fingerprint before issue 25 added its keys (neatm 7c54f74, a spec of
     * "task: xor"): runs begun then resume. */
    neatm_spec spec = neatm_default_spec();
    ck_assert_uint_eq(neatm_spec_fingerprint(&spec), 0x24f4fa3e0ca393eeull);
    neatm_spec other = spec;
    other.neat.bias_value = 0.5;
    ck_assert_uint_ne(neatm_spec_fingerprint(&other), neatm_spec_fingerprint(&spec));
    other = spec;
    other.neat.solution_candidate = NEATM_CANDIDATE_SPECIES;
    ck_assert_uint_ne(neatm_spec_fingerprint(&other), neatm_spec_fingerprint(&spec));
    other = spec;
    other.neat.species_target = 4;
    ck_assert_uint_ne(neatm_spec_fingerprint(&other), neatm_spec_fingerprint(&spec));
}
END_TEST

/* A gathering spec too: specs/table2_env1.spec's fingerprint in the run.txt of the study's
 * first run (docs/results/paper/text/env1/neat/run-00, neatm 94bd209), before the keys of the
 * authors' elitism and orders and of the light sensor existed. A key added at its default
 * must leave it, or the study's runs no longer resume (as happened once, caught here). */
START_TEST(a_gathering_spec_keeps_its_fingerprint_through_new_keys)
{
    neatm_spec spec;
    neatm_diag diag = {0};
    ck_assert_int_eq(neatm_spec_load(SOURCE_ROOT "/specs/table2_env1.spec", NULL, 0, &spec,
                                     &diag), 0);
    ck_assert_uint_eq(neatm_spec_fingerprint(&spec), 0x8eb347d74adfda04ull);
    const char *changed[] = {"neatm.start_light=1", "neatm.add_light=0.05",
                             "neatm.light_weight_sigma=0.3", "neat.elite_share=0.3",
                             "neat.reevaluate_elites=false", "orders=per_run"};
    for (size_t k = 0; k < sizeof changed / sizeof changed[0]; k++) {
        neatm_spec other;
        ck_assert_int_eq(neatm_spec_load(SOURCE_ROOT "/specs/table2_env1.spec", &changed[k], 1,
                                         &other, &diag), 0);
        ck_assert_msg(neatm_spec_fingerprint(&other) != neatm_spec_fingerprint(&spec),
                      "%s leaves the fingerprint", changed[k]);
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("neat_code");
    TCase *tc = tcase_create("neat_code");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, solution_candidates_go_through_the_species_best_first);
    tcase_add_test(tc, checked_species_and_the_threshold_survive_a_checkpoint);
    tcase_add_test(tc, the_threshold_steps_towards_the_species_target);
    tcase_add_test(tc, an_averaging_crossover_takes_the_mean_weight);
    tcase_add_test(tc, a_failed_add_link_leaves_a_copy_only_when_asked);
    tcase_add_test(tc, elitism_by_offspring_keeps_a_small_species_champion);
    tcase_add_test(tc, representatives_are_the_champions_when_asked);
    tcase_add_test(tc, the_bias_node_has_the_defs_value);
    tcase_add_test(tc, add_node_walks_old_links_first_only_in_small_genomes);
    tcase_add_test(tc, new_keys_at_their_defaults_keep_old_fingerprints);
    tcase_add_test(tc, a_gathering_spec_keeps_its_fingerprint_through_new_keys);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
