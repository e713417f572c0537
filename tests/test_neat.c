#include "helpers.h"
#include "neat_internal.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>


START_TEST(innovations_are_shared_within_a_generation)
{
    neatm_neat_def def = small_def();
    neatm_innovations t;
    innovations_init(&t, 4);
    neatm_rng rng = neatm_rng_seeded(1);
    neatm_genome *a = neatm_genome_create(), *b = neatm_genome_create();
    neat_start_genome(&def, &t, &rng, a);
    neat_start_genome(&def, &t, &rng, b);
    /* Both start genomes number the same links the same way. */
    ck_assert_int_eq(a->n_conns, 3);
    for (int i = 0; i < 3; i++)
        ck_assert_int_eq(a->innov[i], b->innov[i]);

    int64_t link = innovations_link(&t, 1, 7);
    ck_assert_int_eq(innovations_link(&t, 1, 7), link);
    ck_assert_int_ne(innovations_link(&t, 2, 7), link);
    int n1, n2;
    int64_t in1, out1, in2, out2;
    innovations_split(&t, 1, &n1, &in1, &out1);
    innovations_split(&t, 1, &n2, &in2, &out2);
    ck_assert_int_eq(n1, n2);
    ck_assert_int_eq(in1, in2);
    ck_assert_int_eq(out1, out2);
    ck_assert_int_ne(in1, out1);

    /* A new generation: the same mutation is a new innovation. */
    innovations_new_generation(&t);
    ck_assert_int_gt(innovations_link(&t, 1, 7), link);
    innovations_split(&t, 1, &n2, &in2, &out2);
    ck_assert_int_ne(n1, n2);
    ck_assert_int_gt(in2, out1);
    neatm_genome_destroy(a);
    neatm_genome_destroy(b);
    innovations_free(&t);
}
END_TEST

START_TEST(counters_at_their_end_skip_the_mutation)
{
    neatm_neat_def def = small_def();
    neatm_innovations t;
    innovations_init(&t, 4);
    t.next_innov = INT64_MAX;
    ck_assert_int_eq(innovations_link(&t, 1, 3), -1);
    int node;
    int64_t in, out;
    ck_assert_int_eq(innovations_split(&t, 0, &node, &in, &out), -1);
    t.next_innov = 10;
    t.next_node = INT_MAX;
    ck_assert_int_eq(innovations_split(&t, 0, &node, &in, &out), -1);
    ck_assert_int_eq(t.next_node, INT_MAX);
    /* The operators then leave the genome as it was. */
    neatm_genome *g = bare_genome(2, 1);
    neatm_genome_add_conn(g, 0, 1, 3, 0.5, 1, 0);
    neatm_rng rng = neatm_rng_seeded(4);
    ck_assert_int_eq(neat_mutate_add_node(&def, &t, &rng, g), 0);
    t.next_innov = INT64_MAX;
    ck_assert_int_eq(neat_mutate_add_link(&def, &t, &rng, g), 0);
    ck_assert_int_eq(g->n_nodes, 4);
    ck_assert_int_eq(g->n_conns, 1);
    ck_assert(g->enabled[0]);
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

START_TEST(add_node_splits_with_weights_one_and_old)
{
    neatm_neat_def def = small_def();
    neatm_innovations t;
    innovations_init(&t, 4);
    neatm_genome *g = bare_genome(2, 1);
    neatm_genome_add_conn(g, 0, 0, 3, 0.5, 1, 0); /* from the bias: never split */
    neatm_genome_add_conn(g, 1, 1, 3, -0.75, 1, 0);
    t.next_innov = 2; /* past the hand-made genes */
    neatm_rng rng = neatm_rng_seeded(5);
    /* Small genomes pick old links with p 0.7 each and may pick none: then nothing changes. */
    int tries = 0;
    while (!neat_mutate_add_node(&def, &t, &rng, g)) {
        ck_assert_int_eq(g->n_conns, 2);
        ck_assert(g->enabled[1]);
        ck_assert_int_lt(++tries, 50);
    }
    ck_assert_int_eq(g->n_conns, 4);
    ck_assert_int_eq(g->enabled[0], 1);
    ck_assert_int_eq(g->enabled[1], 0);
    int hidden = -1;
    for (int i = 0; i < g->n_nodes; i++)
        if (g->node_kind[i] == NEATM_NODE_HIDDEN)
            hidden = g->node_id[i];
    ck_assert_int_ge(hidden, 4);
    int in = neatm_genome_find_link(g, 1, hidden), out = neatm_genome_find_link(g, hidden, 3);
    ck_assert_int_ge(in, 0);
    ck_assert_int_ge(out, 0);
    ck_assert_double_eq(g->weight[in], 1.0);
    ck_assert_double_eq(g->weight[out], -0.75);
    ck_assert(g->enabled[in] && g->enabled[out]);
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

START_TEST(add_link_never_makes_a_cycle)
{
    neatm_neat_def def = small_def();
    neatm_innovations t;
    innovations_init(&t, 4);
    neatm_rng rng = neatm_rng_seeded(9);
    neatm_genome *g = neatm_genome_create();
    neat_start_genome(&def, &t, &rng, g);
    for (int i = 0; i < 300; i++) {
        if (neatm_rng_chance(&rng, 0.3))
            neat_mutate_add_node(&def, &t, &rng, g);
        else
            neat_mutate_add_link(&def, &t, &rng, g);
    }
    ck_assert_int_gt(neatm_genome_count_nodes(g, NEATM_NODE_HIDDEN), 10);
    /* Acyclic: every computed node gets a place in the topological order. */
    neatm_network *net = neatm_network_compile(g, 4.9);
    ck_assert_int_eq(net->n_computed, neatm_genome_count_nodes(g, NEATM_NODE_HIDDEN) + 1);
    for (int c = 0; c < g->n_conns; c++)
        ck_assert(!neat_creates_cycle(g, g->src[c], g->dst[c])); /* no path dst -> src */
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

/* Parent a: innovations 1 2 3 4 5 8; parent b: 1 2 3 4 6 7 9 10 (NEAT paper figure 4's
 * shape): matching 1-4, disjoint 5 6 7 8, excess 9 10. */
static void make_parents(neatm_genome **a, neatm_genome **b)
{
    static const int a_innov[] = {1, 2, 3, 4, 5, 8};
    static const int b_innov[] = {1, 2, 3, 4, 6, 7, 9, 10};
    *a = bare_genome(3, 1);
    *b = bare_genome(3, 1);
    for (size_t i = 0; i < 6; i++)
        neatm_genome_add_conn(*a, a_innov[i], 1, 4, 1.0, 1, 0);
    for (size_t i = 0; i < 8; i++)
        neatm_genome_add_conn(*b, b_innov[i], 2, 4, 2.0, 1, 0);
    (*a)->enabled[1] = 0; /* innovation 2 disabled in a only */
}

START_TEST(crossover_aligns_by_innovation)
{
    neatm_neat_def def = small_def();
    neatm_genome *a, *b, *child = neatm_genome_create();
    make_parents(&a, &b);
    neatm_rng rng = neatm_rng_seeded(2);
    int from_a = 0, from_b = 0, disabled = 0, trials = 4000;

    a->fitness = 2.0;
    b->fitness = 1.0;
    for (int k = 0; k < trials; k++) {
        neat_crossover(&def, &rng, a, b, child);
        /* The fitter parent's genes exactly: its disjoint and excess, none of b's. */
        ck_assert_int_eq(child->n_conns, a->n_conns);
        for (int i = 0; i < child->n_conns; i++)
            ck_assert_int_eq(child->innov[i], a->innov[i]);
        for (int i = 0; i < 4; i++) { /* matching genes: from either parent */
            from_a += child->weight[i] == 1.0;
            from_b += child->weight[i] == 2.0;
        }
        ck_assert_double_eq(child->weight[4], 1.0); /* disjoint 5: from a */
        ck_assert_double_eq(child->weight[5], 1.0); /* 8 */
        disabled += !child->enabled[1];
    }
    ck_assert_int_eq(from_a + from_b, 4 * trials);
    ck_assert_double_eq_tol((double)from_a / (4 * trials), 0.5, 0.02);
    /* Disabled in either parent: stays disabled with p 0.75. */
    ck_assert_double_eq_tol((double)disabled / trials, 0.75, 0.02);

    /* Reverse the fitness: now b's disjoint and excess genes, none of a's. */
    a->fitness = 0.5;
    neat_crossover(&def, &rng, a, b, child);
    ck_assert_int_eq(child->n_conns, 8);
    ck_assert_int_eq(child->innov[7], 10);

    /* Equal fitness: one parent's structure, chosen at random. */
    b->fitness = a->fitness;
    int sizes[9] = {0};
    for (int k = 0; k < 400; k++) {
        neat_crossover(&def, &rng, a, b, child);
        sizes[child->n_conns]++;
    }
    ck_assert_int_eq(sizes[6] + sizes[8], 400);
    ck_assert_int_gt(sizes[6], 150);
    ck_assert_int_gt(sizes[8], 150);
    neatm_genome_destroy(a);
    neatm_genome_destroy(b);
    neatm_genome_destroy(child);
}
END_TEST

START_TEST(compatibility_matches_hand_computation)
{
    neatm_neat_def def = small_def();
    neatm_genome *a, *b;
    make_parents(&a, &b);
    a->weight[0] = 0.5;   /* matching |0.5 - 2| = 1.5 */
    a->weight[1] = -1.0;  /* 3.0 */
    /* matching 1..4: differences 1.5, 3, 1, 1 -> W = 6.5 / 4 */
    /* disjoint: a has 5 and 8, b has 6 and 7 -> D = 4; excess: 9, 10 -> E = 2; N = 1 (< 20) */
    double want = 1.0 * 2 + 1.0 * 4 + 0.4 * (6.5 / 4);
    ck_assert_double_eq_tol(neatm_compatibility(&def, a, b), want, 1e-12);
    ck_assert_double_eq_tol(neatm_compatibility(&def, b, a), want, 1e-12);
    ck_assert_double_eq(neatm_compatibility(&def, a, a), 0.0);

    def.c1 = 2.0;
    def.c2 = 0.5;
    def.c3 = 1.0;
    ck_assert_double_eq_tol(neatm_compatibility(&def, a, b), 2.0 * 2 + 0.5 * 4 + 6.5 / 4, 1e-12);
    /* Normalised by the larger genome (8 genes) once it reaches the size threshold. */
    def.normalize_min_genes = 8;
    ck_assert_double_eq_tol(neatm_compatibility(&def, a, b), (2.0 * 2 + 0.5 * 4) / 8 + 6.5 / 4,
                            1e-12);
    def.normalize = NEATM_NORMALIZE_NONE;
    ck_assert_double_eq_tol(neatm_compatibility(&def, a, b), 2.0 * 2 + 0.5 * 4 + 6.5 / 4, 1e-12);

    /* No matching genes: the weight term is 0, not a division by zero. */
    neatm_genome *c = bare_genome(3, 1);
    neatm_genome_add_conn(c, 50, 3, 4, 1.0, 1, 0);
    def = small_def();
    ck_assert_double_eq_tol(neatm_compatibility(&def, a, c), 6.0 + 1.0, 1e-12);
    neatm_genome_destroy(a);
    neatm_genome_destroy(b);
    neatm_genome_destroy(c);
}
END_TEST

START_TEST(offspring_allocation_is_exact)
{
    neatm_rng rng = neatm_rng_seeded(4);
    for (int trial = 0; trial < 2000; trial++) {
        int n = 1 + (int)neatm_rng_below(&rng, 30), total = 1 + (int)neatm_rng_below(&rng, 500);
        double share[30];
        int out[30], sum = 0, alive = 0;
        for (int i = 0; i < n; i++) {
            share[i] = neatm_rng_chance(&rng, 0.2) ? -1.0 : neatm_rng_uniform(&rng) * 10;
            alive += share[i] >= 0;
        }
        if (!alive)
            share[0] = 0.0;
        neat_allocate_offspring(share, n, total, out);
        for (int i = 0; i < n; i++) {
            sum += out[i];
            if (share[i] < 0)
                ck_assert_int_eq(out[i], 0);
        }
        ck_assert_int_eq(sum, total);
    }
    double even[3] = {0, 0, 0};
    int out[3];
    neat_allocate_offspring(even, 3, 7, out);
    ck_assert_int_eq(out[0], 3); /* equal remainders: the lower index first */
    ck_assert_int_eq(out[1], 2);
    ck_assert_int_eq(out[2], 2);
}
END_TEST

/* A task whose fitness depends on the network, so species differ. */
static neatm_eval eval_sum(void *ctx, neatm_network *net, const neatm_genome *g,
                           neatm_trial *trial)
{
    double in[2] = {0.3, 0.9}, out;
    (void)ctx;
    (void)g;
    (void)trial;
    ck_assert_int_eq(neatm_network_activate(net, in, 2, &out, 1), 0);
    neatm_eval e = {out, out, 0};
    return e;
}

START_TEST(population_size_is_exact_and_champions_survive)
{
    neatm_neat_def def = small_def();
    def.population = 97;
    def.stagnation = 1000; /* a stagnant species dies with its champion: not tested here */
    def.add_node = 0.2;
    def.add_link = 0.3;
    neatm_population *pop = neatm_population_create(&def, 123);
    neatm_genome **champs = calloc(200, sizeof *champs);
    double best_ever = 0.0;
    for (int gen = 0; gen < 40; gen++) {
        ck_assert_int_eq(neatm_population_generation(pop), gen);
        ck_assert_int_eq(neatm_population_size(pop), 97);
        int members = 0;
        for (int s = 0; s < neatm_population_species_count(pop); s++) {
            ck_assert_int_gt(neatm_population_species_size(pop, s), 0);
            members += neatm_population_species_size(pop, s);
        }
        ck_assert_int_eq(members, 97);
        neatm_population_evaluate(pop, eval_sum, NULL);
        double best = neatm_population_genome(pop, neatm_population_best_index(pop))->fitness;
        best_ever = best > best_ever ? best : best_ever;
        /* The champion of every species over 5 members must reappear unchanged. */
        int n_champs = 0;
        for (int s = 0; s < neatm_population_species_count(pop); s++) {
            if (neatm_population_species_size(pop, s) <= 5)
                continue;
            int best = -1;
            for (int i = 0; i < 97; i++)
                if (neatm_population_species_of(pop, i) == s &&
                    (best < 0 || neatm_population_genome(pop, i)->fitness >
                                     neatm_population_genome(pop, best)->fitness))
                    best = i;
            champs[n_champs] = neatm_genome_create();
            neatm_genome_copy(champs[n_champs++], neatm_population_genome(pop, best));
        }
        neatm_population_reproduce(pop);
        for (int c = 0; c < n_champs; c++) {
            int found = 0;
            for (int i = 0; i < 97 && !found; i++)
                found = same_genes(champs[c], neatm_population_genome(pop, i));
            ck_assert_msg(found, "generation %d: a species champion was lost", gen);
            neatm_genome_destroy(champs[c]);
        }
    }
    const neatm_genome *champion = neatm_population_champion(pop);
    ck_assert_ptr_nonnull(champion);
    ck_assert_double_eq(champion->fitness, best_ever); /* the best of every generation */
    ck_assert_double_gt(champion->fitness, 0.9);
    free(champs);
    neatm_population_destroy(pop);
}
END_TEST

/* A fitness that never improves: every species stagnates. */
static neatm_eval eval_flat(void *ctx, neatm_network *net, const neatm_genome *g,
                            neatm_trial *trial)
{
    (void)ctx;
    (void)net;
    (void)g;
    neatm_eval e = {1.0 + (trial->genome_index == 0 ? 1.0 : 0.0), 0, 0};
    return e;
}

/* Which species the rule must starve this generation: no better top fitness for `stagnation`
 * generations (counting this one's), and not holding the population's best genome. */
static int must_starve(const neatm_population *pop, int s)
{
    const species *sp = &pop->species[s];
    double top = -INFINITY;
    for (int m = 0; m < sp->n_members; m++)
        if (pop->genomes[sp->members[m]]->fitness > top)
            top = pop->genomes[sp->members[m]]->fitness;
    int last = top > sp->best_fitness ? pop->generation : sp->last_improved;
    return pop->generation - last >= pop->def.stagnation;
}

START_TEST(stagnant_species_die_except_the_best)
{
    neatm_neat_def def = small_def();
    def.population = 60;
    def.stagnation = 5;
    def.compat_threshold = 2.0; /* a few species a generation */
    def.add_link = 0.5;
    def.bias = NEATM_BIAS_FIXED; /* a frozen gene, to tag each species' children with */
    def.interspecies = 0.0;      /* so that every child has parents of one species */
    neatm_population *pop = neatm_population_create(&def, 8);
    int checked = 0;
    for (int gen = 0; gen < 30 && !checked; gen++) {
        neatm_population_evaluate(pop, eval_flat, NULL);
        int n = neatm_population_species_count(pop);
        int best = neatm_population_species_of(pop, neatm_population_best_index(pop));
        int doomed[64], starved = 0;
        ck_assert_int_le(n, 64);
        for (int s = 0; s < n; s++) {
            doomed[s] = s != best && must_starve(pop, s);
            starved += doomed[s];
        }
        /* Wait for a generation with starving species and a stagnant best one. */
        if (starved == 0 || !must_starve(pop, best)) {
            neatm_population_reproduce(pop);
            continue;
        }
        /* Tag every genome with its species in the frozen bias weight (gene 0), which
         * crossover and mutation copy unchanged: the next generation tells whose children it
         * holds. */
        for (int i = 0; i < def.population; i++)
            pop->genomes[i]->weight[0] = 100.0 + neatm_population_species_of(pop, i);
        neatm_population_reproduce(pop);
        int children[64] = {0};
        for (int i = 0; i < def.population; i++) {
            ck_assert(pop->genomes[i]->frozen[0]);
            children[(int)pop->genomes[i]->weight[0] - 100]++;
        }
        for (int s = 0; s < n; s++) {
            if (doomed[s])
                ck_assert_msg(children[s] == 0, "stagnant species %d had %d children", s,
                              children[s]);
            else
                ck_assert_msg(children[s] > 0, "species %d had no children", s);
        }
        checked = 1;
    }
    ck_assert_msg(checked, "no generation with stagnant species and a stagnant best one");
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(weights_stay_within_their_bounds)
{
    /* Start weights U(-2, 2) and perturbations U(-6, 6) overshoot [-1.5, 0.8] often: every
     * weight stays inside, the bounds themselves are reached (clamped, not redrawn), and so
     * is the inside; add-node's in-weight 1 is clamped too. */
    neatm_neat_def def = small_def();
    def.weight_min = -1.5;
    def.weight_max = 0.8;
    neatm_innovations t;
    innovations_init(&t, 4);
    neatm_rng rng = neatm_rng_seeded(12);
    neatm_genome *g = neatm_genome_create();
    int at_min = 0, at_max = 0, inside = 0;
    for (int k = 0; k < 300; k++) {
        neat_start_genome(&def, &t, &rng, g);
        if (k % 2)
            neat_mutate_weights(&def, &rng, g);
        for (int i = 0; i < 5; i++)
            neat_mutate_add_node(&def, &t, &rng, g);
        for (int i = 0; i < 5; i++)
            neat_mutate_add_link(&def, &t, &rng, g);
        for (int c = 0; c < g->n_conns; c++) {
            ck_assert_double_ge(g->weight[c], -1.5);
            ck_assert_double_le(g->weight[c], 0.8);
            at_min += g->weight[c] == -1.5;
            at_max += g->weight[c] == 0.8;
            inside += g->weight[c] > -1.5 && g->weight[c] < 0.8;
        }
    }
    ck_assert_int_gt(at_min, 100);
    ck_assert_int_gt(at_max, 100);
    ck_assert_int_gt(inside, 100);
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

START_TEST(weight_mutation_perturbs_or_replaces)
{
    neatm_neat_def def = small_def();
    def.weight_perturb_dist = neatm_dist_make(NEATM_DIST_UNIFORM, 0.25, 0.25); /* always +0.25 */
    def.weight_init = neatm_dist_make(NEATM_DIST_UNIFORM, 3.0, 3.0);           /* always 3 */
    neatm_genome *g = bare_genome(2, 1);
    neatm_genome_add_conn(g, 0, 0, 3, -1.0, 1, 1); /* frozen: never touched */
    neatm_genome_add_conn(g, 1, 1, 3, 0.5, 1, 0);
    neatm_genome_add_conn(g, 2, 2, 3, 7.9, 1, 0);
    neatm_rng rng = neatm_rng_seeded(3);
    def.weight_perturb = 1.0;
    neat_mutate_weights(&def, &rng, g);
    ck_assert_double_eq(g->weight[0], -1.0);
    ck_assert_double_eq(g->weight[1], 0.75);
    ck_assert_double_eq(g->weight[2], 8.0); /* 8.15, clamped to weight_max */
    def.weight_perturb = 0.0;
    neat_mutate_weights(&def, &rng, g);
    ck_assert_double_eq(g->weight[0], -1.0);
    ck_assert_double_eq(g->weight[1], 3.0);
    ck_assert_double_eq(g->weight[2], 3.0);
    neatm_genome_destroy(g);
}
END_TEST

/* Fitness rises with the genome's index: 1.00, 1.01, ... */
static neatm_eval eval_by_index(void *ctx, neatm_network *net, const neatm_genome *g,
                                neatm_trial *trial)
{
    (void)ctx;
    (void)net;
    (void)g;
    neatm_eval e = {1.0 + 0.01 * trial->genome_index, 0, 0};
    return e;
}

START_TEST(parents_come_from_the_top_of_their_species)
{
    neatm_neat_def def = small_def();
    def.population = 50;
    def.compat_threshold = 1e9; /* one species */
    def.bias = NEATM_BIAS_FIXED;
    neatm_population *pop = neatm_population_create(&def, 21);
    for (int gen = 0; gen < 5; gen++) {
        neatm_population_evaluate(pop, eval_by_index, NULL);
        ck_assert_int_eq(neatm_population_species_count(pop), 1);
        /* Tag each genome with its index in the frozen bias weight, which children copy from
         * their fitter parent: survival_threshold 0.2 lets only the best 10 (40..49) breed. */
        for (int i = 0; i < def.population; i++)
            pop->genomes[i]->weight[0] = i;
        neatm_population_reproduce(pop);
        for (int i = 0; i < def.population; i++)
            ck_assert_double_ge(pop->genomes[i]->weight[0], 40.0);
    }
    neatm_population_destroy(pop);
}
END_TEST


START_TEST(a_population_read_back_writes_the_same_text)
{
    /* Some generations in, species have histories and the random state has moved: reading
     * the text back must keep all of it. */
    neatm_neat_def def = small_def();
    def.compat_threshold = 1.0;
    neatm_population *pop = neatm_population_create(&def, 31);
    for (int gen = 0; gen < 12; gen++) {
        neatm_population_evaluate(pop, eval_sum, NULL);
        neatm_population_reproduce(pop);
    }
    char *text = population_text(pop);
    neatm_status err = {0};
    FILE *in = fmemopen(text, strlen(text), "r");
    neatm_population *back = neat_population_read(&def, in, &err);
    fclose(in);
    ck_assert_msg(back != NULL, "%s", status_text(&err));
    int improved_late = 0;
    for (int s = 0; s < pop->n_species; s++)
        improved_late += pop->species[s].last_improved > 0;
    ck_assert_int_gt(improved_late, 0); /* the history is worth keeping */
    char *again = population_text(back);
    ck_assert_str_eq(again, text);
    free(text);
    free(again);
    neatm_population_destroy(pop);
    neatm_population_destroy(back);
}
END_TEST

START_TEST(add_node_never_splits_a_bias_link)
{
    /* A node fed only by the bias is a constant: the bias link (evolvable here) is never
     * split, so a genome with no other enabled link cannot grow a node. */
    neatm_neat_def def = small_def();
    neatm_innovations t;
    innovations_init(&t, 4);
    neatm_genome *g = bare_genome(2, 1);
    neatm_genome_add_conn(g, 0, 0, 3, 0.5, 1, 0);
    neatm_genome_add_conn(g, 1, 1, 3, 0.5, 0, 0); /* disabled */
    t.next_innov = 2;
    neatm_rng rng = neatm_rng_seeded(6);
    for (int k = 0; k < 50; k++)
        ck_assert_int_eq(neat_mutate_add_node(&def, &t, &rng, g), 0);
    ck_assert_int_eq(g->n_conns, 2);
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

START_TEST(recurrent_add_link_makes_loops_and_cycles)
{
    /* The same mutations with neat.recurrent: loops, links out of outputs and longer cycles
     * all appear, and the genome passes the recurrent check but not the feed-forward one. */
    neatm_neat_def def = small_def();
    def.recurrent = 1;
    neatm_innovations t;
    innovations_init(&t, 4);
    neatm_rng rng = neatm_rng_seeded(9);
    neatm_genome *g = neatm_genome_create();
    neat_start_genome(&def, &t, &rng, g);
    for (int i = 0; i < 300; i++) {
        if (neatm_rng_chance(&rng, 0.3))
            neat_mutate_add_node(&def, &t, &rng, g);
        else
            neat_mutate_add_link(&def, &t, &rng, g);
    }
    int loops = 0, from_outputs = 0, cycles = 0;
    for (int c = 0; c < g->n_conns; c++) {
        loops += g->src[c] == g->dst[c];
        from_outputs += g->node_kind[neatm_genome_find_node(g, g->src[c])] == NEATM_NODE_OUTPUT;
        cycles += g->src[c] != g->dst[c] && neat_creates_cycle(g, g->src[c], g->dst[c]);
    }
    ck_assert_int_gt(loops, 0);
    ck_assert_int_gt(from_outputs, 0);
    ck_assert_int_gt(cycles, 0);
    neatm_status err = {0};
    ck_assert_msg(neat_genome_fits(&def, g, &err) == 0, "%s", status_text(&err));
    def.recurrent = 0;
    ck_assert_int_eq(neat_genome_fits(&def, g, &err), -1);
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

START_TEST(a_recurrent_population_evolves_and_checkpoints)
{
    /* A few generations with cycles: evaluation compiles recurrent networks, and the written
     * population (cycles and all) reads back and goes on the same. */
    neatm_neat_def def = small_def();
    def.recurrent = 1;
    def.population = 30;
    def.add_link = 0.5;
    def.add_node = 0.2;
    neatm_population *pop = neatm_population_create(&def, 5);
    for (int gen = 0; gen < 8; gen++) {
        neatm_population_evaluate(pop, eval_sum, NULL);
        neatm_population_reproduce(pop);
    }
    int loops = 0;
    for (int i = 0; i < neatm_population_size(pop); i++) {
        const neatm_genome *g = neatm_population_genome(pop, i);
        for (int c = 0; c < g->n_conns; c++)
            loops += g->src[c] == g->dst[c];
    }
    ck_assert_int_gt(loops, 0);
    char *text = NULL;
    neatm_status err = {0};
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    ck_assert_int_eq(neat_population_write(pop, f), 0);
    fclose(f);
    f = fmemopen(text, len, "r");
    neatm_population *back = neat_population_read(&def, f, &err);
    fclose(f);
    ck_assert_msg(back != NULL, "%s", status_text(&err));
    neatm_population_destroy(back);
    free(text);
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(add_link_never_starts_at_an_output)
{
    /* With two outputs, output -> output would close no cycle: it must still not be made. */
    neatm_neat_def def = small_def();
    def.n_outputs = 2;
    def.initial_density = 0.0;
    neatm_innovations t;
    innovations_init(&t, 5);
    neatm_rng rng = neatm_rng_seeded(10);
    neatm_genome *g = neatm_genome_create();
    int added = 0;
    for (int k = 0; k < 100; k++) {
        neat_start_genome(&def, &t, &rng, g);
        for (int i = 0; i < 4; i++)
            added += neat_mutate_add_link(&def, &t, &rng, g);
        for (int c = 0; c < g->n_conns; c++) {
            int src = neatm_genome_find_node(g, g->src[c]);
            ck_assert_int_ne(g->node_kind[src], NEATM_NODE_OUTPUT);
        }
    }
    ck_assert_int_gt(added, 300);
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

START_TEST(a_structural_mutation_leaves_the_weights)
{
    /* NEAT tries a new node with the weights that made its parent good: an add-node, even
     * with weight mutation certain, changes no weight of the old genes. */
    neatm_neat_def def = small_def();
    def.add_node = 1.0;
    def.weight_mutation = 1.0;
    neatm_innovations t;
    innovations_init(&t, 4);
    neatm_rng rng = neatm_rng_seeded(14);
    neatm_genome *g = neatm_genome_create(), *before = neatm_genome_create();
    int grown = 0;
    for (int k = 0; k < 100; k++) {
        neat_start_genome(&def, &t, &rng, g);
        neatm_genome_copy(before, g);
        neat_mutate(&def, &t, &rng, g);
        if (g->n_conns == before->n_conns)
            continue; /* no link was picked to split: then the weights may mutate */
        grown++;
        for (int i = 0; i < before->n_conns; i++) {
            int c = 0;
            while (g->innov[c] != before->innov[i])
                c++;
            ck_assert_double_eq(g->weight[c], before->weight[i]);
        }
    }
    ck_assert_int_gt(grown, 50);
    neatm_genome_destroy(g);
    neatm_genome_destroy(before);
    innovations_free(&t);
}
END_TEST

START_TEST(fixed_bias_is_never_mutated)
{
    neatm_neat_def def = small_def();
    def.bias = NEATM_BIAS_FIXED;
    def.bias_weight = -1.0;
    def.add_node = 0.5;
    def.add_link = 0.5;
    def.remove_link = 0.2;
    neatm_population *pop = neatm_population_create(&def, 77);
    for (int gen = 0; gen < 20; gen++) {
        neatm_population_evaluate(pop, eval_sum, NULL);
        neatm_population_reproduce(pop);
    }
    for (int i = 0; i < neatm_population_size(pop); i++) {
        const neatm_genome *g = neatm_population_genome(pop, i);
        int bias_links = 0;
        for (int c = 0; c < g->n_conns; c++) {
            if (g->src[c] != 0)
                continue;
            bias_links++;
            ck_assert(g->frozen[c]);
            ck_assert_double_eq(g->weight[c], -1.0);
            ck_assert(g->enabled[c]);
            ck_assert_int_eq(g->dst[c], 3); /* only to the output */
        }
        ck_assert_int_eq(bias_links, 1);
    }
    neatm_population_destroy(pop);
}
END_TEST

/* What a mutation changed between parent and child: the network's structure (its nodes, its
 * genes by innovation, their enabled flags), the weights of the genes both have. */
enum { CHANGED_STRUCTURE = 1, CHANGED_WEIGHTS = 2 };

static int changes(const neatm_genome *parent, const neatm_genome *child)
{
    int kinds = 0;
    if (parent->n_nodes != child->n_nodes || parent->n_conns != child->n_conns)
        kinds |= CHANGED_STRUCTURE;
    for (int i = 0; i < parent->n_conns; i++) {
        int c = 0;
        while (c < child->n_conns && child->innov[c] != parent->innov[i])
            c++;
        if (c == child->n_conns || child->enabled[c] != parent->enabled[i]) {
            kinds |= CHANGED_STRUCTURE;
            continue;
        }
        if (child->weight[c] != parent->weight[i])
            kinds |= CHANGED_WEIGHTS;
    }
    return kinds;
}

/* A genome with some structure to mutate: 4 inputs, 2 outputs, a few splits. */
static neatm_neat_def grown_def(void)
{
    neatm_neat_def def = small_def();
    def.n_inputs = 4;
    def.n_outputs = 2;
    def.weight_min = -1.0;
    def.weight_max = 1.0;
    def.weight_init = neatm_dist_make(NEATM_DIST_UNIFORM, -1.0, 1.0);
    return def;
}

static void grow(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                 neatm_genome *g)
{
    neat_start_genome(def, t, rng, g);
    for (int i = 0; i < 3; i++)
        neat_mutate_add_node(def, t, rng, g);
}

START_TEST(one_operator_changes_one_kind_and_follows_the_rates)
{
    /* Each mutation operator of the one-operator scheme changes only its own kind of gene,
     * and 20000 draws follow the rates: a chi-square below 30 with 4 degrees of freedom (a
     * chance of 5e-6 for a right draw; the seed is fixed, so it never flakes), and an
     * operator at rate 0 never happens. */
    neatm_neat_def def = grown_def();
    def.variation = NEATM_VARIATION_ONE_OPERATOR;
    double rates[NEAT_MAX_OPS];
    def.rate_crossover = 0.3;
    def.rate_weights = 0.4;
    def.rate_add_node = 0.2;
    def.rate_add_link = 0.0;
    def.rate_remove_link = 0.1;
    int n = neat_operator_rates(&def, rates);
    ck_assert_int_eq(n, NEAT_N_CORE_OPS); /* no body, no body operators */
    neatm_innovations t;
    innovations_init(&t, 7);
    neatm_rng rng = neatm_rng_seeded(21);
    neatm_genome *parent = neatm_genome_create(), *child = neatm_genome_create();
    enum { DRAWS = 20000 };
    int count[NEAT_MAX_OPS] = {0}, changed[NEAT_MAX_OPS] = {0};
    for (int k = 0; k < DRAWS; k++) {
        if (k % 100 == 0)
            grow(&def, &t, &rng, parent);
        int op = neat_draw_operator(&rng, rates, n);
        count[op]++;
        if (op == NEAT_OP_CROSSOVER)
            continue;
        neatm_genome_copy(child, parent);
        neat_apply_operator(&def, &t, &rng, child, op);
        int kinds = changes(parent, child);
        int own = op == NEAT_OP_WEIGHTS ? CHANGED_WEIGHTS : CHANGED_STRUCTURE;
        ck_assert_msg((kinds & ~own) == 0, "operator %d changed kinds %d", op, kinds);
        changed[op] += kinds == own;
    }
    ck_assert_int_eq(count[NEAT_OP_ADD_LINK], 0);
    double chi2 = 0.0;
    for (int op = 0; op < n; op++) {
        double expected = DRAWS * rates[op]; /* the rates sum to 1 here */
        if (expected > 0)
            chi2 += (count[op] - expected) * (count[op] - expected) / expected;
    }
    ck_assert_msg(chi2 < 30.0, "chi-square %g: the draws do not follow the rates", chi2);
    /* And they do change something, nearly always. */
    ck_assert_int_gt(changed[NEAT_OP_WEIGHTS], count[NEAT_OP_WEIGHTS] * 9 / 10);
    ck_assert_int_gt(changed[NEAT_OP_ADD_NODE], count[NEAT_OP_ADD_NODE] * 9 / 10);
    ck_assert_int_gt(changed[NEAT_OP_REMOVE_LINK], count[NEAT_OP_REMOVE_LINK] * 9 / 10);
    neatm_genome_destroy(parent);
    neatm_genome_destroy(child);
    innovations_free(&t);
}
END_TEST

START_TEST(the_weight_operator_changes_one_to_three_links_or_a_share)
{
    /* The authors' weight operator: 1, 2 or 3 links, or a share of them (at least one), each
     * perturbed by a small Gaussian or redrawn; never a fixed bias link, always clamped. With
     * 40 links and weight_proportion 0.5, the share rows change about 20. */
    neatm_neat_def def = grown_def();
    def.n_inputs = 19;
    def.bias = NEATM_BIAS_FIXED;
    def.weight_proportion = 0.5;
    neatm_innovations t;
    innovations_init(&t, 22);
    neatm_rng rng = neatm_rng_seeded(8);
    neatm_genome *parent = neatm_genome_create(), *child = neatm_genome_create();
    neat_start_genome(&def, &t, &rng, parent);
    int by_count[41] = {0};
    for (int k = 0; k < 4000; k++) {
        neatm_genome_copy(child, parent);
        ck_assert(neat_mutate_weights_one_operator(&def, &rng, child));
        int n = 0;
        for (int c = 0; c < child->n_conns; c++) {
            ck_assert_double_ge(child->weight[c], -1.0);
            ck_assert_double_le(child->weight[c], 1.0);
            if (child->frozen[c])
                ck_assert_double_eq(child->weight[c], parent->weight[c]);
            n += child->weight[c] != parent->weight[c];
        }
        ck_assert_int_le(n, 40);
        by_count[n]++;
    }
    /* Rows of 1, 2, 3 links: 0.255 each (a redraw may hit no change, never in practice);
     * the share rows 0.235: about 20 links (0.1125 of them at the 0.5 share). */
    for (int n = 1; n <= 3; n++)
        ck_assert_int_gt(by_count[n], 800);
    int many = 0;
    for (int n = 10; n <= 30; n++)
        many += by_count[n];
    ck_assert_int_gt(many, 300);
    ck_assert_int_eq(by_count[0], 0);
    neatm_genome_destroy(parent);
    neatm_genome_destroy(child);
    innovations_free(&t);
}
END_TEST

START_TEST(one_operator_crossover_children_are_not_mutated)
{
    /* With only crossover (and no elitism), no generation makes a new gene or a new weight:
     * every child's genes are its fitter parent's, each weight one of its parents'. */
    neatm_neat_def def = small_def();
    def.population = 60;
    def.elitism_min_size = 1000;
    def.variation = NEATM_VARIATION_ONE_OPERATOR;
    def.rate_crossover = 1.0;
    def.rate_weights = def.rate_add_node = def.rate_add_link = def.rate_remove_link = 0.0;
    neatm_population *pop = neatm_population_create(&def, 9);
    int64_t next_innov = pop->innovations.next_innov;
    neatm_genome **before = malloc((size_t)def.population * sizeof *before);
    for (int i = 0; i < def.population; i++)
        before[i] = neatm_genome_create();
    for (int gen = 0; gen < 5; gen++) {
        neatm_population_evaluate(pop, eval_sum, NULL);
        for (int i = 0; i < def.population; i++)
            neatm_genome_copy(before[i], neatm_population_genome(pop, i));
        neatm_population_reproduce(pop);
        for (int i = 0; i < def.population; i++) {
            const neatm_genome *g = neatm_population_genome(pop, i);
            for (int c = 0; c < g->n_conns; c++) {
                int seen = 0;
                for (int j = 0; j < def.population && !seen; j++)
                    for (int d = 0; d < before[j]->n_conns && !seen; d++)
                        seen = before[j]->innov[d] == g->innov[c] &&
                               before[j]->weight[d] == g->weight[c];
                ck_assert_msg(seen, "a crossover child has a weight no parent had");
            }
        }
    }
    ck_assert_int_eq(pop->innovations.next_innov, next_innov);
    for (int i = 0; i < def.population; i++)
        neatm_genome_destroy(before[i]);
    free(before);
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(one_operator_rates_at_zero_never_happen)
{
    /* Through the population: with only the weight operator, 20 generations add no node and
     * no link, and the weights move; with every rate 0 the def is refused, naming why. */
    neatm_neat_def def = small_def();
    def.variation = NEATM_VARIATION_ONE_OPERATOR;
    def.rate_crossover = def.rate_add_node = def.rate_add_link = def.rate_remove_link = 0.0;
    def.rate_weights = 1.0;
    neatm_population *pop = neatm_population_create(&def, 4);
    int64_t next_innov = pop->innovations.next_innov;
    neatm_genome *first = neatm_genome_create();
    neatm_genome_copy(first, neatm_population_genome(pop, 0));
    for (int gen = 0; gen < 20; gen++) {
        neatm_population_evaluate(pop, eval_sum, NULL);
        neatm_population_reproduce(pop);
    }
    int moved = 0;
    for (int i = 0; i < neatm_population_size(pop); i++) {
        const neatm_genome *g = neatm_population_genome(pop, i);
        ck_assert_int_eq(g->n_nodes, first->n_nodes);
        ck_assert_int_eq(g->n_conns, first->n_conns);
        moved += changes(first, g) == CHANGED_WEIGHTS;
    }
    ck_assert_int_eq(pop->innovations.next_innov, next_innov);
    ck_assert_int_gt(moved, neatm_population_size(pop) / 2);
    neatm_population_destroy(pop);
    neatm_genome_destroy(first);

    neatm_status err = {0};
    def.rate_weights = 0.0;
    ck_assert_ptr_null(neatm_population_create(&def, 4));
    ck_assert_int_eq(neatm_neat_def_check(&def, &err), -1);
    ck_assert_msg(strstr(status_text(&err), "one_operator") && strstr(status_text(&err), "rate"),
                  "%s", status_text(&err));
    def.variation = NEATM_VARIATION_INDEPENDENT; /* the rates matter only to one_operator */
    ck_assert_int_eq(neatm_neat_def_check(&def, &err), 0);
}
END_TEST

START_TEST(weight_scope_gene_mutates_about_p_of_the_weights)
{
    /* Paper II-B: each weight of each child with p weight_mutation (0.1), a structural change
     * or not: of 20400 weights about 2040 change (sd 43; 10%% +- 1.5%%), and children get a
     * part of their weights changed. Scope child changes all or none, none after a split. */
    neatm_neat_def def = small_def();
    def.n_inputs = 50;
    def.n_outputs = 2;
    def.weight_mutation = 0.1;
    def.add_node = def.add_link = def.remove_link = 0.0;
    def.weight_mutation_scope = NEATM_WEIGHT_SCOPE_GENE;
    neatm_innovations t;
    innovations_init(&t, 53);
    neatm_rng rng = neatm_rng_seeded(30);
    neatm_genome *parent = neatm_genome_create(), *child = neatm_genome_create();
    neat_start_genome(&def, &t, &rng, parent);
    ck_assert_int_eq(parent->n_conns, 102);
    int total = 0, partial = 0;
    for (int k = 0; k < 200; k++) {
        neatm_genome_copy(child, parent);
        neat_mutate(&def, &t, &rng, child);
        int n = 0;
        for (int c = 0; c < child->n_conns; c++)
            n += child->weight[c] != parent->weight[c];
        total += n;
        partial += n > 0 && n < child->n_conns;
    }
    ck_assert_int_gt(total, 1734);
    ck_assert_int_lt(total, 2346);
    ck_assert_int_gt(partial, 190);
    /* After a split, gene scope still mutates the old weights. */
    def.add_node = 1.0;
    int after_split = 0;
    for (int k = 0; k < 50; k++) {
        neatm_genome_copy(child, parent);
        neat_mutate(&def, &t, &rng, child);
        after_split += (changes(parent, child) & CHANGED_WEIGHTS) != 0;
    }
    ck_assert_int_gt(after_split, 40);
    /* Scope child: every weight or none. */
    def.add_node = 0.0;
    def.weight_mutation_scope = NEATM_WEIGHT_SCOPE_CHILD;
    for (int k = 0; k < 200; k++) {
        neatm_genome_copy(child, parent);
        neat_mutate(&def, &t, &rng, child);
        int n = 0;
        for (int c = 0; c < child->n_conns; c++)
            n += child->weight[c] != parent->weight[c];
        ck_assert_msg(n == 0 || n > 95, "scope child changed %d of 102 weights", n);
    }
    neatm_genome_destroy(parent);
    neatm_genome_destroy(child);
    innovations_free(&t);
}
END_TEST

/* One bad field per case, and a word of what the check must say about it. */
static const char *break_def(neatm_neat_def *def, int how)
{
    switch (how) {
    case 0: def->population = 0; return "population";
    case 1: def->population = -3; return "population";
    case 2: def->n_inputs = 0; return "inputs";
    case 3: def->n_outputs = 0; return "outputs";
    case 4: def->add_node = 1.5; return "add_node";
    case 5: def->mate_only = NAN; return "mate_only";
    case 6: def->slope = INFINITY; return "slope";
    case 7: def->weight_init.b = NAN; return "weight_init";
    case 8: def->weight_min = 3.0; def->weight_max = 2.0; return "weight_min";
    case 9: def->trials = -1; return "trials";
    case 10: def->population = 100000; def->trials = 100000; return "fit in an int";
    case 11:
        def->morph.mode = NEATM_MORPH_EVOLVE;
        def->morph.start_sensors[0] = NEATM_MAX_SENSOR_GENES + 1;
        def->morph.max_sensors = NEATM_MAX_SENSOR_GENES + 1;
        return "start sensors";
    case 12: def->morph.mode = NEATM_MORPH_EVOLVE; def->morph.add_ir = -0.1; return "add_ir";
    case 13: def->morph.mode = NEATM_MORPH_FIXED; def->morph.fixed.n_sensors = 0; return "fixed body";
    case 14: def->variation = (neatm_variation)7; return "variation";
    case 15: def->weight_mutation_scope = (neatm_weight_scope)2; return "weight_mutation_scope";
    case 16: def->rate_add_node = -0.5; return "rate_add_node";
    case 17: def->weight_proportion = NAN; return "weight_proportion";
    case 18:
        def->morph.mode = NEATM_MORPH_EVOLVE;
        def->morph.remove_sensor = (neatm_remove_sensor)5;
        return "remove_sensor";
    case 19: def->morph.mode = NEATM_MORPH_EVOLVE; def->morph.rate_number = 2.0; return "rate_number";
    default: return NULL;
    }
}

START_TEST(a_bad_def_makes_no_population_and_says_why)
{
    neatm_status err = {0};
    neatm_neat_def def = small_def();
    ck_assert_msg(neatm_neat_def_check(&def, &err) == 0, "%s", status_text(&err));
    for (int how = 0;; how++) {
        def = small_def();
        const char *says = break_def(&def, how);
        if (!says)
            break;
        ck_assert_msg(neatm_population_create(&def, 1) == NULL, "case %d made one", how);
        err = (neatm_status){0};
        ck_assert_int_eq(neatm_neat_def_check(&def, &err), -1);
        ck_assert_msg(strstr(status_text(&err), says) != NULL, "case %d: '%s' does not say '%s'",
                      how, status_text(&err),
                      says);
    }
    /* A population of one is still a population. */
    def = small_def();
    def.population = 1;
    neatm_population *pop = neatm_population_create(&def, 1);
    ck_assert_ptr_nonnull(pop);
    neatm_population_evaluate(pop, eval_sum, NULL);
    neatm_population_reproduce(pop);
    ck_assert_int_eq(neatm_population_size(pop), 1);
    neatm_population_destroy(pop);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("neat");
    TCase *tc = tcase_create("neat");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, innovations_are_shared_within_a_generation);
    tcase_add_test(tc, counters_at_their_end_skip_the_mutation);
    tcase_add_test(tc, a_bad_def_makes_no_population_and_says_why);
    tcase_add_test(tc, add_node_splits_with_weights_one_and_old);
    tcase_add_test(tc, add_link_never_makes_a_cycle);
    tcase_add_test(tc, recurrent_add_link_makes_loops_and_cycles);
    tcase_add_test(tc, a_recurrent_population_evolves_and_checkpoints);
    tcase_add_test(tc, crossover_aligns_by_innovation);
    tcase_add_test(tc, compatibility_matches_hand_computation);
    tcase_add_test(tc, offspring_allocation_is_exact);
    tcase_add_test(tc, population_size_is_exact_and_champions_survive);
    tcase_add_test(tc, stagnant_species_die_except_the_best);
    tcase_add_test(tc, weights_stay_within_their_bounds);
    tcase_add_test(tc, weight_mutation_perturbs_or_replaces);
    tcase_add_test(tc, parents_come_from_the_top_of_their_species);
    tcase_add_test(tc, a_population_read_back_writes_the_same_text);
    tcase_add_test(tc, add_node_never_splits_a_bias_link);
    tcase_add_test(tc, add_link_never_starts_at_an_output);
    tcase_add_test(tc, a_structural_mutation_leaves_the_weights);
    tcase_add_test(tc, fixed_bias_is_never_mutated);
    tcase_add_test(tc, one_operator_changes_one_kind_and_follows_the_rates);
    tcase_add_test(tc, the_weight_operator_changes_one_to_three_links_or_a_share);
    tcase_add_test(tc, one_operator_crossover_children_are_not_mutated);
    tcase_add_test(tc, one_operator_rates_at_zero_never_happen);
    tcase_add_test(tc, weight_scope_gene_mutates_about_p_of_the_weights);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
