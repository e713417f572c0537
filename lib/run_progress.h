/* What a progress report says of the generation just finished. */
#ifndef NEATM_RUN_PROGRESS_H
#define NEATM_RUN_PROGRESS_H

#include "neatm/experiment.h"
#include "run_results.h"

void run_progress_of_row(neatm_progress *p, const generation_row *row, const run_columns *cols,
                         int has_body);
/* The generation's spread of fitness and its species (n of them, every role's). */
void run_progress_of_species(neatm_progress *p, const generation_row *row,
                             const neatm_species_stats *species, int n);

#endif
