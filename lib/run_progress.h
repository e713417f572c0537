/* What a progress report says of the generation just finished. */
#ifndef NEATM_RUN_PROGRESS_H
#define NEATM_RUN_PROGRESS_H

#include "neatm/experiment.h"
#include "run_results.h"

void run_progress_of_row(neatm_progress *p, const generation_row *row, const run_columns *cols,
                         int has_body);

#endif
