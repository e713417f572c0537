/* Never lose a result: a run into a results folder that already holds results is refused,
 * unless it resumes them or is told to start over. */
#ifndef NEATM_RUN_FOLDER_H
#define NEATM_RUN_FOLDER_H

#include "neatm/status.h"

/* Before a run that does not resume writes anything into out_dir (locked by then): if the
 * results it would write over are there, refuse (NEATM_STATUS_INVALID, why in status), or
 * with force remove them (NEATM_STATUS_IO if one cannot be). The results are those of the
 * whole folder (summary.json, every DIR/METHOD/run-NN, also of runs beyond the spec's count),
 * or with only_run_dir (an --only run, sharing the folder with the others) that run folder's
 * alone. Files that are not neatm's are left where they are. */
int run_folder_claim(const char *out_dir, const char *only_run_dir, int force,
                     neatm_status *status);

#endif
