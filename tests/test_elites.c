/* Elitism as the authors' code has it (docs/model.md 6.12): the best share of each large
 * species passed on unchanged (neat.elite_share), the population's best always kept, and
 * elites that keep their evaluation (neat.reevaluate_elites false). */
#include "helpers.h"
#include "neat_internal.h"
#include "task_gathering.h"

#include <stdlib.h>
#include <string.h>

/* Counts its calls; a fitness drawn from the trial's stream, which differs every generation,
 * so that an elite evaluated again would (almost surely) score something else. */
static neatm_eval eval_noisy(void *ctx, neatm_network *net, const neatm_genome *g,
                             neatm_trial *trial)
{
    (void)net;
    (void)g;
    int *calls = ctx;
    (*calls)++;
    double f = neatm_rng_uniform(&trial->rng);
    neatm_eval e = {f, 100.0 * f, 0};
    trial->values[0] = f + 1.0; /* a task measure, to be kept with the rest */
    return e;
}

static neatm_neat_def share_def(int reevaluate)
{
    neatm_neat_def def = small_def();
    def.population = 60;
    def.threads = 1;
    def.add_node = 0.2;
    def.add_link = 0.3;
    def.compat_threshold = 2.0; /* several species, some large, some small */
    def.stagnation = 100000;
    def.elite_share = 0.3;
    def.reevaluate_elites = reevaluate;
    return def;
}

/* A species of the generation before reproduction: its id, size and members best first. */
typedef struct old_species {
    int id, n, holds_best;
    neatm_genome *members[64];
} old_species;

/* Each species' offspring as reproduction plans them with no species stagnant (stagnation
 * is off in these tests): shares by the members' mean fitness (docs/model.md 6.10). */
static void planned_offspring(const neatm_population *pop, int *count)
{
    double share[64];
    for (int s = 0; s < pop->n_species; s++) {
        double sum = 0.0;
        int n = 0;
        for (int i = 0; i < pop->size; i++)
            if (pop->species_of[i] == s) {
                sum += pop->genomes[i]->fitness;
                n++;
            }
        share[s] = sum / n;
    }
    neat_allocate_offspring(share, pop->n_species, pop->size, count);
    /* The population's best keeps a slot (lib/neat.c plan_offspring). */
    int best = pop->species_of[neatm_population_best_index(pop)], donor = 0;
    if (count[best] == 0) {
        for (int s = 1; s < pop->n_species; s++)
            donor = count[s] > count[donor] ? s : donor;
        count[donor]--;
        count[best] = 1;
    }
}

START_TEST(each_large_species_passes_on_its_best_share_and_the_best_survives)
{
    neatm_neat_def def = share_def(0);
    neatm_population *pop = neatm_population_create(&def, 77);
    int calls = 0, saw_large = 0, saw_small_best = 0;
    for (int gen = 0; gen < 25; gen++) {
        neatm_population_evaluate(pop, eval_noisy, &calls);
        old_species old[64];
        int n_old = pop->n_species;
        ck_assert_int_le(n_old, 64);
        int best = neatm_population_best_index(pop), offspring[64];
        planned_offspring(pop, offspring);
        for (int s = 0; s < n_old; s++) {
            /* Members best first, ties by index, as the library sorts them. */
            int idx[64], n = 0;
            for (int i = 0; i < pop->size; i++)
                if (pop->species_of[i] == s) {
                    int j = n++;
                    while (j > 0 && (pop->genomes[idx[j - 1]]->fitness <
                                     pop->genomes[i]->fitness)) {
                        idx[j] = idx[j - 1];
                        j--;
                    }
                    idx[j] = i;
                }
            old[s].id = pop->species[s].id;
            old[s].n = n;
            old[s].holds_best = pop->species_of[best] == s;
            for (int m = 0; m < n; m++) {
                old[s].members[m] = neatm_genome_create();
                neatm_genome_copy(old[s].members[m], pop->genomes[idx[m]]);
            }
        }
        neatm_population_reproduce(pop);
        int expected_kept = 0;
        for (int s = 0; s < n_old; s++) {
            int elites = old[s].n > 5 ? (int)(0.3 * old[s].n) : 0;
            if (elites < 1 && old[s].holds_best)
                elites = 1;
            if (elites > offspring[s])
                elites = offspring[s];
            saw_large |= old[s].n > 5 && elites > 1;
            saw_small_best |= old[s].n <= 5 && old[s].holds_best && offspring[s] > 0;
            expected_kept += elites;
            /* Its best `elites` reappear unchanged, each keeping its evaluation. */
            for (int m = 0; m < elites; m++) {
                int found = 0;
                for (int i = 0; i < pop->size && !found; i++)
                    found = pop->kept[i] && same_genes(old[s].members[m], pop->genomes[i]) &&
                            pop->genomes[i]->fitness == old[s].members[m]->fitness &&
                            pop->genomes[i]->values[0] == old[s].members[m]->values[0];
                ck_assert_msg(found, "generation %d: elite %d of species %d (of %d) is lost",
                              gen, m, old[s].id, old[s].n);
            }
            for (int m = 0; m < old[s].n; m++)
                neatm_genome_destroy(old[s].members[m]);
        }
        int kept = 0;
        for (int i = 0; i < pop->size; i++)
            kept += pop->kept[i];
        ck_assert_int_eq(kept, expected_kept);
    }
    ck_assert_msg(saw_large, "no species passed on more than its champion");
    ck_assert_msg(saw_small_best, "the best was never in a small species: the rule went untried");
    neatm_population_destroy(pop);
}
END_TEST

/* Fitness by species: one genome of the largest species 1, the rest of it 0, every other
 * species' members 0.9: fitness sharing then gives the best's species no offspring. */
typedef struct starved {
    const neatm_population *pop;
    int big, best;
} starved;

static neatm_eval eval_starving_the_best(void *ctx, neatm_network *net, const neatm_genome *g,
                                         neatm_trial *trial)
{
    const starved *x = ctx;
    (void)net;
    (void)g;
    int i = trial->genome_index;
    double f = i == x->best ? 1.0 : x->pop->species_of[i] == x->big ? 0.0 : 0.9;
    neatm_eval e = {f, f, 0};
    return e;
}

/* Found by the fault attack: a species whose share gave it no offspring lost the population's
 * best. Now it takes a slot (from the species given the most), as Encog keeps the best. */
START_TEST(the_best_survives_a_species_given_no_offspring)
{
    int tried = 0;
    for (unsigned seed = 1; seed < 400 && tried < 3; seed++) {
        neatm_neat_def def = small_def();
        def.n_inputs = 3;
        def.population = 20;
        def.threads = 1;
        def.elite_share = 0.3;
        def.reevaluate_elites = 0;
        def.compat_threshold = 1.25;
        def.initial_density = 0.5;
        neatm_population *pop = neatm_population_create(&def, seed);
        int big = 0;
        for (int s = 1; s < pop->n_species; s++)
            big = pop->species[s].n_members > pop->species[big].n_members ? s : big;
        starved x = {pop, big, pop->species[big].members[0]};
        neatm_population_evaluate(pop, eval_starving_the_best, &x);
        /* Only the cases the rule is for: shares alone would give the best's species none. */
        double share[64];
        int count[64];
        for (int s = 0; s < pop->n_species; s++) {
            double sum = 0.0;
            for (int m = 0; m < pop->species[s].n_members; m++)
                sum += pop->genomes[pop->species[s].members[m]]->fitness;
            share[s] = sum / pop->species[s].n_members;
        }
        neat_allocate_offspring(share, pop->n_species, pop->size, count);
        if (pop->n_species < 3 || count[big] > 0) {
            neatm_population_destroy(pop);
            continue;
        }
        tried++;
        neatm_genome *best = neatm_genome_create();
        neatm_genome_copy(best, pop->genomes[x.best]);
        neatm_population_reproduce(pop);
        int found = 0;
        for (int i = 0; i < pop->size && !found; i++)
            found = pop->kept[i] && same_genes(best, pop->genomes[i]) &&
                    pop->genomes[i]->fitness == 1.0;
        ck_assert_msg(found, "seed %u: the best (of a species given no offspring) is lost", seed);
        ck_assert_int_eq(neatm_population_size(pop), 20);
        neatm_genome_destroy(best);
        neatm_population_destroy(pop);
    }
    ck_assert_int_gt(tried, 0); /* some seed made the case */
}
END_TEST

START_TEST(kept_elites_are_not_evaluated_again)
{
    neatm_neat_def def = share_def(0);
    def.trials = 3;
    neatm_population *pop = neatm_population_create(&def, 5);
    int calls = 0;
    neatm_population_evaluate(pop, eval_noisy, &calls);
    ck_assert_int_eq(calls, 60 * 3);
    ck_assert_int_eq(neatm_population_evaluated(pop), 60);
    for (int gen = 1; gen < 10; gen++) {
        neatm_population_reproduce(pop);
        int kept = 0;
        double before[60];
        for (int i = 0; i < 60; i++) {
            kept += pop->kept[i];
            before[i] = pop->genomes[i]->fitness;
        }
        ck_assert_int_gt(kept, 0);
        calls = 0;
        neatm_population_evaluate(pop, eval_noisy, &calls);
        ck_assert_int_eq(calls, (60 - kept) * 3);
        ck_assert_int_eq(neatm_population_evaluated(pop), 60 - kept);
        for (int i = 0; i < 60; i++)
            if (pop->kept[i])
                ck_assert_double_eq(pop->genomes[i]->fitness, before[i]);
        /* The best is found among the kept ones too. */
        for (int i = 0; i < 60; i++)
            ck_assert_double_le(pop->genomes[i]->fitness,
                                pop->genomes[neatm_population_best_index(pop)]->fitness);
    }
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(reevaluated_elites_are_evaluated_and_nothing_is_kept)
{
    neatm_neat_def def = share_def(1);
    neatm_population *pop = neatm_population_create(&def, 5);
    int calls = 0;
    for (int gen = 0; gen < 5; gen++) {
        calls = 0;
        neatm_population_evaluate(pop, eval_noisy, &calls);
        ck_assert_int_eq(calls, 60);
        ck_assert_int_eq(neatm_population_evaluated(pop), 60);
        neatm_population_reproduce(pop);
        for (int i = 0; i < 60; i++)
            ck_assert_int_eq(pop->kept[i], 0);
    }
    neatm_population_destroy(pop);
}
END_TEST

/* What a checkpoint holds between reproduction and evaluation: the kept flags and the kept
 * genomes' evaluations, so that a resumed run skips the same ones. */
START_TEST(a_checkpointed_population_keeps_its_kept_elites)
{
    neatm_neat_def def = share_def(0);
    neatm_population *pop = neatm_population_create(&def, 9);
    int calls = 0;
    char *plain = population_text(pop);
    ck_assert_ptr_nonnull(strstr(plain, "population 2\n")); /* none kept: as before */
    free(plain);
    for (int gen = 0; gen < 4; gen++) {
        neatm_population_evaluate(pop, eval_noisy, &calls);
        neatm_population_reproduce(pop);
    }
    char *text = population_text(pop);
    ck_assert_ptr_nonnull(strstr(text, "population 3\n"));
    FILE *in = fmemopen(text, strlen(text), "r");
    neatm_status err = {0};
    neatm_population *back = neatm_population_read(&def, in, &err);
    fclose(in);
    ck_assert_msg(back != NULL, "%s", status_text(&err));
    char *again = population_text(back);
    ck_assert_str_eq(again, text);
    for (int i = 0; i < 60; i++) {
        ck_assert_int_eq(back->kept[i], pop->kept[i]);
        if (pop->kept[i])
            ck_assert_double_eq(back->genomes[i]->values[0], pop->genomes[i]->values[0]);
    }
    int calls_a = 0, calls_b = 0;
    neatm_population_evaluate(pop, eval_noisy, &calls_a);
    neatm_population_evaluate(back, eval_noisy, &calls_b);
    ck_assert_int_eq(calls_a, calls_b);
    char *after_a = population_text(pop), *after_b = population_text(back);
    ck_assert_str_eq(after_a, after_b);
    /* A malformed kept flag is refused, naming it. */
    char *bad = strdup(text);
    char *flag = strstr(bad, "\nkept ");
    ck_assert_ptr_nonnull(flag);
    flag[6] = '7';
    in = fmemopen(bad, strlen(bad), "r");
    ck_assert_ptr_null(neatm_population_read(&def, in, &err));
    fclose(in);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "kept"));
    free(bad);
    free(after_a);
    free(after_b);
    free(again);
    free(text);
    neatm_population_destroy(back);
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(elite_share_out_of_range_is_refused)
{
    neatm_neat_def def = share_def(1);
    def.elite_share = 1.5;
    neatm_status err = {0};
    ck_assert_int_ne(neatm_neat_def_check(&def, &err), 0);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "elite_share"));
    def.elite_share = 1.0; /* every member kept: evolution would stop (the fault attack) */
    ck_assert_int_ne(neatm_neat_def_check(&def, &err), 0);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "elite_share (1) must be below 1"));
    def.elite_share = 0.99;
    ck_assert_int_eq(neatm_neat_def_check(&def, &err), 0);
}
END_TEST

/* The authors' code seeds every genome's Simulation alike (docs/model.md 8.4): with layouts
 * and orders per_run, a lifetime's seeds depend on its epoch alone. */
START_TEST(per_run_orders_repeat_every_generation)
{
    neatm_spec spec = neatm_gathering_spec();
    neatm_gathering_params *p = neatm_gathering_edit(&spec);
    p->orders = NEATM_ORDERS_PER_RUN;
    gathering_seeds a = gathering_lifetime_seeds(p, 42, 0, 2);
    gathering_seeds b = gathering_lifetime_seeds(p, 42, 9, 2);
    ck_assert_uint_eq(a.order, b.order);
    ck_assert_uint_ne(a.order, gathering_lifetime_seeds(p, 42, 9, 3).order); /* epochs differ */
    ck_assert_uint_ne(a.order, gathering_lifetime_seeds(p, 43, 0, 2).order); /* runs differ */
    ck_assert_uint_ne(a.layout, b.layout); /* layouts per_generation still change */
    p->orders = NEATM_ORDERS_PER_GENERATION;
    ck_assert_uint_eq(gathering_lifetime_seeds(p, 42, 0, 2).order, a.order); /* generation 0's */
    ck_assert_uint_ne(gathering_lifetime_seeds(p, 42, 9, 2).order, a.order);
    uint64_t layout, order;
    p->orders = NEATM_ORDERS_PER_RUN;
    ck_assert_int_eq(neatm_replay_seeds(&spec, 42, 9, 2, &layout, &order), 0);
    ck_assert_uint_eq(order, a.order); /* replay follows the run's choice */
}
END_TEST

/* The column of that name dropped from every line of a CSV text; caller frees. */
static char *drop_column(const char *csv, const char *name)
{
    size_t len = strlen(csv);
    char *out = malloc(len + 1), *w = out;
    int drop = -1, col = 0;
    const char *header_end = strchr(csv, '\n');
    for (const char *c = csv, *start = csv; c <= header_end; c++)
        if (*c == ',' || *c == '\n') {
            if ((size_t)(c - start) == strlen(name) && strncmp(start, name, strlen(name)) == 0)
                drop = col;
            col++;
            start = c + 1;
        }
    ck_assert_int_ge(drop, 0);
    col = 0;
    for (const char *c = csv; *c; c++) {
        if (col != drop && !(col == drop + 1 && c[-1] == ',' && drop == 0))
            *w++ = *c;
        else if (*c == '\n')
            *w++ = *c;
        if (*c == ',')
            col++;
        if (*c == '\n')
            col = 0;
    }
    *w = '\0';
    return out;
}

static char *run_csv(const neatm_spec *spec, const char *dir, const char *method)
{
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    ck_assert_int_eq(neatm_experiment_run(spec, &opt), 0);
    char path[512];
    snprintf(path, sizeof path, "%s/%s/run-00/generations.csv", dir, method);
    char *csv = read_text(path);
    ck_assert_ptr_nonnull(csv);
    char *a = without_timing_columns(csv), *b = drop_column(a, "evaluations");
    free(csv);
    free(a);
    return b;
}

static neatm_spec deterministic_spec(int reevaluate)
{
    neatm_spec spec = tiny_gathering_spec(20, 2, 300);
    neatm_gathering_params *p = neatm_gathering_edit(&spec);
    p->sim.max_step = 0.013; /* fast robots: they meet, grip and push within the lifetime */
    p->layouts = NEATM_LAYOUTS_PER_RUN;
    p->orders = NEATM_ORDERS_PER_RUN;
    spec.runs = 1;
    spec.generations = 5;
    spec.threads = 2;
    spec.seed = 11;
    spec.neat.elite_share = 0.3;
    spec.neat.reevaluate_elites = reevaluate;
    return spec;
}

/* With layouts and orders per_run a genome scores the same every time, so an elite that
 * keeps its evaluation is the same run as one evaluated again: only the evaluations
 * counted differ. */
START_TEST(kept_elites_change_no_result_when_evaluation_is_deterministic)
{
    for (int m = 0; m < 2; m++) {
        const char *method = m ? "neat" : "neatm";
        char *dir_a = make_temp_dir(), *dir_b = make_temp_dir();
        neatm_spec again = deterministic_spec(1), kept = deterministic_spec(0);
        again.n_methods = kept.n_methods = 1;
        again.methods[0] = kept.methods[0] = m ? NEATM_METHOD_NEAT : NEATM_METHOD_NEATM;
        char *a = run_csv(&again, dir_a, method), *b = run_csv(&kept, dir_b, method);
        ck_assert_str_eq(a, b);
        /* ... and fewer evaluations with kept elites. */
        char path[512];
        snprintf(path, sizeof path, "%s/%s/run-00/run.txt", dir_a, method);
        char *ra = read_text(path);
        snprintf(path, sizeof path, "%s/%s/run-00/run.txt", dir_b, method);
        char *rb = read_text(path);
        long ea = atol(strstr(ra, "\nevaluations ") + 13), eb = atol(strstr(rb, "\nevaluations ") + 13);
        ck_assert_int_eq(ea, 5 * 20);
        ck_assert_int_lt(eb, ea);
        ck_assert_int_gt(eb, 20);
        free(ra);
        free(rb);
        free(a);
        free(b);
        remove_tree(dir_a);
        remove_tree(dir_b);
        free(dir_a);
        free(dir_b);
    }
}
END_TEST

typedef struct stopper {
    volatile int flag;
    int at;
} stopper;

static void stop_at(void *ctx, const neatm_progress *p)
{
    stopper *s = ctx;
    if (p->generation == s->at)
        s->flag = 1;
}

/* A run stopped between generations resumes from its checkpoint with the same elites kept
 * (their flags and evaluations are in it): the same rows as a run never stopped. */
START_TEST(a_run_with_kept_elites_resumes_bit_for_bit)
{
    neatm_spec spec = deterministic_spec(0);
    neatm_gathering_params *p = neatm_gathering_edit(&spec);
    p->orders = NEATM_ORDERS_PER_GENERATION; /* kept evaluations then matter */
    spec.n_methods = 1;
    spec.methods[0] = NEATM_METHOD_NEATM;
    char *straight_dir = make_temp_dir(), *resumed_dir = make_temp_dir();
    char *straight = run_csv(&spec, straight_dir, "neatm");
    stopper st = {0, 2};
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = resumed_dir;
    opt.stop = &st.flag;
    opt.progress = stop_at;
    opt.progress_ctx = &st;
    ck_assert_int_ne(neatm_experiment_run(&spec, &opt), 0); /* interrupted */
    char path[512];
    snprintf(path, sizeof path, "%s/neatm/run-00/checkpoint", resumed_dir);
    char *checkpoint = read_text(path);
    ck_assert_ptr_nonnull(checkpoint);
    ck_assert_ptr_nonnull(strstr(checkpoint, "population 3\n")); /* elites kept in it */
    free(checkpoint);
    memset(&opt, 0, sizeof opt);
    opt.out_dir = resumed_dir;
    opt.resume = 1;
    neatm_status status = {0};
    opt.status = &status;
    ck_assert_msg(neatm_experiment_run(&spec, &opt) == 0, "%s", status.message);
    snprintf(path, sizeof path, "%s/neatm/run-00/generations.csv", resumed_dir);
    char *csv = read_text(path), *a = without_timing_columns(csv);
    char *resumed = drop_column(a, "evaluations");
    ck_assert_str_eq(resumed, straight);
    free(csv);
    free(a);
    free(resumed);
    free(straight);
    remove_tree(straight_dir);
    remove_tree(resumed_dir);
    free(straight_dir);
    free(resumed_dir);
}
END_TEST

START_TEST(kept_elites_need_a_homogeneous_team)
{
    const char *overrides[] = {"neat.reevaluate_elites=false", "team.roles=2"};
    neatm_spec spec;
    neatm_diag diag;
    memset(&diag, 0, sizeof diag);
    ck_assert_int_ne(neatm_spec_load(SOURCE_ROOT "/specs/quick.spec", overrides, 2, &spec, &diag), 0);
    int found = 0;
    for (int k = 0; k < diag.count; k++)
        found |= strstr(status_text(&diag.records[k]),
                        "neat.reevaluate_elites false needs a homogeneous") != NULL;
    ck_assert(found);
    neatm_diag_free(&diag);
    /* Each alone is fine. */
    memset(&diag, 0, sizeof diag);
    ck_assert_int_eq(neatm_spec_load(SOURCE_ROOT "/specs/quick.spec", overrides, 1, &spec, &diag), 0);
    neatm_diag_free(&diag);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("elites");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, each_large_species_passes_on_its_best_share_and_the_best_survives);
    tcase_add_test(tc, the_best_survives_a_species_given_no_offspring);
    tcase_add_test(tc, kept_elites_are_not_evaluated_again);
    tcase_add_test(tc, reevaluated_elites_are_evaluated_and_nothing_is_kept);
    tcase_add_test(tc, a_checkpointed_population_keeps_its_kept_elites);
    tcase_add_test(tc, elite_share_out_of_range_is_refused);
    suite_add_tcase(s, tc);
    TCase *runs = tcase_create("runs");
    tcase_set_timeout(runs, 120);
    tcase_add_test(runs, per_run_orders_repeat_every_generation);
    tcase_add_test(runs, kept_elites_change_no_result_when_evaluation_is_deterministic);
    tcase_add_test(runs, a_run_with_kept_elites_resumes_bit_for_bit);
    tcase_add_test(runs, kept_elites_need_a_homogeneous_team);
    suite_add_tcase(s, runs);
    return run_suite(s);
}
