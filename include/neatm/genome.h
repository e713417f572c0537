/* A NEAT genome: node genes, connection genes and (NEAT-M) a body with its sensor genes. */
#ifndef NEATM_GENOME_H
#define NEATM_GENOME_H

#include "neatm/export.h"
#include "neatm/status.h"

#include "neatm/body.h"

#include <stdint.h>
#include <stdio.h>

typedef enum neatm_node_kind {
    NEATM_NODE_BIAS = 0,
    NEATM_NODE_INPUT = 1,
    NEATM_NODE_HIDDEN = 2,
    NEATM_NODE_OUTPUT = 3
} neatm_node_kind;

/* A genome has a sensor gene for each cone sensor of its body. */
#define NEATM_MAX_SENSOR_GENES NEATM_MAX_SENSORS

/* What only a genome knows of a cone sensor (NEAT-M): its historical marking and the input
 * node it drives. What the simulator needs too (its type, bearing, orientation, and the
 * type's FOV and range) is in the genome's body, at the same index. */
typedef struct neatm_sensor_gene {
    int id;              /* historical marking: the same id means the same sensor */
    int node;            /* its input node */
} neatm_sensor_gene;

/* How many measures of its own a task may report per trial (neatm_trial.values). */
#define NEATM_TASK_VALUES 4

/* Opaque, as its arrays are the library's to keep sorted and consistent: callers build a
 * genome with the functions below and read it through the accessors after them. */
typedef struct neatm_genome neatm_genome;

/* A node gene and a connection gene, as the accessors give them. */
typedef struct neatm_node_gene {
    int id;
    neatm_node_kind kind;
} neatm_node_gene;

typedef struct neatm_conn_gene {
    int64_t innov;       /* innovation number */
    int src, dst;        /* node ids */
    double weight;
    int enabled;
    int frozen;          /* never mutated nor removed: the fixed bias links */
} neatm_conn_gene;

/* An empty genome (no genes). */
NEATM_API neatm_genome *neatm_genome_create(void);
NEATM_API void neatm_genome_destroy(neatm_genome *g);
/* Make dst an exact copy of src, reusing dst's buffers. */
NEATM_API void neatm_genome_copy(neatm_genome *dst, const neatm_genome *src);
NEATM_API void neatm_genome_clear(neatm_genome *g);

/* Insert a node gene, keeping ids sorted; returns its index, or -1 if the id exists. */
NEATM_API int neatm_genome_add_node(neatm_genome *g, int id, neatm_node_kind kind);
/* Insert a connection gene, keeping innovations sorted; returns its index, or -1 (and adds
 * nothing) if src or dst names no node of the genome. */
NEATM_API int neatm_genome_add_conn(neatm_genome *g, int64_t innov, int src, int dst, double weight,
                          int enabled, int frozen);
NEATM_API void neatm_genome_remove_conn(neatm_genome *g, int index);
/* Remove a node gene and every connection into or out of it. */
NEATM_API void neatm_genome_remove_node(neatm_genome *g, int id);
/* Index of the node with this id, or -1. */
NEATM_API int neatm_genome_find_node(const neatm_genome *g, int id);
/* Index of the connection src -> dst, or -1. */
NEATM_API int neatm_genome_find_link(const neatm_genome *g, int src, int dst);
NEATM_API int neatm_genome_count_nodes(const neatm_genome *g, neatm_node_kind kind);
NEATM_API int neatm_genome_count_enabled(const neatm_genome *g);

/* Node genes are kept sorted by id, connection genes by innovation number, sensor genes by
 * node id (so that network inputs, in node order, follow them). Reading them, by index in
 * [0, count): an index outside gives a gene of zeros with id, innov, src and dst -1. */
NEATM_API int neatm_genome_node_count(const neatm_genome *g);
NEATM_API neatm_node_gene neatm_genome_node(const neatm_genome *g, int index);
NEATM_API int neatm_genome_conn_count(const neatm_genome *g);
NEATM_API neatm_conn_gene neatm_genome_conn(const neatm_genome *g, int index);

/* The body (NEAT-M and the fixed robots of NEAT; no sensors for other tasks): the
 * simulator's own struct, so it goes to a world as it is. The lowest input node is then the
 * ground sensor, and each cone sensor drives its own input node. */
NEATM_API neatm_morphology neatm_genome_morphology(const neatm_genome *g);
/* What only the genome knows of cone sensor index (in [0, body's n_sensors)): its id and
 * input node; -1 and -1 outside. */
NEATM_API neatm_sensor_gene neatm_genome_sensor_gene(const neatm_genome *g, int index);
/* Give g a body of body->n_sensors cone sensors, genes[s] the gene of body->sensors[s]
 * (genes may be NULL without sensors). 0, or -1 (and g unchanged) for no body, a count
 * outside [0, NEATM_MAX_SENSOR_GENES] or a sensor of a type the library does not have
 * (neatm_sensor_types); neatm_genome_check says whether the body fits the nodes. */
NEATM_API int neatm_genome_set_body(neatm_genome *g, const neatm_morphology *body,
                                    const neatm_sensor_gene *genes);

/* What evaluation found: the mean fitness, task score and values over the genome's trials
 * (value k in [0, NEATM_TASK_VALUES), else 0), and whether it solved the task. */
NEATM_API double neatm_genome_fitness(const neatm_genome *g);
NEATM_API double neatm_genome_score(const neatm_genome *g);
NEATM_API int neatm_genome_solved(const neatm_genome *g);
NEATM_API double neatm_genome_value(const neatm_genome *g, int k);
/* Mark a genome solved or not after evaluation (a caller's own solution rule, as the Python
 * runner's fitness_threshold): its champion file says so. */
NEATM_API void neatm_genome_set_solved(neatm_genome *g, int solved);

/* Every invariant the library relies on, so that a genome from outside (a file, a checkpoint,
 * a caller's code) can be compiled and run safely: node ids increasing and unique, kinds in
 * range, the bias first and alone, at least one output; connections between existing nodes,
 * into hidden or output nodes and not out of outputs, none twice, innovation numbers
 * increasing, finite weights, no cycle; sensor genes of known type with angles in their
 * limits, each driving its own input node other than the ground sensor (the lowest input),
 * sensors + 1 inputs in all, FOV in (0, pi] and range in (0, 1]. n_inputs and n_outputs are
 * what the caller's task needs, or 0 when any will do. Returns 0, or -1 with the first
 * problem in status (which may be NULL). */
NEATM_API int neatm_genome_check(const neatm_genome *g, int n_inputs, int n_outputs,
                                 neatm_status *status);
/* The same for the genome of a recurrent network (neat.recurrent): its connections may form
 * cycles, loops included, and may come out of outputs. */
NEATM_API int neatm_genome_check_recurrent(const neatm_genome *g, int n_inputs, int n_outputs,
                                           neatm_status *status);

/* Text format, exact round trip (weights as C99 hex floats), in the oldest version that holds
 * the genome: "neatm-genome 1" while its sensors are of the paper's two types (its body line
 * positional: `sensors N FOV_IR FOV_US RANGE_IR RANGE_US`), else "neatm-genome 2", whose body
 * lines name every parameter (`sensor id=0 type=light bearing=... orientation=... node=2`;
 * docs/model.md 3.12). */
NEATM_API int neatm_genome_write(const neatm_genome *g, FILE *out);
/* The same in a given version; -1 if that version cannot hold the genome (1 for a body with a
 * later type) or is unknown. */
NEATM_API int neatm_genome_write_version(const neatm_genome *g, int version, FILE *out);
/* Reads a genome and checks it (neatm_genome_check_recurrent with any number of inputs and
 * outputs: a file may hold a recurrent network; whoever runs it checks it fits, as a population
 * does with neat.recurrent); on failure returns NULL with why in status,
 * its line set where there is one (NEATM_STATUS_INVALID). */
NEATM_API neatm_genome *neatm_genome_read(FILE *in, neatm_status *status);
/* The genome's file at path, written under a temporary name and renamed (never half-written).
 * 0, or -1 with why in status (NEATM_STATUS_IO, the file named). */
NEATM_API int neatm_genome_save(const neatm_genome *g, const char *path, neatm_status *status);
/* The genome in words (network size, body, connections), and as a Graphviz digraph. */
NEATM_API int neatm_genome_describe(const neatm_genome *g, FILE *out);
NEATM_API int neatm_genome_dot(const neatm_genome *g, FILE *out);
NEATM_API neatm_genome *neatm_genome_load(const char *path, neatm_status *status);
/* A team's file (a heterogeneous team's champion.genome: its roles' genomes one after
 * another, role 0 first; a homogeneous champion is a team of one): up to max genomes into
 * team. Returns how many, or -1 with why in status, its file the path (nothing left
 * allocated). */
NEATM_API int neatm_team_load(const char *path, neatm_genome **team, int max, neatm_status *status);

#endif
