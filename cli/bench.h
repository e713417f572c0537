/* neatm bench, kept apart from argv parsing. */
#ifndef NEATM_CLI_BENCH_H
#define NEATM_CLI_BENCH_H

#include <stdio.h>

/* Runs every case with lifetimes of `steps` steps, single-threaded (repeating lifetimes for
 * at least min_seconds) and with `threads` threads (0: all cores); prints JSON to out.
 * only_case: if not NULL, the one case to run. Returns 0, 1 if a case could not be set up, or
 * 2 if there is no case of that name. */
int bench_main(int steps, int threads, double min_seconds, const char *only_case, FILE *out);

#endif
