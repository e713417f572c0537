/* Shared fixtures for the unit tests. */
#ifndef NEATM_TEST_HELPERS_H
#define NEATM_TEST_HELPERS_H

#include <check.h>
#include <neatm/neatm.h>

/* Run a suite and return an exit status for meson. */
int run_suite(Suite *s);
/* A fresh empty temporary directory (mkdtemp); caller frees the string. */
char *make_temp_dir(void);
/* rm -r dir: tests leave nothing in the temporary folder. */
void remove_tree(const char *dir);
/* Whole file as a string, or NULL; caller frees. */
char *read_text(const char *path);
/* generations.csv text without its last two columns (generation_seconds, wall_seconds: the
 * only ones that differ between two runs of one seed); caller frees. */
char *without_timing_columns(const char *csv);
/* Write text to path. */
void write_text(const char *path, const char *text);
/* A small gathering spec (both methods, 6 small and 2 medium blocks, short lifetimes). */
neatm_spec tiny_gathering_spec(int population, int epochs, int steps);
/* The default NEAT def with 2 inputs and 1 output. */
neatm_neat_def small_def(void);
/* The population's text (neat_population_write), newly allocated. */
char *population_text(const neatm_population *pop);
/* The genome's text in format version (0: the oldest that holds it), newly allocated; NULL
 * if that format cannot hold it. */
char *text_of(const neatm_genome *g, int version);
/* Do two genomes have the same nodes count and the same links (innovation, weight, enabled)? */
int same_genes(const neatm_genome *a, const neatm_genome *b);
/* A genome: bias 0, inputs 1..n_in, outputs after; no connections. */
neatm_genome *bare_genome(int n_in, int n_out);
/* The status as neatm_status_format puts it ("FILE:LINE: message"), in a buffer of the
 * helpers' own: valid until the next call. */
const char *status_text(const neatm_status *status);

#endif
