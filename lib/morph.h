/* NEAT-M's morphology operators, inside the library (and to the unit tests). */
#ifndef NEATM_MORPH_H
#define NEATM_MORPH_H

#include "neat_internal.h"
#include "neatm/task.h"

#include <stdio.h>

/* Input nodes the start genome has: the ground sensor and the start cone sensors (0 when the
 * def has no morphology). */
int morph_start_inputs(const neatm_morph_def *m);
/* Sensor genes of a start genome whose input nodes 1.. already exist. */
void morph_start(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g);
/* The operators; each returns 1 if it changed the genome. */
int morph_mutate_position(const neatm_morph_def *m, neatm_rng *rng, neatm_genome *g);
/* The authors' position operator: 1 or 2 sensors' bearings or orientations. */
int morph_mutate_positions(const neatm_morph_def *m, neatm_rng *rng, neatm_genome *g);
int morph_mutate_fov_range(const neatm_morph_def *m, neatm_rng *rng, neatm_genome *g);
int morph_add_sensor(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                     neatm_genome *g);
int morph_remove_sensor(neatm_rng *rng, neatm_genome *g);
/* All three with their probabilities (EVOLVE mode only). */
int morph_mutate(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                 neatm_genome *g);
/* c4 B + c5 O + c6 R + c7 F of equation (1). */
double morph_distance(const neatm_morph_def *m, const neatm_genome *a, const neatm_genome *b);
/* A bearing brought back into [-pi, pi]. */
double morph_wrap_bearing(double b);

/* The body's lines of a genome file (lib/morph_io.c), in format version 1 or 2, and the
 * oldest version that holds g's body. */
struct genome_reader;
int morph_write(const neatm_genome *g, int version, FILE *out);
int morph_read(struct genome_reader *r, neatm_genome *g);
int morph_oldest_version(const neatm_genome *g);

/* Is a sensor type in use by the def (drawn for, mutated, in the columns)? The paper's two
 * always; a later type when the def starts bodies with it, may add it, or fixes it. */
int morph_type_in_use(const neatm_morph_def *m, int type);
/* The types in use, in table order, into types; returns how many. */
int morph_types_in_use(const neatm_morph_def *m, int *types);

/* NEAT-M's sensor genes as an extension of the NEAT core (neat_extension.h). */
struct neat_extension;
extern const struct neat_extension morph_extension;

/* The body's columns in generations.csv and its values for an evaluated population: of each
 * sensor type in use (morph_column_types; the paper's two always) the best genome's sensors,
 * the population's mean, the best's FOV and range, 4 columns a type. Column k's name and
 * whether it is an integer: */
#define MORPH_MAX_COLUMNS (4 * NEATM_MAX_SENSOR_TYPES)
int morph_column_types(const neatm_morph_def *m, int *types);
void morph_column(const int *types, int k, char *name, size_t size, int *integer);
void morph_generation_values(const neatm_population *pop, const int *types, int n_types,
                             double *values);
/* The champion's sensors in summary.json: `, "sensors": [...]`. */
void morph_champion_json(const neatm_genome *g, FILE *out);

#endif
