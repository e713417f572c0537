/* neatm run's progress on stderr: on a terminal one live line; otherwise (a cluster job's
 * log) one line per generation, like neat-python's StdOutReporter, so a log is never silent
 * for long; at the end, a table of each method's runs. */
#ifndef NEATM_CLI_PROGRESS_H
#define NEATM_CLI_PROGRESS_H

#include <neatm/neatm.h>

#include <stdio.h>

#define PROGRESS_MAX_RUNS 100000 /* spec key runs' limit */

typedef struct progress_method {
    const char *name;
    int runs, solved;
    double *best;                /* each finished run's best fitness */
    double best_sum_generations;
} progress_method;

typedef struct progress_display {
    FILE *out;
    int tty;                     /* a live line, redrawn */
    int drew_line;               /* the live line is on screen, unfinished */
    int n_methods;
    progress_method methods[NEATM_MAX_METHODS];
} progress_display;

progress_display progress_display_for(FILE *out, int tty);
/* A neatm_progress_fn: ctx is a progress_display. */
void progress_show(void *ctx, const neatm_progress *p);
/* Ends the live line, and prints the table of the runs finished (if any). */
void progress_finish(progress_display *d);

#endif
