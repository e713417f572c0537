/* Extensions of the NEAT core: genes of their own beside the network's, such as NEAT-M's
 * sensor genes (lib/morph_genes.c). The core (neat.c, mutation.c) calls every extension of the
 * table in lib/neat_extensions.c through these hooks and knows nothing of what the genes
 * mean. Each hook does nothing for a def that does not use the extension. */
#ifndef NEATM_NEAT_EXTENSION_H
#define NEATM_NEAT_EXTENSION_H

#include "neat_internal.h"

#include <stddef.h>
#include <stdio.h>

/* A genome file being read a line at a time (genome_io.c), for the extensions' lines. */
typedef struct genome_reader genome_reader;
/* The next line without its newline, or NULL (the reader's message is set then). */
const char *genome_reader_line(genome_reader *r);
/* The version of the file's format ("neatm-genome VERSION"). */
int genome_reader_version(const genome_reader *r);
/* Sets the message, "line N: " and the rest, and returns -1. */
int genome_reader_fail(genome_reader *r, const char *fmt, ...);
/* Numbers of a line: 0 and *end past the number, or -1 (out of [lo, hi], not finite). */
int genome_parse_long(const char *s, char **end, long long lo, long long hi, long long *out);
int genome_parse_double(const char *s, char **end, double *out);
int genome_only_space(const char *s);

typedef struct neat_extension {
    const char *name;
    /* Whether the def uses it. */
    int (*active)(const neatm_neat_def *def);
    /* Its part of neatm_neat_def_check: 0, or -1 with why in status. */
    int (*check_def)(const neatm_neat_def *def, neatm_status *status);
    /* The input nodes of a start genome when it decides them (a body's sensors), else 0. */
    int (*inputs)(const neatm_neat_def *def);
    /* Its genes of a start genome, whose nodes exist; may draw from rng. */
    void (*start)(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g);
    /* Its mutations of an offspring, after the network's; 1 if it changed the genome. */
    int (*mutate)(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                  neatm_genome *g);
    /* One-operator variation: its operators' rates into rates, returning how many (at most
     * NEAT_MAX_EXTENSION_OPS), and operator k of them applied to g (1 if it changed it). */
    int (*operators)(const neatm_neat_def *def, double *rates);
    int (*apply_operator)(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                          neatm_genome *g, int k);
    /* Link removal left node (an input) with no link. */
    void (*node_unlinked)(const neatm_neat_def *def, neatm_genome *g, int node);
    /* Its terms of the compatibility distance. */
    double (*distance)(const neatm_neat_def *def, const neatm_genome *a,
                       const neatm_genome *b);
    /* Does a genome read from outside carry its genes as the def wants? 0, or -1 and why. */
    int (*fits)(const neatm_neat_def *def, const neatm_genome *g, neatm_status *status);
    /* Are the genome's ids of its genes below the counters (a checkpoint's sanity)? */
    int (*below_counters)(const neatm_genome *g, const neatm_innovations *t);
    /* Its lines of every genome file, between the connections and "end", in that file
     * format's version, and back; and the oldest version that can hold the genome's genes. */
    int (*write)(const neatm_genome *g, int version, FILE *out);
    int (*read)(genome_reader *r, neatm_genome *g);
    int (*oldest_version)(const neatm_genome *g);
} neat_extension;

/* The table (lib/neat_extensions.c). */
extern const neat_extension *const neat_extensions[];
extern const int neat_n_extensions;

/* The hooks of every extension, as the core calls them. */
int neat_extensions_check_def(const neatm_neat_def *def, neatm_status *status);
int neat_extensions_inputs(const neatm_neat_def *def);
void neat_extensions_start(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g);
int neat_extensions_mutate(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                           neatm_genome *g);
int neat_extensions_operators(const neatm_neat_def *def, double *rates);
int neat_extensions_apply_operator(const neatm_neat_def *def, neatm_innovations *t,
                                   neatm_rng *rng, neatm_genome *g, int k);
void neat_extensions_node_unlinked(const neatm_neat_def *def, neatm_genome *g, int node);
double neat_extensions_distance(const neatm_neat_def *def, const neatm_genome *a,
                                const neatm_genome *b);
int neat_extensions_fit(const neatm_neat_def *def, const neatm_genome *g, neatm_status *status);
int neat_extensions_below_counters(const neatm_genome *g, const neatm_innovations *t);

#endif
