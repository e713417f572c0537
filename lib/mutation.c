/* NEAT's genetic operators: innovations, start genome, mutation, crossover. */
#include "neat_internal.h"
#include "neat_extension.h"
#include "util.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

void innovations_init(neatm_innovations *t, int next_node)
{
    memset(t, 0, sizeof *t);
    t->next_node = next_node;
}

void innovations_free(neatm_innovations *t)
{
    free(t->entries);
    memset(t, 0, sizeof *t);
}

void innovations_new_generation(neatm_innovations *t)
{
    t->n = 0;
}

static innovation_entry *find_entry(neatm_innovations *t, int is_split, int64_t a, int64_t b)
{
    for (int i = 0; i < t->n; i++) {
        innovation_entry *e = &t->entries[i];
        if (e->is_split == is_split && e->key_a == a && e->key_b == b)
            return e;
    }
    return NULL;
}

static innovation_entry *push_entry(neatm_innovations *t)
{
    if (t->n == t->cap) {
        t->cap = t->cap ? 2 * t->cap : 32;
        t->entries = neatm_xrealloc(t->entries, (size_t)t->cap * sizeof *t->entries);
    }
    innovation_entry *e = &t->entries[t->n++];
    memset(e, 0, sizeof *e);
    return e;
}

/* Counters are checked, never overflowed: at the end of their range (after some 10^18
 * innovations or 2^31 node ids, or sooner from a crafted checkpoint) a mutation that needs a
 * new number is skipped instead. */
static int innovations_left(const neatm_innovations *t, int64_t needed)
{
    return t->next_innov <= INT64_MAX - needed;
}

int64_t innovations_link(neatm_innovations *t, int src, int dst)
{
    innovation_entry *e = find_entry(t, 0, src, dst);
    if (!e) {
        if (!innovations_left(t, 1))
            return -1;
        e = push_entry(t);
        e->key_a = src;
        e->key_b = dst;
        e->innov_in = t->next_innov++;
    }
    return e->innov_in;
}

int innovations_split(neatm_innovations *t, int64_t conn_innov, int *node, int64_t *innov_in,
                      int64_t *innov_out)
{
    innovation_entry *e = find_entry(t, 1, conn_innov, 0);
    if (!e) {
        if (!innovations_left(t, 2) || t->next_node == INT_MAX)
            return -1;
        e = push_entry(t);
        e->is_split = 1;
        e->key_a = conn_innov;
        e->node = t->next_node++;
        e->innov_in = t->next_innov++;
        e->innov_out = t->next_innov++;
    }
    *node = e->node;
    *innov_in = e->innov_in;
    *innov_out = e->innov_out;
    return 0;
}

static double clamp_weight(const neatm_neat_def *def, double w)
{
    return w < def->weight_min ? def->weight_min : w > def->weight_max ? def->weight_max : w;
}

int neat_add_new_link(neatm_genome *g, neatm_innovations *t, int src, int dst, double weight,
                      int frozen)
{
    int64_t innov = innovations_link(t, src, dst);
    if (innov < 0)
        return 0;
    neatm_genome_add_conn(g, innov, src, dst, weight, 1, frozen);
    return 1;
}

void neat_start_genome(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                       neatm_genome *out)
{
    /* With a body, inputs are the ground sensor and the start sensors: the def's n_inputs is
     * then set by the morphology. */
    int first_output = def->n_inputs + 1;
    neatm_genome_clear(out);
    neatm_genome_add_node(out, 0, NEATM_NODE_BIAS);
    for (int i = 1; i <= def->n_inputs; i++)
        neatm_genome_add_node(out, i, NEATM_NODE_INPUT);
    for (int o = 0; o < def->n_outputs; o++)
        neatm_genome_add_node(out, first_output + o, NEATM_NODE_OUTPUT);
    for (int o = 0; o < def->n_outputs; o++) {
        for (int i = 0; i <= def->n_inputs; i++) {
            int dst = first_output + o;
            if (i == 0 && def->bias == NEATM_BIAS_FIXED) {
                neat_add_new_link(out, t, 0, dst, def->bias_weight, 1);
                continue;
            }
            /* Draw both numbers always, so the stream does not depend on the density. */
            double w = clamp_weight(def, neatm_dist_sample(&def->weight_init, rng));
            if (neatm_rng_chance(rng, def->initial_density))
                neat_add_new_link(out, t, i, dst, w, 0);
        }
    }
}

/* Links a split may take: enabled, not frozen, and not from the bias (a hidden node fed only by
 * the bias is a constant, as NEAT's own code notes). */
static int splittable(const neatm_genome *g, int c)
{
    return g->enabled[c] && !g->frozen[c] && g->src[c] != 0;
}

int neat_mutate_add_node(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                         neatm_genome *g)
{
    int c = 0;
    if (g->n_conns < def->split_old_below) {
        /* Small genomes split their oldest links first, each taken with p 0.7 in innovation
         * order, as in NEAT's earlier code (1.2.1 keeps it under `if (false)` and picks
         * uniformly): it avoids chains of splits of the newest link (docs/model.md 6.16). */
        while (c < g->n_conns && (!splittable(g, c) || neatm_rng_chance(rng, 0.3)))
            c++;
        if (c == g->n_conns)
            return 0;
    } else {
        int candidates = 0;
        for (int k = 0; k < g->n_conns; k++)
            candidates += splittable(g, k);
        if (candidates == 0)
            return 0;
        int pick = (int)neatm_rng_below(rng, (uint32_t)candidates);
        for (c = 0;; c++)
            if (splittable(g, c) && pick-- == 0)
                break;
    }
    int node;
    int64_t innov_in, innov_out;
    if (innovations_split(t, g->innov[c], &node, &innov_in, &innov_out) ||
        neatm_genome_find_node(g, node) >= 0)
        return 0;
    int src = g->src[c], dst = g->dst[c];
    double w = g->weight[c];
    g->enabled[c] = 0;
    neatm_genome_add_node(g, node, NEATM_NODE_HIDDEN);
    /* NEAT's split: in-weight 1, out-weight the old weight; 1 too kept within the bounds. */
    neatm_genome_add_conn(g, innov_in, src, node, clamp_weight(def, 1.0), 1, 0);
    neatm_genome_add_conn(g, innov_out, node, dst, w, 1, 0);
    return 1;
}

int neat_creates_cycle(const neatm_genome *g, int src, int dst)
{
    /* Depth-first search from dst: if it reaches src, the new link closes a loop. */
    if (src == dst)
        return 1;
    int n = g->n_nodes;
    int *stack = neatm_xmalloc((size_t)n * sizeof *stack);
    uint8_t *seen = neatm_xcalloc((size_t)n, 1);
    int top = 0, found = 0;
    int start = neatm_genome_find_node(g, dst);
    stack[top++] = start;
    seen[start] = 1;
    while (top > 0 && !found) {
        int id = g->node_id[stack[--top]];
        for (int c = 0; c < g->n_conns; c++) {
            if (g->src[c] != id)
                continue;
            if (g->dst[c] == src) {
                found = 1;
                break;
            }
            int k = neatm_genome_find_node(g, g->dst[c]);
            if (!seen[k]) {
                seen[k] = 1;
                stack[top++] = k;
            }
        }
    }
    free(stack);
    free(seen);
    return found;
}

static int can_be_source(const neatm_neat_def *def, int kind)
{
    if (kind == NEATM_NODE_BIAS)
        return def->bias == NEATM_BIAS_EVOLVABLE;
    /* A recurrent network may feed its outputs back, as in NEAT's own code. */
    return kind == NEATM_NODE_INPUT || kind == NEATM_NODE_HIDDEN ||
           (def->recurrent && kind == NEATM_NODE_OUTPUT);
}

int neat_mutate_add_link(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                         neatm_genome *g)
{
    enum { ATTEMPTS = 32 };
    for (int attempt = 0; attempt < ATTEMPTS; attempt++) {
        int s = (int)neatm_rng_below(rng, (uint32_t)g->n_nodes);
        int d = (int)neatm_rng_below(rng, (uint32_t)g->n_nodes);
        int dkind = g->node_kind[d];
        if (!can_be_source(def, g->node_kind[s]) ||
            (dkind != NEATM_NODE_HIDDEN && dkind != NEATM_NODE_OUTPUT))
            continue;
        int src = g->node_id[s], dst = g->node_id[d];
        if (neatm_genome_find_link(g, src, dst) >= 0 ||
            (!def->recurrent && neat_creates_cycle(g, src, dst)))
            continue;
        double w = clamp_weight(def, neatm_dist_sample(&def->weight_init, rng));
        return neat_add_new_link(g, t, src, dst, w, 0);
    }
    return 0;
}

static int has_links(const neatm_genome *g, int node)
{
    for (int c = 0; c < g->n_conns; c++)
        if (g->src[c] == node || g->dst[c] == node)
            return 1;
    return 0;
}

int neat_mutate_remove_link(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g)
{
    int candidates = 0;
    for (int c = 0; c < g->n_conns; c++)
        candidates += !g->frozen[c];
    if (candidates == 0)
        return 0;
    int pick = (int)neatm_rng_below(rng, (uint32_t)candidates);
    for (int c = 0; c < g->n_conns; c++) {
        if (!g->frozen[c] && pick-- == 0) {
            int src = g->src[c];
            neatm_genome_remove_conn(g, c);
            /* A source left with no link may take what it stands for along (NEAT-M: its
             * sensor, docs/model.md 7.8). */
            if (!has_links(g, src))
                neat_extensions_node_unlinked(def, g, src);
            return 1;
        }
    }
    return 0;
}

/* One weight perturbed by weight_perturb_dist with p weight_perturb, else redrawn (6.19). */
static void mutate_one_weight(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g, int c)
{
    double w;
    if (neatm_rng_chance(rng, def->weight_perturb))
        w = g->weight[c] + neatm_dist_sample(&def->weight_perturb_dist, rng);
    else
        w = neatm_dist_sample(&def->weight_init, rng);
    g->weight[c] = clamp_weight(def, w);
}

void neat_mutate_weights(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g)
{
    for (int c = 0; c < g->n_conns; c++)
        if (!g->frozen[c])
            mutate_one_weight(def, rng, g, c);
}

/* The paper's reading (II-B, "each gene in each genotype with a given probability"): every
 * weight by itself with p weight_mutation. */
static void mutate_each_weight(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g)
{
    for (int c = 0; c < g->n_conns; c++)
        if (!g->frozen[c] && neatm_rng_chance(rng, def->weight_mutation))
            mutate_one_weight(def, rng, g, c);
}

void neat_mutate(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                 neatm_genome *g)
{
    /* As in NEAT's own code, a structural mutation leaves the weights alone this time, so the
     * new structure is tried with the weights that made its parent good. */
    int structural = 0;
    if (neatm_rng_chance(rng, def->add_node))
        structural = neat_mutate_add_node(def, t, rng, g) || !def->weights_after_failed_structure;
    else if (neatm_rng_chance(rng, def->add_link))
        structural = neat_mutate_add_link(def, t, rng, g) || !def->weights_after_failed_structure;
    if (def->remove_link > 0.0 && neatm_rng_chance(rng, def->remove_link))
        structural |= neat_mutate_remove_link(def, rng, g);
    if (def->weight_mutation_scope == NEATM_WEIGHT_SCOPE_GENE)
        mutate_each_weight(def, rng, g);
    else if (!structural && neatm_rng_chance(rng, def->weight_mutation))
        neat_mutate_weights(def, rng, g);
}

/* The one-operator weight operator (docs/model.md 6.21): one row drawn by its rate, which
 * perturbs 1, 2 or 3 links, or a share of them, by N(0, sigma), or redraws them (sigma 0).
 * The authors' table, NEATMUtil.java:65-91 and NEATUtil.java:49-74; proportion < 0 is the
 * def's weight_proportion (the one row where the two tables differ). */
typedef struct weight_row {
    double rate;
    int links;         /* this many distinct links, or 0: each with p proportion */
    double proportion;
    double sigma;      /* perturbation; 0: redraw from weight_init */
} weight_row;

static const weight_row weight_rows[] = {
    {0.1125, 1, 0, 0.004}, {0.1125, 2, 0, 0.004}, {0.1125, 3, 0, 0.004}, {0.1125, 0, -1, 0.004},
    {0.1125, 1, 0, 0.2},   {0.1125, 2, 0, 0.2},   {0.1125, 3, 0, 0.2},   {0.1125, 0, 0.02, 0.2},
    {0.03, 1, 0, 0},       {0.03, 2, 0, 0},       {0.03, 3, 0, 0},       {0.01, 0, 0.02, 0},
};
#define N_WEIGHT_ROWS ((int)(sizeof weight_rows / sizeof weight_rows[0]))

int neat_draw_operator(neatm_rng *rng, const double *rates, int n)
{
    double sum = 0.0;
    int last = -1;
    for (int k = 0; k < n; k++) {
        if (rates[k] > 0.0) {
            sum += rates[k];
            last = k;
        }
    }
    if (last < 0)
        return -1;
    double u = neatm_rng_uniform(rng) * sum, cum = 0.0;
    for (int k = 0; k < last; k++) {
        cum += rates[k] > 0.0 ? rates[k] : 0.0;
        if (rates[k] > 0.0 && u < cum)
            return k;
    }
    return last; /* also what rounding leaves past the sum */
}

/* Mark the links a row changes: `links` distinct ones uniformly (all if fewer), or each with
 * p proportion and one uniformly if that took none, as Encog's SelectFixed and
 * SelectProportion do. Fixed bias links are never candidates. Returns how many. */
static int select_links(neatm_rng *rng, const neatm_genome *g, const weight_row *row,
                        double proportion, int *out)
{
    int n = 0;
    for (int c = 0; c < g->n_conns; c++)
        if (!g->frozen[c])
            out[n++] = c;
    if (n == 0)
        return 0;
    if (row->links > 0) {
        int k = row->links < n ? row->links : n;
        for (int i = 0; i < k; i++) { /* a partial shuffle: the first k are the pick */
            int j = i + (int)neatm_rng_below(rng, (uint32_t)(n - i));
            int swap = out[i];
            out[i] = out[j];
            out[j] = swap;
        }
        return k;
    }
    int kept = 0;
    for (int i = 0; i < n; i++)
        if (neatm_rng_chance(rng, proportion))
            out[kept++] = out[i];
    if (kept == 0)
        out[kept++] = out[neatm_rng_below(rng, (uint32_t)n)];
    return kept;
}

int neat_mutate_weights_one_operator(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g)
{
    double rates[N_WEIGHT_ROWS];
    for (int r = 0; r < N_WEIGHT_ROWS; r++)
        rates[r] = weight_rows[r].rate;
    const weight_row *row = &weight_rows[neat_draw_operator(rng, rates, N_WEIGHT_ROWS)];
    double proportion = row->proportion < 0 ? def->weight_proportion : row->proportion;
    int *picked = neatm_xmalloc((size_t)(g->n_conns ? g->n_conns : 1) * sizeof *picked);
    int n = select_links(rng, g, row, proportion, picked);
    for (int i = 0; i < n; i++) {
        int c = picked[i];
        double w = row->sigma > 0.0 ? g->weight[c] + neatm_rng_gaussian(rng, 0.0, row->sigma)
                                    : neatm_dist_sample(&def->weight_init, rng);
        g->weight[c] = clamp_weight(def, w);
    }
    free(picked);
    return n > 0;
}

int neat_operator_rates(const neatm_neat_def *def, double *rates)
{
    rates[NEAT_OP_CROSSOVER] = def->rate_crossover;
    rates[NEAT_OP_WEIGHTS] = def->rate_weights;
    rates[NEAT_OP_ADD_NODE] = def->rate_add_node;
    rates[NEAT_OP_ADD_LINK] = def->rate_add_link;
    rates[NEAT_OP_REMOVE_LINK] = def->rate_remove_link;
    return NEAT_N_CORE_OPS + neat_extensions_operators(def, rates + NEAT_N_CORE_OPS);
}

int neat_apply_operator(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                        neatm_genome *g, int op)
{
    switch (op) {
    case NEAT_OP_WEIGHTS:
        return neat_mutate_weights_one_operator(def, rng, g);
    case NEAT_OP_ADD_NODE:
        return neat_mutate_add_node(def, t, rng, g);
    case NEAT_OP_ADD_LINK:
        return neat_mutate_add_link(def, t, rng, g);
    case NEAT_OP_REMOVE_LINK:
        return neat_mutate_remove_link(def, rng, g);
    default:
        return op > NEAT_OP_REMOVE_LINK
                   ? neat_extensions_apply_operator(def, t, rng, g, op - NEAT_N_CORE_OPS)
                   : 0;
    }
}

void neat_crossover(const neatm_neat_def *def, neatm_rng *rng, const neatm_genome *a,
                    const neatm_genome *b, neatm_genome *child)
{
    int a_fitter;
    if (a->fitness != b->fitness)
        a_fitter = a->fitness > b->fitness;
    else
        a_fitter = neatm_rng_chance(rng, 0.5);
    const neatm_genome *fit = a_fitter ? a : b, *other = a_fitter ? b : a;
    /* NEAT's code averages the matching weights in some crossovers (mate_multipoint_avg);
     * drawn only when asked for, so other specs keep their random streams. */
    int average = def->crossover_average > 0.0 && neatm_rng_chance(rng, def->crossover_average);

    /* The child has the fitter parent's structure; matching genes take either parent's
     * weight, so only weights and enabled flags can differ from it. */
    neatm_genome_copy(child, fit);
    int j = 0;
    for (int i = 0; i < child->n_conns; i++) {
        while (j < other->n_conns && other->innov[j] < child->innov[i])
            j++;
        if (j >= other->n_conns || other->innov[j] != child->innov[i])
            continue;
        if (average && !child->frozen[i])
            child->weight[i] = 0.5 * (child->weight[i] + other->weight[j]);
        else if (!child->frozen[i] && neatm_rng_chance(rng, 0.5))
            child->weight[i] = other->weight[j];
        if (!fit->enabled[i] || !other->enabled[j])
            child->enabled[i] = !neatm_rng_chance(rng, def->disable_inherit);
    }
    child->fitness = 0.0;
    child->score = 0.0;
    child->solved = 0;
}
