/* NEAT (Stanley & Miikkulainen 2002): a population of genomes evolved by speciation, fitness
 * sharing, crossover aligned by innovation number, and structural mutation. */
#ifndef NEATM_NEAT_H
#define NEATM_NEAT_H

#include "neatm/export.h"
#include "neatm/status.h"

#include "neatm/body.h"
#include "neatm/genome.h"
#include "neatm/network.h"
#include "neatm/rng.h"

typedef enum neatm_bias_mode {
    NEATM_BIAS_EVOLVABLE = 0, /* the bias is an ordinary source whose links evolve */
    NEATM_BIAS_FIXED = 1      /* bias -> each output at a fixed weight, never mutated */
} neatm_bias_mode;

typedef enum neatm_normalize {
    NEATM_NORMALIZE_NEAT = 0, /* divide E and D by the larger genome's size (1 under 20 genes) */
    NEATM_NORMALIZE_NONE = 1
} neatm_normalize;

/* How a child is varied (docs/model.md 6.13, 6.21). */
typedef enum neatm_variation {
    NEATM_VARIATION_INDEPENDENT = 0, /* crossover, then each operator with its own probability */
    NEATM_VARIATION_ONE_OPERATOR = 1 /* exactly one operator, drawn by the rates (Encog's) */
} neatm_variation;

/* Which genome of a generation takes a task's solution test (docs/model.md 6.23). */
typedef enum neatm_solution_candidate {
    NEATM_CANDIDATE_BEST = 0,    /* the generation's best genome */
    NEATM_CANDIDATE_SPECIES = 1  /* NEAT's: the champion of the best species not yet tried */
} neatm_solution_candidate;

/* What neat.weight_mutation is the probability of (docs/model.md 6.19). */
typedef enum neatm_weight_scope {
    NEATM_WEIGHT_SCOPE_CHILD = 0, /* all of a child's weights at once, none after a structural
                                   * change (NEAT's code) */
    NEATM_WEIGHT_SCOPE_GENE = 1   /* each weight of each child by itself (paper II-B) */
} neatm_weight_scope;

/* How a sensor leaves a body (docs/model.md 7.8). */
typedef enum neatm_remove_sensor {
    NEATM_REMOVE_SENSOR_OPERATOR = 0, /* the number mutation removes one half the time */
    NEATM_REMOVE_SENSOR_UNLINKED = 1  /* when link removal leaves its input unlinked (the
                                       * authors' code) */
} neatm_remove_sensor;

typedef enum neatm_morph_mode {
    NEATM_MORPH_NONE = 0,     /* no sensor genes (XOR, your own tasks) */
    NEATM_MORPH_FIXED = 1,    /* sensor genes copied from the body `fixed`, never mutated (NEAT) */
    NEATM_MORPH_EVOLVE = 2    /* sensor genes evolve (NEAT-M, paper section II) */
} neatm_morph_mode;

/* The NEAT-M extension: operators, limits and the extra terms of the paper's equation (1). */
typedef struct neatm_morph_def {
    neatm_morph_mode mode;
    double position_mutation;    /* p per offspring: one sensor's bearing or orientation */
    double fov_range_mutation;   /* p per offspring: one type's FOV or range */
    double number_mutation;      /* p per offspring: add or remove a sensor */
    neatm_dist position_dist;    /* perturbation of bearing / orientation (radians) */
    neatm_dist fov_range_dist;   /* perturbation of FOV (radians) / range (arena sides) */
    double add_ir;               /* a new sensor is IR with this p, else ultrasonic */
    double add_type[NEATM_MAX_SENSOR_TYPES]; /* a type beyond the paper's two: p that a new
                                  * sensor is of it (ultrasonic then has what IR and these
                                  * leave; entries 0 and 1 unused) */
    double new_link_density;     /* new sensor -> each output and hidden node */
    double weight_sigma[NEATM_MAX_SENSOR_TYPES]; /* new sensor links ~ N(0, sigma), per type */
    int start_sensors[NEATM_MAX_SENSOR_TYPES];   /* NEAT-M start: how many of each type; a
                                  * type beyond the paper's two is in use (drawn for, in the
                                  * columns) when it starts or can be added */
    int max_sensors;
    double min_spacing;          /* radians of rim between a new sensor and the others */
    double fov_min, fov_max, range_min, range_max;
    double c4, c5, c6, c7;       /* bearing, orientation, range, FOV coefficients */
    neatm_remove_sensor remove_sensor;
    int new_sensor_linked;       /* a new sensor always gets at least one link */
    /* One-operator variation: the body's operators' rates (beside the network's, in the
     * NEAT def), normalised with them by their sum. */
    double rate_position, rate_fov_range, rate_number;
    neatm_morphology fixed;      /* FIXED mode: the body, the simulator's own struct */
} neatm_morph_def;

/* Everything NEAT needs to know; make one with neatm_default_neat_def(). */
typedef struct neatm_neat_def {
    int n_inputs, n_outputs;
    int population;
    int trials;                  /* evaluations per genome; its fitness is their mean */
    int threads;                 /* evaluation threads, 0 to 4096; 0: OpenMP's default (every
                                  * core unless OMP_NUM_THREADS says otherwise) */

    neatm_bias_mode bias;
    double bias_weight;          /* the fixed bias weight */
    double initial_density;      /* probability of each input -> output link at start */
    neatm_dist weight_init;      /* start weights, and replacement draws */
    double weight_min, weight_max;

    double c1, c2, c3;           /* excess, disjoint, weight-difference coefficients */
    double compat_threshold;
    neatm_normalize normalize;
    int normalize_min_genes;

    int stagnation;              /* generations without improvement before a species dies */
    int elitism_min_size;        /* champion copied unchanged when a species has more members */
    double survival_threshold;   /* fraction of each species allowed to breed */

    double weight_mutation;      /* probability an offspring's weights are mutated */
    double weight_perturb;       /* per weight: perturbed with this p, else replaced */
    neatm_dist weight_perturb_dist;
    double disable_inherit;      /* a gene disabled in either parent stays disabled */
    double mutation_only;        /* fraction of offspring made by mutation alone */
    double mate_only;            /* fraction of crossover offspring left unmutated */
    double interspecies;         /* probability a mate comes from another species */
    double add_node, add_link, remove_link;
    neatm_weight_scope weight_mutation_scope;
    neatm_variation variation;
    /* One-operator variation: the rate of each operator, normalised by their sum with the
     * body's (morph.rate_*); weight_proportion is the share of links the weight operator's
     * small-sigma proportion row perturbs (docs/model.md 6.21). */
    double rate_crossover, rate_weights, rate_add_node, rate_add_link, rate_remove_link;
    double weight_proportion;
    double slope;                /* sigmoid steepness */
    int recurrent;               /* links may form cycles; networks keep state (NEAT paper 5.2) */
    neatm_morph_def morph;       /* mode NONE unless a task has a body */
    neatm_solution_candidate solution_candidate; /* who takes a task's solution test */
    double crossover_average;    /* p a crossover averages matching weights (NEAT's code) */
    int weights_after_failed_structure; /* 0: an add-node/link draw that adds nothing leaves
                                  * the weights alone too (NEAT's code) */
    int elitism_by_offspring;    /* 1: elitism_min_size counts a species' offspring, not its
                                  * members (NEAT's code) */
    int representative_champion; /* 1: a species' representative is its last champion, not a
                                  * random member (NEAT's code) */
    double bias_value;           /* the bias node's value (1; NEAT's code: 0.5) */
    int split_old_below;         /* add-node walks the oldest links first in genomes of fewer
                                  * links than this (15), else picks uniformly */
    int species_target;          /* > 0: the threshold moves by compat_adjust a generation
                                  * towards this many species (NEAT's code, commented out) */
    double compat_adjust;
    double elite_share;          /* > 0: a species of more than elitism_min_size members passes
                                  * on its best floor(elite_share x members), at most its
                                  * offspring, and the population's best always survives (Encog,
                                  * 0.3 in the authors' code); 0: its champion alone (6.12) */
    int reevaluate_elites;       /* 0: a genome passed on unchanged keeps its evaluation and is
                                  * not evaluated again (Encog; docs/model.md 6.12) */
} neatm_neat_def;

NEATM_API neatm_neat_def neatm_default_neat_def(void);
/* NEAT-M's operators and limits from the paper's Table I, mode NONE. */
NEATM_API neatm_morph_def neatm_default_morph_def(void);

/* The network a run of def evaluates g with: recurrent under def->recurrent, else
 * feed-forward (neatm_network_compile), at def->slope, its bias node at def->bias_value.
 * Whatever evaluates or replays a genome of a run compiles it here, so that a replay, a
 * team's collaborators and a task's own code drive the network the run drove. */
NEATM_API neatm_network *neatm_network_compile_for(const neatm_neat_def *def,
                                                   const neatm_genome *g);

/* What an evaluation reports for one trial of one genome. */
typedef struct neatm_eval {
    double fitness;              /* non-negative, larger is better */
    double score;                /* task performance, for reports */
    int solved;                  /* the task's success criterion was met */
} neatm_eval;

/* Which evaluation this is. rng is a stream private to (run seed, generation, genome, trial);
 * a task that wants common random numbers across genomes derives them from run_seed,
 * generation and trial. */
typedef struct neatm_trial {
    uint64_t run_seed;
    int generation;
    int genome_index;
    int trial;
    neatm_rng rng;
    /* A task's own measures of this trial (zero until it writes them), averaged over the
     * genome's trials into its genome's `values`, for the task's generations.csv columns. */
    double values[NEATM_TASK_VALUES];
} neatm_trial;

/* Evaluate one trial of a genome. Called concurrently from several threads with distinct
 * (genome, trial) pairs: it may only touch net (its own), trial, its locals and read ctx. */
typedef neatm_eval (*neatm_evaluate_fn)(void *ctx, neatm_network *net, const neatm_genome *g,
                                        neatm_trial *trial);

typedef struct neatm_population neatm_population;

/* Whether a def can make a population: population 1 to 10^6, inputs (without a body) and
 * outputs at least 1, probabilities in [0, 1], every number finite, weight_min <= weight_max,
 * enums known, and a body within the sensor limits. Returns 0, or -1 with the first problem
 * in status (which may be NULL). */
NEATM_API int neatm_neat_def_check(const neatm_neat_def *def, neatm_status *status);
/* A start population (generation 0), speciated. The def is copied. NULL if the def fails
 * neatm_neat_def_check (which says why). */
NEATM_API neatm_population *neatm_population_create(const neatm_neat_def *def, uint64_t seed);
NEATM_API void neatm_population_destroy(neatm_population *pop);

/* Evaluate every genome of the current generation, in parallel over (genome, trial) on the
 * def's threads (one: serially); results are the same for any number of threads. */
NEATM_API void neatm_population_evaluate(neatm_population *pop, neatm_evaluate_fn fn, void *ctx);
/* neatm_evaluate_fn for callers that cannot return a struct from a callback (Python's
 * ctypes): the result is written to out, which starts as {0, 0, 0}. The same concurrency rules. */
typedef void (*neatm_evaluate_into_fn)(void *ctx, neatm_network *net, const neatm_genome *g,
                                       neatm_trial *trial, neatm_eval *out);
/* neatm_population_evaluate through an evaluate_into function: the same trials, random
 * streams and results. Returns 0, or -1 (evaluating nothing) for a NULL pop or fn. */
NEATM_API int neatm_population_evaluate_into(neatm_population *pop, neatm_evaluate_into_fn fn,
                                             void *ctx);
/* How many genomes the last evaluation evaluated: the population's size, less the elites
 * that kept their evaluation (neat.reevaluate_elites false); 0 before the first. */
NEATM_API int neatm_population_evaluated(const neatm_population *pop);
/* Breed the next generation from the evaluated current one, and speciate it. */
NEATM_API void neatm_population_reproduce(neatm_population *pop);

NEATM_API int neatm_population_size(const neatm_population *pop);
NEATM_API int neatm_population_generation(const neatm_population *pop);
NEATM_API int neatm_population_species_count(const neatm_population *pop);
/* Members of species s (0 <= s < species_count) in the current generation. */
NEATM_API int neatm_population_species_size(const neatm_population *pop, int s);
/* The species index of genome i in the current generation. */
NEATM_API int neatm_population_species_of(const neatm_population *pop, int index);
/* The id of species s: an index changes as species die, the id stays while it lives. */
NEATM_API int neatm_population_species_id(const neatm_population *pop, int s);
NEATM_API const neatm_genome *neatm_population_genome(const neatm_population *pop, int index);
/* Best genome of the current (evaluated) generation; ties go to the lower index. */
NEATM_API int neatm_population_best_index(const neatm_population *pop);
/* The genome of the evaluated generation that takes the task's solution test, by the def's
 * solution_candidate (docs/model.md 6.23). Call it once a generation: under
 * NEATM_CANDIDATE_SPECIES it marks the species it picks as tried. */
NEATM_API int neatm_population_solution_candidate(neatm_population *pop);
/* Best genome seen so far, over all evaluated generations. */
NEATM_API const neatm_genome *neatm_population_champion(const neatm_population *pop);

/* A population's whole state as text ("population 2": genomes, species, innovation counters,
 * random state, weights as C99 hex floats), taken after create or reproduce, before evaluate:
 * read back with the same def, it goes on bit for bit as this one would have. Returns 0, or
 * -1 on a write error. */
NEATM_API int neatm_population_write(const neatm_population *pop, FILE *out);
/* Reads what neatm_population_write wrote (or version 1, before issue 25), checking it
 * against def (its size, every genome fitting def); NULL with the reason in status if it does
 * not. */
NEATM_API neatm_population *neatm_population_read(const neatm_neat_def *def, FILE *in,
                                                  neatm_status *status);

/* The compatibility distance: delta_n, plus the sensor terms of equation (1) when the def has
 * a morphology. */
NEATM_API double neatm_compatibility(const neatm_neat_def *def, const neatm_genome *a,
                           const neatm_genome *b);

#endif
