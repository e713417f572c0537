/* neatm bench, kept apart from argv parsing. */
#ifndef NEATM_CLI_BENCH_H
#define NEATM_CLI_BENCH_H

#include <stdio.h>

/* Runs every case with lifetimes of `steps` steps, single-threaded (repeating lifetimes for
 * at least min_seconds) and with `threads` threads (0: all cores); prints JSON to out.
 * Returns 0, or 1 if a case could not be set up. */
int bench_main(int steps, int threads, double min_seconds, FILE *out);

#endif
