/* The NEAT generational loop: evaluation, speciation, fitness sharing, reproduction. */
#include "neat_internal.h"
#include "neat_eval.h"
#include "neat_extension.h"
#include "util.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

neatm_neat_def neatm_default_neat_def(void)
{
    neatm_neat_def d;
    memset(&d, 0, sizeof d);
    d.n_inputs = 2;
    d.n_outputs = 1;
    d.population = 150;
    d.trials = 1;
    d.bias = NEATM_BIAS_EVOLVABLE;
    d.bias_weight = -1.0;
    d.initial_density = 1.0;
    d.weight_init = neatm_dist_make(NEATM_DIST_UNIFORM, -2.0, 2.0);
    d.weight_min = -8.0;
    d.weight_max = 8.0;
    d.c1 = 1.0;
    d.c2 = 1.0;
    d.c3 = 0.4;
    d.compat_threshold = 3.0;
    d.normalize = NEATM_NORMALIZE_NEAT;
    d.normalize_min_genes = 20;
    d.stagnation = 15;
    d.elitism_min_size = 5;
    d.survival_threshold = 0.2;
    d.weight_mutation = 0.8;
    d.weight_perturb = 0.9;
    d.weight_perturb_dist = neatm_dist_make(NEATM_DIST_UNIFORM, -6.0, 6.0);
    d.disable_inherit = 0.75;
    d.mutation_only = 0.25;
    d.mate_only = 0.2;
    d.interspecies = 0.001;
    d.add_node = 0.03;
    d.add_link = 0.05;
    d.remove_link = 0.0;
    d.weight_mutation_scope = NEATM_WEIGHT_SCOPE_CHILD;
    d.variation = NEATM_VARIATION_INDEPENDENT;
    /* The authors' NEAT rates (NEATUtil.java:77-81; docs/model.md 6.21). */
    d.rate_crossover = 0.5;
    d.rate_weights = 0.493;
    d.rate_add_node = 0.001;
    d.rate_add_link = 0.005;
    d.rate_remove_link = 0.001;
    d.weight_proportion = 0.02;
    d.slope = 4.9;
    d.morph = neatm_default_morph_def();
    d.weights_after_failed_structure = 1;
    d.bias_value = 1.0;
    d.split_old_below = 15;
    d.compat_adjust = 0.3;
    d.reevaluate_elites = 1;
    return d;
}

double neatm_compatibility(const neatm_neat_def *def, const neatm_genome *a,
                           const neatm_genome *b)
{
    int i = 0, j = 0, matching = 0, disjoint = 0, excess = 0;
    double weight_diff = 0.0;
    while (i < a->n_conns && j < b->n_conns) {
        if (a->innov[i] == b->innov[j]) {
            weight_diff += fabs(a->weight[i] - b->weight[j]);
            matching++;
            i++;
            j++;
        } else if (a->innov[i] < b->innov[j]) {
            disjoint++;
            i++;
        } else {
            disjoint++;
            j++;
        }
    }
    excess = (a->n_conns - i) + (b->n_conns - j);
    int larger = a->n_conns > b->n_conns ? a->n_conns : b->n_conns;
    double n = 1.0;
    if (def->normalize == NEATM_NORMALIZE_NEAT && larger >= def->normalize_min_genes)
        n = (double)larger;
    double w = matching ? weight_diff / matching : 0.0;
    double delta = def->c1 * excess / n + def->c2 * disjoint / n + def->c3 * w;
    return delta + neat_extensions_distance(def, a, b); /* NEAT-M: paper equation (1) */
}

static species *add_species(neatm_population *pop, const neatm_genome *representative)
{
    if (pop->n_species == pop->cap_species) {
        pop->cap_species = pop->cap_species ? 2 * pop->cap_species : 16;
        pop->species = neatm_xrealloc(pop->species, (size_t)pop->cap_species * sizeof(species));
    }
    species *s = &pop->species[pop->n_species++];
    memset(s, 0, sizeof *s);
    /* Species ids only label species: at the end of their range they repeat, never overflow. */
    s->id = pop->next_species_id;
    if (pop->next_species_id < INT_MAX)
        pop->next_species_id++;
    s->representative = neatm_genome_create();
    neatm_genome_copy(s->representative, representative);
    s->best_fitness = -INFINITY;
    s->last_improved = pop->generation;
    return s;
}

static void add_member(species *s, int genome)
{
    if (s->n_members == s->cap_members) {
        s->cap_members = s->cap_members ? 2 * s->cap_members : 16;
        s->members = neatm_xrealloc(s->members, (size_t)s->cap_members * sizeof *s->members);
    }
    s->members[s->n_members++] = genome;
}

static void free_species(species *s)
{
    neatm_genome_destroy(s->representative);
    free(s->members);
}

/* Assign each genome to the first species whose representative (from the previous
 * generation) is within the threshold; drop species left empty; pick new representatives. */
static void speciate(neatm_population *pop)
{
    for (int s = 0; s < pop->n_species; s++)
        pop->species[s].n_members = 0;
    for (int i = 0; i < pop->size; i++) {
        const neatm_genome *g = pop->genomes[i];
        int found = -1;
        for (int s = 0; s < pop->n_species && found < 0; s++)
            if (neatm_compatibility(&pop->def, g, pop->species[s].representative) <
                pop->compat_threshold)
                found = s;
        if (found < 0) {
            add_species(pop, g);
            found = pop->n_species - 1;
        }
        add_member(&pop->species[found], i);
        pop->species_of[i] = found;
    }
    int kept = 0;
    for (int s = 0; s < pop->n_species; s++) {
        species *sp = &pop->species[s];
        if (sp->n_members == 0) {
            free_species(sp);
            continue;
        }
        /* NEAT's code keeps the representative its species had (its last champion, set in
         * reproduce, or its founder) and draws nothing. */
        if (!pop->def.representative_champion) {
            int pick = sp->members[neatm_rng_below(&pop->rng, (uint32_t)sp->n_members)];
            neatm_genome_copy(sp->representative, pop->genomes[pick]);
        }
        pop->species[kept++] = *sp;
    }
    pop->n_species = kept;
    for (int s = 0; s < pop->n_species; s++)
        for (int m = 0; m < pop->species[s].n_members; m++)
            pop->species_of[pop->species[s].members[m]] = s;
}

/* Limits that keep every size a population computes (genomes x trials, node ids) in an int. */
#define MAX_POPULATION 1000000
#define MAX_TRIALS 1000000
#define MAX_THREADS 4096
#define MAX_NETWORK_ENDS 1000000

int neat_check_probabilities(const neat_named_value *p, int n, neatm_status *status)
{
    for (int i = 0; i < n; i++)
        if (!(p[i].value >= 0.0 && p[i].value <= 1.0))
            return neatm_error(status, "%s (%g) must be a probability in [0, 1]",
                               p[i].name, p[i].value);
    return 0;
}

int neat_check_finite(const neat_named_value *v, int n, neatm_status *status)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i].value))
            return neatm_error(status, "%s must be a finite number", v[i].name);
    return 0;
}

#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* One-operator variation draws by the rates: some must be above 0. */
static int check_operator_rates(const neatm_neat_def *def, neatm_status *status)
{
    if (def->variation != NEATM_VARIATION_ONE_OPERATOR)
        return 0;
    double rates[NEAT_MAX_OPS], sum = 0.0;
    int n = neat_operator_rates(def, rates);
    for (int k = 0; k < n; k++)
        sum += rates[k];
    if (!(sum > 0.0))
        return neatm_error(status, "variation one_operator needs an operator rate above "
                                          "0 (rate_crossover, rate_weights, ...): all are 0");
    return 0;
}

int neatm_neat_def_check(const neatm_neat_def *def, neatm_status *status)
{
    if (def->population < 1 || def->population > MAX_POPULATION)
        return neatm_error(status, "population (%d) must be 1 to %d", def->population,
                           MAX_POPULATION);
    if (def->threads < 0 || def->threads > MAX_THREADS)
        return neatm_error(status, "threads (%d) must be 0 (every core) to %d",
                           def->threads, MAX_THREADS);
    if (def->trials < 0 || def->trials > MAX_TRIALS)
        return neatm_error(status, "trials (%d) must be 0 (one) to %d", def->trials,
                           MAX_TRIALS);
    if ((long long)def->population * (def->trials ? def->trials : 1) > INT_MAX)
        return neatm_error(status, "population x trials must fit in an int");
    /* With an extension that decides the inputs (a body), any count of them. */
    if ((neat_extensions_inputs(def) == 0 &&
         (def->n_inputs < 1 || def->n_inputs > MAX_NETWORK_ENDS)) ||
        def->n_outputs < 1 || def->n_outputs > MAX_NETWORK_ENDS)
        return neatm_error(status, "inputs (%d) and outputs (%d) must be 1 to %d",
                           def->n_inputs, def->n_outputs, MAX_NETWORK_ENDS);
    if (def->bias != NEATM_BIAS_EVOLVABLE && def->bias != NEATM_BIAS_FIXED)
        return neatm_error(status, "unknown bias mode %d", (int)def->bias);
    if (def->normalize != NEATM_NORMALIZE_NEAT && def->normalize != NEATM_NORMALIZE_NONE)
        return neatm_error(status, "unknown normalize mode %d", (int)def->normalize);
    if (def->variation != NEATM_VARIATION_INDEPENDENT &&
        def->variation != NEATM_VARIATION_ONE_OPERATOR)
        return neatm_error(status, "unknown variation %d", (int)def->variation);
    if (def->solution_candidate != NEATM_CANDIDATE_BEST &&
        def->solution_candidate != NEATM_CANDIDATE_SPECIES)
        return neatm_error(status, "unknown solution_candidate %d",
                           (int)def->solution_candidate);
    if (def->weight_mutation_scope != NEATM_WEIGHT_SCOPE_CHILD &&
        def->weight_mutation_scope != NEATM_WEIGHT_SCOPE_GENE)
        return neatm_error(status, "unknown weight_mutation_scope %d",
                           (int)def->weight_mutation_scope);
    neat_named_value p[] = {{"initial_density", def->initial_density},
                       {"survival_threshold", def->survival_threshold},
                       {"weight_mutation", def->weight_mutation},
                       {"weight_perturb", def->weight_perturb},
                       {"disable_inherit", def->disable_inherit},
                       {"mutation_only", def->mutation_only},
                       {"mate_only", def->mate_only},
                       {"interspecies", def->interspecies},
                       {"add_node", def->add_node},
                       {"add_link", def->add_link},
                       {"remove_link", def->remove_link},
                       {"rate_crossover", def->rate_crossover},
                       {"rate_weights", def->rate_weights},
                       {"rate_add_node", def->rate_add_node},
                       {"rate_add_link", def->rate_add_link},
                       {"rate_remove_link", def->rate_remove_link},
                       {"weight_proportion", def->weight_proportion},
                       {"crossover_average", def->crossover_average},
                       {"elite_share", def->elite_share}};
    neat_named_value v[] = {{"bias_weight", def->bias_weight},
                       {"weight_init", def->weight_init.a},
                       {"weight_init", def->weight_init.b},
                       {"weight_min", def->weight_min},
                       {"weight_max", def->weight_max},
                       {"c1", def->c1}, {"c2", def->c2}, {"c3", def->c3},
                       {"compat_threshold", def->compat_threshold},
                       {"weight_perturb_dist", def->weight_perturb_dist.a},
                       {"weight_perturb_dist", def->weight_perturb_dist.b},
                       {"slope", def->slope},
                       {"bias_value", def->bias_value},
                       {"compat_adjust", def->compat_adjust}};
    if (neat_check_probabilities(p, COUNT(p), status) ||
        neat_check_finite(v, COUNT(v), status))
        return -1;
    if (def->elite_share >= 1.0) /* every member passed on: the species would never change */
        return neatm_error(status, "elite_share (%g) must be below 1", def->elite_share);
    if (def->weight_min > def->weight_max)
        return neatm_error(status, "weight_min (%g) must not exceed weight_max (%g)",
                           def->weight_min, def->weight_max);
    if (neat_extensions_check_def(def, status))
        return -1;
    return check_operator_rates(def, status);
}

neatm_population *neatm_population_create(const neatm_neat_def *def, uint64_t seed)
{
    if (neatm_neat_def_check(def, NULL))
        return NULL;
    neatm_population *pop = neatm_xcalloc(1, sizeof *pop);
    pop->def = *def;
    if (neat_extensions_inputs(def) > 0)
        pop->def.n_inputs = neat_extensions_inputs(def);
    def = &pop->def;
    pop->seed = seed;
    pop->rng = neatm_rng_derive(seed, 0x6E656174ull /* "neat" */, 0, 0);
    pop->size = def->population;
    pop->genomes = neatm_xcalloc((size_t)pop->size, sizeof *pop->genomes);
    pop->next = neatm_xcalloc((size_t)pop->size, sizeof *pop->next);
    pop->species_of = neatm_xcalloc((size_t)pop->size, sizeof *pop->species_of);
    pop->kept = neatm_xcalloc((size_t)pop->size, sizeof *pop->kept);
    pop->kept_next = neatm_xcalloc((size_t)pop->size, sizeof *pop->kept_next);
    innovations_init(&pop->innovations, def->n_inputs + def->n_outputs + 1);
    pop->innovations.next_ext_gene = def->n_inputs; /* past the start genes' ids */
    for (int i = 0; i < pop->size; i++) {
        pop->genomes[i] = neatm_genome_create();
        pop->next[i] = neatm_genome_create();
        neat_start_genome(def, &pop->innovations, &pop->rng, pop->genomes[i]);
        neat_extensions_start(def, &pop->rng, pop->genomes[i]);
    }
    pop->champion = neatm_genome_create();
    pop->compat_threshold = def->compat_threshold;
    speciate(pop);
    return pop;
}

void neatm_population_destroy(neatm_population *pop)
{
    if (!pop)
        return;
    for (int i = 0; i < pop->size; i++) {
        neatm_genome_destroy(pop->genomes[i]);
        neatm_genome_destroy(pop->next[i]);
    }
    for (int s = 0; s < pop->n_species; s++)
        free_species(&pop->species[s]);
    free(pop->species);
    free(pop->genomes);
    free(pop->next);
    free(pop->species_of);
    free(pop->kept);
    free(pop->kept_next);
    innovations_free(&pop->innovations);
    neatm_genome_destroy(pop->champion);
    free(pop);
}

/* One generation's evaluation: job k is trial k % trials of genome index[k / trials], the
 * genomes to evaluate in index order. */
typedef struct evaluation {
    neatm_population *pop;
    neatm_evaluate_fn fn;
    void *ctx;
    int trials;
    const int *index;
    neatm_eval *results;
    double *values;              /* NEATM_TASK_VALUES per job: the task's own measures */
} evaluation;

/* Every (genome, trial) is an independent job writing its own slot, with its own random
 * stream; the slots are combined afterwards in job order, so threads never change a bit. */
static void evaluate_job(void *ctx, int k)
{
    const evaluation *e = ctx;
    const neatm_population *pop = e->pop;
    int gi = e->index[k / e->trials];
    neatm_trial trial;
    trial.run_seed = pop->seed;
    trial.generation = pop->generation;
    trial.genome_index = gi;
    trial.trial = k % e->trials;
    trial.rng = neatm_rng_derive(pop->seed, (uint64_t)pop->generation, (uint64_t)gi,
                                 (uint64_t)trial.trial + 1);
    memset(trial.values, 0, sizeof trial.values);
    neatm_network *net = neatm_network_compile_for(&pop->def, pop->genomes[gi]);
    e->results[k] = e->fn(e->ctx, net, pop->genomes[gi], &trial);
    memcpy(e->values + (size_t)k * NEATM_TASK_VALUES, trial.values, sizeof trial.values);
    neatm_network_destroy(net);
}

void neatm_population_evaluate(neatm_population *pop, neatm_evaluate_fn fn, void *ctx)
{
    int trials = pop->def.trials > 0 ? pop->def.trials : 1;
    /* Elites that keep their evaluation are not evaluated again (docs/model.md 6.12). */
    int *index = neatm_xmalloc((size_t)pop->size * sizeof *index);
    int n = 0;
    for (int i = 0; i < pop->size; i++)
        if (!pop->kept[i])
            index[n++] = i;
    int total = n * trials;
    size_t slots = (size_t)(total ? total : 1);
    neatm_eval *results = neatm_xmalloc(slots * sizeof *results);
    double *values = neatm_xmalloc(slots * NEATM_TASK_VALUES * sizeof *values);
    evaluation e = {pop, fn, ctx, trials, index, results, values};
    eval_jobs jobs = {total, evaluate_job, &e, 2,
                      {{results, sizeof *results}, {values, NEATM_TASK_VALUES * sizeof *values}}};
    if (total > 0)
        eval_backend_for(pop->def.threads)->run(&jobs, pop->def.threads);

    for (int k = 0; k < n; k++) {
        neatm_genome *g = pop->genomes[index[k]];
        double fitness = 0.0, score = 0.0;
        int solved = 1;
        for (int t = 0; t < trials; t++) {
            fitness += results[k * trials + t].fitness;
            score += results[k * trials + t].score;
            solved &= results[k * trials + t].solved != 0;
        }
        g->fitness = fitness / trials;
        g->score = score / trials;
        g->solved = solved;
        for (int v = 0; v < NEATM_TASK_VALUES; v++) {
            double sum = 0.0;
            for (int t = 0; t < trials; t++)
                sum += values[((size_t)k * trials + t) * NEATM_TASK_VALUES + v];
            g->values[v] = sum / trials;
        }
    }
    pop->evaluated = n;
    pop->best_index = 0;
    for (int i = 1; i < pop->size; i++)
        if (pop->genomes[i]->fitness > pop->genomes[pop->best_index]->fitness)
            pop->best_index = i;
    free(index);
    free(results);
    free(values);
    const neatm_genome *best = pop->genomes[pop->best_index];
    if (!pop->has_champion || best->fitness > pop->champion->fitness) {
        neatm_genome_copy(pop->champion, best);
        pop->has_champion = 1;
    }
}

/* Members best first, ties by index: a total order, so any correct sort gives the same
 * result. An insertion sort with the population at hand (qsort would need a global, and two
 * populations may reproduce at once on different threads). */
static void sort_members(const neatm_population *pop, int *members, int n)
{
    for (int i = 1; i < n; i++) {
        int m = members[i], j = i;
        double f = pop->genomes[m]->fitness;
        while (j > 0) {
            int prev = members[j - 1];
            double fp = pop->genomes[prev]->fitness;
            if (fp > f || (fp == f && prev < m))
                break;
            members[j] = prev;
            j--;
        }
        members[j] = m;
    }
}

void neat_allocate_offspring(const double *share, int n, int total, int *out)
{
    double sum = 0.0;
    int alive = 0;
    for (int i = 0; i < n; i++) {
        if (share[i] >= 0.0) {
            sum += share[i];
            alive++;
        }
    }
    double *frac = neatm_xmalloc((size_t)(n ? n : 1) * sizeof *frac);
    int given = 0;
    for (int i = 0; i < n; i++) {
        double exact = 0.0;
        if (share[i] >= 0.0) /* all-zero shares (nothing learned yet) split evenly */
            exact = sum > 0.0 ? total * share[i] / sum : (double)total / alive;
        out[i] = (int)floor(exact);
        frac[i] = share[i] >= 0.0 ? exact - out[i] : -2.0;
        given += out[i];
    }
    while (given < total) {
        int best = 0;
        for (int i = 1; i < n; i++)
            if (frac[i] > frac[best])
                best = i;
        out[best]++;
        frac[best] = -1.0;
        given++;
    }
    free(frac);
}

/* Species statistics, stagnation and each species' share of the next generation. */
static void plan_offspring(neatm_population *pop)
{
    int n = pop->n_species;
    double *share = neatm_xmalloc((size_t)n * sizeof *share);
    int *count = neatm_xmalloc((size_t)n * sizeof *count);
    int best_species = pop->species_of[pop->best_index];
    for (int s = 0; s < n; s++) {
        species *sp = &pop->species[s];
        sort_members(pop, sp->members, sp->n_members);
        double top = pop->genomes[sp->members[0]]->fitness, sum = 0.0;
        if (top > sp->best_fitness) {
            sp->best_fitness = top;
            sp->last_improved = pop->generation;
        }
        for (int m = 0; m < sp->n_members; m++)
            sum += pop->genomes[sp->members[m]]->fitness;
        /* Fitness sharing: the members' adjusted fitnesses f/|S| sum to the species mean. */
        share[s] = sum / sp->n_members;
        if (share[s] < 0.0)
            share[s] = 0.0;
        int stagnant = pop->generation - sp->last_improved >= pop->def.stagnation;
        if (stagnant && s != best_species)
            share[s] = -1.0; /* no offspring */
    }
    neat_allocate_offspring(share, n, pop->size, count);
    /* Encog keeps the population's best whatever its species' share (docs/model.md 6.12): a
     * species holding it but given no offspring takes one from the species given the most. */
    if (pop->def.elite_share > 0.0 && count[best_species] == 0) {
        int donor = 0;
        for (int s = 1; s < n; s++)
            donor = count[s] > count[donor] ? s : donor;
        count[donor]--;
        count[best_species] = 1;
    }
    for (int s = 0; s < n; s++)
        pop->species[s].offspring = count[s];
    free(share);
    free(count);
}

static int pool_size(const neatm_neat_def *def, int members)
{
    int k = (int)ceil(def->survival_threshold * members - 1e-9);
    return k < 1 ? 1 : k > members ? members : k;
}

static const neatm_genome *pick_parent(neatm_population *pop, const species *sp)
{
    int pool = pool_size(&pop->def, sp->n_members);
    return pop->genomes[sp->members[neatm_rng_below(&pop->rng, (uint32_t)pool)]];
}

/* The network's mutations, then the extensions' (NEAT-M's body), from one stream. */
static void mutate_child(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                         neatm_genome *child)
{
    neat_mutate(def, t, rng, child);
    neat_extensions_mutate(def, t, rng, child);
}

/* A mate for a parent of species s: from s, or from another with p interspecies. */
static const neatm_genome *pick_mate(neatm_population *pop, int s)
{
    const species *mate_species = &pop->species[s];
    if (pop->n_species > 1 && neatm_rng_chance(&pop->rng, pop->def.interspecies)) {
        int other = (int)neatm_rng_below(&pop->rng, (uint32_t)(pop->n_species - 1));
        mate_species = &pop->species[other >= s ? other + 1 : other];
    }
    return pick_parent(pop, mate_species);
}

/* The independent scheme (docs/model.md 6.13): crossover or not, then the mutations. */
static void breed_independent(neatm_population *pop, int s, neatm_genome *child)
{
    const neatm_neat_def *def = &pop->def;
    species *sp = &pop->species[s];
    const neatm_genome *mother = pick_parent(pop, sp);
    if (sp->n_members == 1 || neatm_rng_chance(&pop->rng, def->mutation_only)) {
        neatm_genome_copy(child, mother);
        mutate_child(def, &pop->innovations, &pop->rng, child);
        return;
    }
    const neatm_genome *father = pick_mate(pop, s);
    neat_crossover(def, &pop->rng, mother, father, child);
    if (mother == father || !neatm_rng_chance(&pop->rng, def->mate_only))
        mutate_child(def, &pop->innovations, &pop->rng, child);
}

/* The one-operator scheme (docs/model.md 6.21, Encog's as the authors ran it): one operator
 * drawn by the rates; a crossover child is not mutated. A species of one cannot cross over,
 * so crossover leaves the draw there (Encog picks among the operators its parents allow). */
static void breed_one_operator(neatm_population *pop, int s, neatm_genome *child)
{
    const neatm_neat_def *def = &pop->def;
    double rates[NEAT_MAX_OPS];
    int n = neat_operator_rates(def, rates);
    if (pop->species[s].n_members == 1)
        rates[NEAT_OP_CROSSOVER] = 0.0;
    int op = neat_draw_operator(&pop->rng, rates, n);
    const neatm_genome *mother = pick_parent(pop, &pop->species[s]);
    if (op == NEAT_OP_CROSSOVER) {
        neat_crossover(def, &pop->rng, mother, pick_mate(pop, s), child);
        return;
    }
    neatm_genome_copy(child, mother);
    if (op >= 0) /* none left to draw: the child is a copy */
        neat_apply_operator(def, &pop->innovations, &pop->rng, child, op);
}

/* How many of species s's best pass on unchanged (docs/model.md 6.12). NEAT's code keeps the
 * champion of a species with more than 5 offspring; ours, of more than 5 members. Encog (the
 * authors' code) keeps the best 30% of a species of more than 5 members, and the
 * population's best in any case. */
static int elites_of(const neatm_population *pop, int s)
{
    const neatm_neat_def *def = &pop->def;
    const species *sp = &pop->species[s];
    int elites;
    if (def->elite_share > 0.0) {
        elites = sp->n_members > def->elitism_min_size
                     ? (int)(def->elite_share * sp->n_members)
                     : 0;
        if (elites < 1 && s == pop->species_of[pop->best_index])
            elites = 1; /* the population's best, its species' first member */
    } else {
        int size = def->elitism_by_offspring ? sp->offspring : sp->n_members;
        elites = size > def->elitism_min_size;
    }
    return elites < sp->offspring ? elites : sp->offspring;
}

static void breed_species(neatm_population *pop, int s, int *slot)
{
    const neatm_neat_def *def = &pop->def;
    species *sp = &pop->species[s];
    int made = 0;
    for (int elites = elites_of(pop, s); made < elites; made++) {
        pop->kept_next[*slot] = !def->reevaluate_elites;
        neatm_genome_copy(pop->next[(*slot)++], pop->genomes[sp->members[made]]);
    }
    for (; made < sp->offspring; made++) {
        pop->kept_next[*slot] = 0;
        neatm_genome *child = pop->next[(*slot)++];
        if (def->variation == NEATM_VARIATION_ONE_OPERATOR)
            breed_one_operator(pop, s, child);
        else
            breed_independent(pop, s, child);
    }
}

/* NEAT's code, commented out in Population::epoch and used by rtNEAT, SharpNEAT and MultiNEAT:
 * the threshold steps towards the target number of species, never below 0.3 (6.9). */
static void adjust_threshold(neatm_population *pop)
{
    const neatm_neat_def *def = &pop->def;
    if (def->species_target <= 0 || pop->generation < 1)
        return;
    if (pop->n_species < def->species_target)
        pop->compat_threshold -= def->compat_adjust;
    else if (pop->n_species > def->species_target)
        pop->compat_threshold += def->compat_adjust;
    if (pop->compat_threshold < 0.3)
        pop->compat_threshold = 0.3;
}

void neatm_population_reproduce(neatm_population *pop)
{
    adjust_threshold(pop);
    plan_offspring(pop);
    /* NEAT's code speciates the children against each species' champion (docs/model.md 6.9):
     * its members are sorted now, best first. */
    for (int s = 0; pop->def.representative_champion && s < pop->n_species; s++)
        neatm_genome_copy(pop->species[s].representative,
                          pop->genomes[pop->species[s].members[0]]);
    innovations_new_generation(&pop->innovations);
    int slot = 0;
    for (int s = 0; s < pop->n_species; s++)
        breed_species(pop, s, &slot);
    /* Species that got no offspring die with their representatives. */
    int kept = 0;
    for (int s = 0; s < pop->n_species; s++) {
        if (pop->species[s].offspring == 0) {
            free_species(&pop->species[s]);
            continue;
        }
        pop->species[kept++] = pop->species[s];
    }
    pop->n_species = kept;
    neatm_genome **swap = pop->genomes;
    pop->genomes = pop->next;
    pop->next = swap;
    uint8_t *kept_swap = pop->kept;
    pop->kept = pop->kept_next;
    pop->kept_next = kept_swap;
    for (int i = 0; i < pop->size; i++) {
        if (pop->kept[i])
            continue; /* an elite keeps its evaluation (neat.reevaluate_elites false) */
        pop->genomes[i]->fitness = 0.0;
        pop->genomes[i]->score = 0.0;
        pop->genomes[i]->solved = 0;
    }
    pop->generation++;
    speciate(pop);
}

int neatm_population_evaluated(const neatm_population *pop)
{
    return pop ? pop->evaluated : 0;
}

int neatm_population_size(const neatm_population *pop)
{
    return pop->size;
}

int neatm_population_generation(const neatm_population *pop)
{
    return pop->generation;
}

int neatm_population_species_count(const neatm_population *pop)
{
    return pop->n_species;
}

int neatm_population_species_size(const neatm_population *pop, int s)
{
    return pop->species[s].n_members;
}

int neatm_population_species_of(const neatm_population *pop, int index)
{
    return pop->species_of[index];
}

int neatm_population_species_id(const neatm_population *pop, int s)
{
    return pop->species[s].id;
}

const neatm_genome *neatm_population_genome(const neatm_population *pop, int index)
{
    return pop->genomes[index];
}

int neatm_population_best_index(const neatm_population *pop)
{
    return pop->best_index;
}

/* The fittest member of species s, ties to the lower index. */
static int species_champion(const neatm_population *pop, const species *sp)
{
    int best = sp->members[0];
    for (int m = 1; m < sp->n_members; m++) {
        int i = sp->members[m];
        double f = pop->genomes[i]->fitness, fb = pop->genomes[best]->fitness;
        if (f > fb || (f == fb && i < best))
            best = i;
    }
    return best;
}

/* NEAT's choice for the non-Markov pole test (experiments.cpp, pole2_epoch): species in order
 * of their best fitness this generation; one whose best beat its best of earlier generations
 * may be tried again; the champion of the first not yet tried (of the first, when all were)
 * is tried, and its species marked. So each generation another species' champion is tried,
 * not the same leading lineage again and again (docs/model.md 6.23). */
int neatm_population_solution_candidate(neatm_population *pop)
{
    if (pop->def.solution_candidate == NEATM_CANDIDATE_BEST || pop->n_species == 0)
        return pop->best_index;
    int pick = -1, first = -1, pick_champ = 0, first_champ = 0;
    for (int s = 0; s < pop->n_species; s++) {
        species *sp = &pop->species[s];
        int champ = species_champion(pop, sp);
        double top = pop->genomes[champ]->fitness;
        if (top > sp->best_fitness)
            sp->checked = 0;
        /* Ties in the order go to the lower species index. */
        if (first < 0 || top > pop->genomes[first_champ]->fitness) {
            first = s;
            first_champ = champ;
        }
        if (!sp->checked && (pick < 0 || top > pop->genomes[pick_champ]->fitness)) {
            pick = s;
            pick_champ = champ;
        }
    }
    if (pick < 0) {
        pick = first;
        pick_champ = first_champ;
    }
    pop->species[pick].checked = 1;
    return pick_champ;
}

const neatm_genome *neatm_population_champion(const neatm_population *pop)
{
    return pop->has_champion ? pop->champion : NULL;
}

/* Whether any genome keeps its evaluation (neat.reevaluate_elites false): version 3 of the
 * text adds their flags and task measures; a population with none is written as version 2,
 * as before. */
static int any_kept(const neatm_population *pop)
{
    for (int i = 0; i < pop->size; i++)
        if (pop->kept[i])
            return 1;
    return 0;
}

/* The population's state as text. Doubles as C99 hex floats and the random state as hex, so
 * a population read back continues bit for bit. */
int neat_population_write(const neatm_population *pop, FILE *out)
{
    int version = any_kept(pop) ? 3 : 2;
    neatm_fprintf(out, "population %d\nseed %llu generation %d size %d\n", version,
                  (unsigned long long)pop->seed, pop->generation, pop->size);
    neatm_fprintf(out, "rng %016llx %016llx %016llx %016llx\n", (unsigned long long)pop->rng.s[0],
                  (unsigned long long)pop->rng.s[1], (unsigned long long)pop->rng.s[2],
                  (unsigned long long)pop->rng.s[3]);
    neatm_fprintf(out, "innovations %lld %d %d\n", (long long)pop->innovations.next_innov,
                  pop->innovations.next_node, pop->innovations.next_ext_gene);
    neatm_fprintf(out, "threshold %a\n", pop->compat_threshold);
    neatm_fprintf(out, "species %d %d\n", pop->n_species, pop->next_species_id);
    for (int s = 0; s < pop->n_species; s++) {
        const species *sp = &pop->species[s];
        neatm_fprintf(out, "species-record %d %a %d %d\n", sp->id, sp->best_fitness,
                      sp->last_improved,
                      sp->checked);
        neatm_genome_write(sp->representative, out);
    }
    for (int i = 0; i < pop->size; i++) {
        neatm_fprintf(out, "genome %d %d\n", i, pop->species_of[i]);
        if (version >= 3) {
            const double *v = pop->genomes[i]->values;
            neatm_fprintf(out, "kept %d", pop->kept[i]);
            for (int k = 0; pop->kept[i] && k < NEATM_TASK_VALUES; k++)
                neatm_fprintf(out, " %a", v[k]);
            neatm_fprintf(out, "\n");
        }
        neatm_genome_write(pop->genomes[i], out);
    }
    neatm_fprintf(out, "champion %d\n", pop->has_champion);
    if (pop->has_champion)
        neatm_genome_write(pop->champion, out);
    neatm_fprintf(out, "end-population\n");
    return ferror(out) ? -1 : 0;
}

static int read_error(neatm_status *status, const char *what)
{
    return neatm_error(status, "%s", what);
}

int neat_genome_fits(const neatm_neat_def *def, const neatm_genome *g, neatm_status *status)
{
    if (neat_extensions_fit(def, g, status))
        return -1;
    int decided = neat_extensions_inputs(def) > 0; /* then any count of inputs */
    int inputs = decided ? 0 : def->n_inputs;
    if (def->recurrent)
        return neatm_genome_check_recurrent(g, inputs, def->n_outputs, status);
    return neatm_genome_check(g, inputs, def->n_outputs, status);
}

/* Reads one genome, prefixing its error with what it was. */
static neatm_genome *read_genome_part(const neatm_neat_def *def, FILE *in, const char *what,
                                      neatm_status *status)
{
    neatm_genome *g = neatm_genome_read(in, status);
    if (g && neat_genome_fits(def, g, status)) {
        neatm_genome_destroy(g);
        g = NULL;
    }
    if (!g) {
        neatm_status_fold_place(status); /* the genome's lines count from its own start */
        neatm_status_prefix(status, "%s: ", what);
    }
    return g;
}

/* Far above what a run reaches (a million new links a generation for 10^12 generations),
 * far below where the counter would overflow. */
#define MAX_READ_INNOVATION (INT64_MAX / 2)

/* Every id a genome uses was handed out by the counters, so each lies below its counter. */
static int genome_below_counters(const neatm_genome *g, const neatm_innovations *t)
{
    if (g->n_nodes && g->node_id[g->n_nodes - 1] >= t->next_node)
        return 0;
    if (g->n_conns && g->innov[g->n_conns - 1] >= t->next_innov)
        return 0;
    return neat_extensions_below_counters(g, t);
}

static int counters_above_ids(const neatm_population *pop)
{
    const neatm_innovations *t = &pop->innovations;
    int ok = !pop->has_champion || genome_below_counters(pop->champion, t);
    for (int i = 0; i < pop->size && ok; i++)
        ok = genome_below_counters(pop->genomes[i], t);
    for (int s = 0; s < pop->n_species && ok; s++)
        ok = genome_below_counters(pop->species[s].representative, t);
    return ok;
}

neatm_population *neat_population_read(const neatm_neat_def *def, FILE *in, neatm_status *status)
{
    unsigned long long seed, r[4];
    long long next_innov;
    int generation, size, next_node, next_sensor, n_species, next_species_id, has_champion;
    int version;
    double threshold = def->compat_threshold;
    /* Version 2 added the threshold (6.9) and each species' checked flag (6.23); version 1
     * reads as the def's threshold and none checked. */
    if (fscanf(in, " population %d seed %llu generation %d size %d", &version, &seed,
               &generation, &size) != 4 || version < 1 || version > 3 ||
        fscanf(in, " rng %llx %llx %llx %llx", &r[0], &r[1], &r[2], &r[3]) != 4 ||
        fscanf(in, " innovations %lld %d %d", &next_innov, &next_node, &next_sensor) != 3 ||
        (version >= 2 && fscanf(in, " threshold %la", &threshold) != 1) ||
        fscanf(in, " species %d %d ", &n_species, &next_species_id) != 2) {
        read_error(status, "population header is missing or malformed");
        return NULL;
    }
    if (size != def->population || generation < 0 || n_species < 1 || n_species > size ||
        !(threshold >= 0.0 && threshold <= 1e9) ||
        next_innov < 0 || next_node < 0 || next_sensor < 0 || next_species_id < 0) {
        read_error(status, "population header does not fit the spec (size, counts)");
        return NULL;
    }
    if (next_innov > MAX_READ_INNOVATION) {
        read_error(status, "innovation counter beyond what any run reaches");
        return NULL;
    }
    /* Build the shell the usual way (it allocates everything), then overwrite its state. */
    neatm_population *pop = neatm_population_create(def, seed);
    if (!pop) {
        neatm_neat_def_check(def, status);
        return NULL;
    }
    for (int s = 0; s < pop->n_species; s++)
        free_species(&pop->species[s]);
    pop->n_species = 0;
    pop->generation = generation;
    pop->compat_threshold = threshold;
    for (int k = 0; k < 4; k++)
        pop->rng.s[k] = (uint64_t)r[k];
    pop->innovations.next_innov = next_innov;
    pop->innovations.next_node = next_node;
    pop->innovations.next_ext_gene = next_sensor;
    pop->innovations.n = 0;
    for (int s = 0; s < n_species; s++) {
        int id, last, checked = 0;
        double best;
        if (fscanf(in, " species-record %d %la %d", &id, &best, &last) != 3 ||
            (version >= 2 && fscanf(in, " %d", &checked) != 1) || fscanf(in, " ") != 0) {
            read_error(status, "species record is missing or malformed");
            goto bad;
        }
        /* Stagnation counts generation - last: both in range, so it cannot overflow. */
        if (id < 0 || isnan(best) || last < 0 || last > generation || checked < 0 ||
            checked > 1) {
            read_error(status, "species record does not fit the population (id, "
                                      "fitness, generation last improved, or checked)");
            goto bad;
        }
        neatm_genome *rep = read_genome_part(def, in, "species representative", status);
        if (!rep)
            goto bad;
        species *sp = add_species(pop, rep);
        neatm_genome_destroy(rep);
        sp->id = id;
        sp->best_fitness = best;
        sp->last_improved = last;
        sp->checked = checked;
    }
    pop->next_species_id = next_species_id;
    for (int i = 0; i < size; i++) {
        int index, sp;
        if (fscanf(in, " genome %d %d ", &index, &sp) != 2 || index != i || sp < 0 ||
            sp >= n_species) {
            read_error(status, "genome record is missing, out of order or names no species");
            goto bad;
        }
        int kept = 0;
        double values[NEATM_TASK_VALUES] = {0};
        if (version >= 3 && (fscanf(in, " kept %d", &kept) != 1 || kept < 0 || kept > 1)) {
            read_error(status, "genome record's kept flag is missing or malformed");
            goto bad;
        }
        for (int k = 0; kept && k < NEATM_TASK_VALUES; k++)
            if (fscanf(in, " %la", &values[k]) != 1 || !isfinite(values[k])) {
                read_error(status, "kept genome's task measures are missing or malformed");
                goto bad;
            }
        if (version >= 3 && fscanf(in, " ") != 0) {
            read_error(status, "population genome is missing");
            goto bad;
        }
        neatm_genome *g = read_genome_part(def, in, "population genome", status);
        if (!g)
            goto bad;
        neatm_genome_copy(pop->genomes[i], g);
        neatm_genome_destroy(g);
        pop->kept[i] = (uint8_t)kept;
        memcpy(pop->genomes[i]->values, values, sizeof values);
        pop->species_of[i] = sp;
        add_member(&pop->species[sp], i);
    }
    for (int s = 0; s < n_species; s++) {
        if (pop->species[s].n_members == 0) {
            read_error(status, "a species has no members");
            goto bad;
        }
    }
    if (fscanf(in, " champion %d ", &has_champion) != 1 || (has_champion != 0 && has_champion != 1)) {
        read_error(status, "champion record is missing or malformed");
        goto bad;
    }
    pop->has_champion = has_champion;
    if (has_champion) {
        neatm_genome *c = read_genome_part(def, in, "champion", status);
        if (!c)
            goto bad;
        neatm_genome_copy(pop->champion, c);
        neatm_genome_destroy(c);
    }
    char tail[32];
    if (fscanf(in, " %31s", tail) != 1 || strcmp(tail, "end-population") != 0) {
        read_error(status, "population does not end where it should");
        goto bad;
    }
    if (!counters_above_ids(pop)) {
        read_error(status, "innovation counters below the numbers its genomes use");
        goto bad;
    }
    return pop;
bad:
    neatm_population_destroy(pop);
    return NULL;
}
