/* When a run writes its checkpoint: every `checkpoint_generations` generations and/or when
 * `checkpoint_seconds` have passed since the last one, and always when it is stopped. A
 * synced checkpoint costs a write and an fsync: for a task as fast as XOR, as much as the
 * generation itself. */
#ifndef NEATM_RUN_CHECKPOINT_POLICY_H
#define NEATM_RUN_CHECKPOINT_POLICY_H

#include "neatm/spec.h"

typedef struct checkpoint_policy {
    int every_generations;   /* 0: not by count */
    double every_seconds;    /* 0: not by time */
    double last;             /* when the last was written (or the run started) */
} checkpoint_policy;

checkpoint_policy checkpoint_policy_of(const neatm_spec *spec, double now);
/* Is a checkpoint due after generation gen (counted from 0) finished at now? */
int checkpoint_policy_due(const checkpoint_policy *p, int gen, double now);
/* One was written at now. */
void checkpoint_policy_written(checkpoint_policy *p, double now);

#endif
