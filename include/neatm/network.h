/* A phenotype compiled once from a genome into flat arrays; activation is one pass with no
 * allocation. Feed-forward networks are evaluated in topological order; recurrent ones (NEAT
 * paper 5.2, double pole balancing without velocities) once per time step from their state. */
#ifndef NEATM_NETWORK_H
#define NEATM_NETWORK_H

#include "neatm/export.h"

#include "neatm/genome.h"

/* Opaque: compiled by the library, read through neatm_network_inputs and _outputs. */
typedef struct neatm_network neatm_network;

/* Compile a genome's enabled connections. Sigmoid 1/(1+exp(-slope*x)) on hidden and output
 * nodes. The genome must be acyclic (mutation keeps it so). */
NEATM_API neatm_network *neatm_network_compile(const neatm_genome *g, double slope);
/* The same for a genome whose links may form cycles (loops included) and leave outputs: every
 * hidden and output node, in node order. Each activation is one time step, as in NEAT's own
 * code: a node's new value comes from the inputs of this step and the other nodes' values of
 * the previous one (so a path through k hidden nodes answers k steps later). The state starts
 * at 0; neatm_network_reset sets it back, between trials. */
NEATM_API neatm_network *neatm_network_compile_recurrent(const neatm_genome *g, double slope);
/* Every node's value back to 0 (a recurrent network forgets its past; a feed-forward one has
 * none). */
NEATM_API void neatm_network_reset(neatm_network *net);
NEATM_API void neatm_network_destroy(neatm_network *net);
/* One pass: n_inputs values in, n_outputs values out. Both counts are the caller's buffer
 * sizes and must be the network's (neatm_network_inputs, neatm_network_outputs); on a
 * mismatch it returns -1 and touches nothing, else 0. */
NEATM_API int neatm_network_activate(neatm_network *net, const double *inputs, int n_inputs,
                           double *outputs, int n_outputs);

/* Its input nodes (in node-id order; the bias is not an input) and output nodes. */
NEATM_API int neatm_network_inputs(const neatm_network *net);
NEATM_API int neatm_network_outputs(const neatm_network *net);

#endif
