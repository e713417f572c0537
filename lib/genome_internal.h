/* The genome's and the network's layouts, inside the library (and its unit tests): callers
 * outside see only the typedefs of include/neatm/genome.h and network.h and their accessors. */
#ifndef NEATM_GENOME_INTERNAL_H
#define NEATM_GENOME_INTERNAL_H

#include "neatm/genome.h"
#include "neatm/network.h"

/* Node genes are kept sorted by id, connection genes by innovation number, sensor genes (and
 * the body's sensors with them) by node id (so that network inputs, in node order, follow
 * them). */
struct neatm_genome {
    int n_nodes, cap_nodes;
    int *node_id;
    uint8_t *node_kind;      /* neatm_node_kind */

    int n_conns, cap_conns;
    int64_t *innov;
    int *src, *dst;          /* node ids */
    double *weight;
    uint8_t *enabled;
    uint8_t *frozen;         /* never mutated nor removed: the fixed bias links */

    /* Morphology (NEAT-M and the fixed robots of NEAT); body.n_sensors 0 for other tasks.
     * The lowest input node is then the ground sensor. The body is the simulator's own struct
     * (sensors' type, bearing in [-pi, pi] that wraps, orientation in [-pi/2, pi/2] that
     * clamps; FOV and range per type), so a genome's body goes to a world as it is; each
     * cone sensor's gene is beside it, at the same index. */
    neatm_morphology body;
    neatm_sensor_gene sensor_genes[NEATM_MAX_SENSOR_GENES];

    double fitness;          /* mean over the genome's trials, set by evaluation */
    double score;            /* task performance, set by evaluation */
    int solved;
    double values[NEATM_TASK_VALUES]; /* the task's own measures (neatm_trial's), mean over
                                       * the genome's trials, set by evaluation */
};

struct neatm_network {
    int n_inputs;        /* input nodes, in node-id order (the bias is not an input) */
    int n_outputs;       /* output nodes, in node-id order */
    int n_slots;         /* value slots: 0 bias, 1..n_inputs inputs, then computed nodes */
    int n_computed;      /* hidden and output nodes, in evaluation order */
    int *first_in;       /* n_computed + 1 offsets into in_slot / in_weight */
    int *in_slot;
    double *in_weight;
    int *output_slot;    /* n_outputs */
    double *value;       /* scratch, n_slots; a recurrent network's state between steps */
    double slope;
    int recurrent;       /* compiled by neatm_network_compile_recurrent */
    double *next;        /* recurrent: the new values of a step, n_computed */
    double bias;         /* the bias node's value: 1 from compile; a def's neat.bias_value */
};

#endif
