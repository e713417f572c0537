/* neatm's exit statuses, in one table (cli/exit_status.c): the commands return these, the
 * run's status maps to them here, and the man page lists them from the table. */
#ifndef NEATM_EXIT_STATUS_H
#define NEATM_EXIT_STATUS_H

#include <stdio.h>

enum {
    EXIT_DONE = 0,
    EXIT_WRITE_FAILED = 1,   /* a file could not be written: the message names it and why */
    EXIT_USAGE = 2,          /* bad input (a spec, genome, checkpoint, folder) or usage */
    EXIT_BUSY = 3,           /* run: the results folder is in use by another neatm */
    EXIT_NO_PYTHON = 3,      /* report: no Python, a package or the analysis scripts */
    EXIT_REPLAY_DIFFERS = 4, /* replay ran, but not to the fitness the run recorded */
    EXIT_OUT_OF_MEMORY = 5,  /* the library's out-of-memory hook (neatm/memory.h) */
    EXIT_INTERNAL = 6,       /* a bug: something neatm made itself was refused */
    EXIT_INTERRUPTED = 130   /* run: Ctrl-C or SIGTERM, after a checkpoint */
};

/* The exit status of a library status code (neatm_status_code): what neatm_experiment_run
 * returns, and the code of any neatm_status the library filled. */
int cli_exit_of_status(int code);
/* The table, as the man page's EXIT STATUS section (troff). */
void cli_write_exit_statuses(FILE *out);

#endif
