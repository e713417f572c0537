/* A feed-forward phenotype compiled once from a genome into flat, topologically ordered arrays;
 * activation is one pass with no allocation. */
#ifndef NEATM_NETWORK_H
#define NEATM_NETWORK_H

#include "neatm/export.h"

#include "neatm/genome.h"

typedef struct neatm_network {
    int n_inputs;        /* input nodes, in node-id order (the bias is not an input) */
    int n_outputs;       /* output nodes, in node-id order */
    int n_slots;         /* value slots: 0 bias, 1..n_inputs inputs, then computed nodes */
    int n_computed;      /* hidden and output nodes, in evaluation order */
    int *first_in;       /* n_computed + 1 offsets into in_slot / in_weight */
    int *in_slot;
    double *in_weight;
    int *output_slot;    /* n_outputs */
    double *value;       /* scratch, n_slots */
    double slope;
} neatm_network;

/* Compile a genome's enabled connections. Sigmoid 1/(1+exp(-slope*x)) on hidden and output
 * nodes. The genome must be acyclic (mutation keeps it so). */
NEATM_API neatm_network *neatm_network_compile(const neatm_genome *g, double slope);
NEATM_API void neatm_network_destroy(neatm_network *net);
/* One pass: n_inputs values in, n_outputs values out. Both counts are the caller's buffer
 * sizes and must be the network's (net->n_inputs, net->n_outputs); on a mismatch it returns
 * -1 and touches nothing, else 0. */
NEATM_API int neatm_network_activate(neatm_network *net, const double *inputs, int n_inputs,
                           double *outputs, int n_outputs);

#endif
