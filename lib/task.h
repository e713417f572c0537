/* A task turns a genome into behaviour and a fitness; the experiment runner picks one by the
 * spec's `task:` key. */
#ifndef NEATM_TASK_H
#define NEATM_TASK_H

#include "neatm/neat.h"
#include "neatm/spec.h"

typedef struct task_ops {
    const char *name;
    int n_inputs, n_outputs;
    neatm_evaluate_fn evaluate;
} task_ops;

const task_ops *task_xor(void);
const task_ops *task_for(neatm_task_kind kind);

#endif
