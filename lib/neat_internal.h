/* NEAT's moving parts, exposed inside the library (and to the unit tests). */
#ifndef NEATM_NEAT_INTERNAL_H
#define NEATM_NEAT_INTERNAL_H

#include "genome_internal.h"
#include "neatm/neat.h"

/* Innovation numbers are global to a run; identical structural mutations within one
 * generation share their numbers (and a split shares its new node id). */
typedef struct innovation_entry {
    int is_split;
    int64_t key_a, key_b;   /* link: src, dst; split: the split connection's innovation */
    int node;
    int64_t innov_in, innov_out;
} innovation_entry;

typedef struct neatm_innovations {
    innovation_entry *entries;
    int n, cap;
    int64_t next_innov;
    int next_node;
    int next_ext_gene;      /* gene ids of the extensions (NEAT-M: its sensors) */
} neatm_innovations;

void innovations_init(neatm_innovations *t, int next_node);
void innovations_free(neatm_innovations *t);
void innovations_new_generation(neatm_innovations *t);
/* The innovation number of link src -> dst, or -1 if the counter is at its end. */
int64_t innovations_link(neatm_innovations *t, int src, int dst);
/* The node and innovations of a split of conn_innov: 0, or -1 if the counters are at their end. */
int innovations_split(neatm_innovations *t, int64_t conn_innov, int *node, int64_t *innov_in,
                      int64_t *innov_out);
/* Add an enabled link src -> dst with its innovation number; returns 1, or 0 (nothing added)
 * if the innovation counter is at its end. */
int neat_add_new_link(neatm_genome *g, neatm_innovations *t, int src, int dst, double weight,
                      int frozen);

typedef struct species {
    int id;
    neatm_genome *representative;
    double best_fitness;       /* best ever, for stagnation */
    int last_improved;         /* generation of that best */
    int *members;              /* genome indices, sorted by fitness, best first */
    int n_members, cap_members;
    int offspring;
    int checked;               /* its champion took the solution test (6.23) */
} species;

struct neatm_population {
    neatm_neat_def def;
    uint64_t seed;
    neatm_rng rng;
    int generation;
    int size;
    neatm_genome **genomes, **next;
    int *species_of;
    species *species;
    int n_species, cap_species, next_species_id;
    neatm_innovations innovations;
    neatm_genome *champion;
    int has_champion;
    int best_index;
    uint8_t *kept, *kept_next; /* per genome: an elite that keeps its evaluation (6.12) */
    int evaluated;             /* genomes the last evaluation evaluated */
    double compat_threshold;   /* the def's, or where species_target has moved it (6.9) */
};

/* The start genome: bias id 0, inputs 1..n, outputs n+1..n+m. */
void neat_start_genome(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                       neatm_genome *out);
/* Each returns 1 if the genome changed. */
int neat_mutate_add_node(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                         neatm_genome *g);
int neat_mutate_add_link(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                         neatm_genome *g);
/* Removes one link (not a fixed bias link); a source left unlinked goes to the extensions. */
int neat_mutate_remove_link(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g);
/* Every weight (bar fixed bias links) perturbed or redrawn (docs/model.md 6.19). */
void neat_mutate_weights(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g);
/* The independent scheme's mutations of a child (6.15). */
void neat_mutate(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                 neatm_genome *g);

/* The one-operator scheme (docs/model.md 6.21): the operators, the core's then the
 * extensions', each drawn with its rate over their sum. */
enum {
    NEAT_OP_CROSSOVER,
    NEAT_OP_WEIGHTS,
    NEAT_OP_ADD_NODE,
    NEAT_OP_ADD_LINK,
    NEAT_OP_REMOVE_LINK,
    NEAT_N_CORE_OPS
};
#define NEAT_MAX_EXTENSION_OPS 8
#define NEAT_MAX_OPS (NEAT_N_CORE_OPS + NEAT_MAX_EXTENSION_OPS)
/* The rates of the def's operators into rates (NEAT_MAX_OPS of room); returns how many. */
int neat_operator_rates(const neatm_neat_def *def, double *rates);
/* An index drawn with p rates[k] / sum (negative rates count as 0), or -1 if all are 0. */
int neat_draw_operator(neatm_rng *rng, const double *rates, int n);
/* Apply mutation operator op (not crossover) to g; 1 if it changed it. */
int neat_apply_operator(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                        neatm_genome *g, int op);
/* The weight operator: one row of the authors' table (1, 2, 3 links or a share of them,
 * perturbed or redrawn). 1 if it changed a weight's gene. */
int neat_mutate_weights_one_operator(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g);
/* Child of a and b aligned by innovation number; disjoint and excess genes from the fitter
 * parent (chosen at random on equal fitness). */
void neat_crossover(const neatm_neat_def *def, neatm_rng *rng, const neatm_genome *a,
                    const neatm_genome *b, neatm_genome *child);
/* Would src -> dst close a cycle through the genome's connections (enabled or not)? */
int neat_creates_cycle(const neatm_genome *g, int src, int dst);

/* Kahn's algorithm over the links with live[c] set (src_index, dst_index: their node
 * indices): node indices in topological order, those with no live link in first by index,
 * then in the order they become free. Returns how many it ordered; fewer than n_nodes means
 * the rest lie on or behind a cycle. O(nodes + links). */
int neat_topological_order(const neatm_genome *g, const uint8_t *live, const int *src_index,
                           const int *dst_index, int *order);

/* Whether a genome read from outside fits a population of this def: valid
 * (neatm_genome_check), with the def's outputs, and its inputs, or a body if the def has one.
 * Returns 0, or -1 with why in status. */
int neat_genome_fits(const neatm_neat_def *def, const neatm_genome *g, neatm_status *status);

/* A population's whole state as text (after reproduction, before evaluation), and back:
 * reading it gives a population that goes on exactly as the written one would have. */
int neat_population_write(const neatm_population *pop, FILE *out);
neatm_population *neat_population_read(const neatm_neat_def *def, FILE *in, neatm_status *status);

/* Checks of a def's values, for the core and its extensions: each a probability, each
 * finite. 0, or -1 with the first that is not in status. */
typedef struct neat_named_value {
    const char *name;
    double value;
} neat_named_value;
int neat_check_probabilities(const neat_named_value *p, int n, neatm_status *status);
int neat_check_finite(const neat_named_value *v, int n, neatm_status *status);
#define NEAT_COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* How many offspring each species gets: in proportion to share[i], summing to exactly total; a
 * negative share gets none. Remainders go to the largest fractions, ties to the lower index. */
void neat_allocate_offspring(const double *share, int n, int total, int *out);

#endif
