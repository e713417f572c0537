/* The built-in tasks. Adding one is a new file lib/task_NAME.c, defining
 * `const neatm_task *task_NAME(void)`, and its line in this table (plus the file in
 * lib/meson.build). */
#ifndef NEATM_TASKS_H
#define NEATM_TASKS_H

#include "neatm/task.h"

#define NEATM_BUILTIN_TASKS(X) \
    X(task_xor)                \
    X(task_gathering)          \
    X(task_pole_markov)        \
    X(task_pole_nonmarkov)

#define NEATM_DECLARE_TASK(name) const neatm_task *name(void);
NEATM_BUILTIN_TASKS(NEATM_DECLARE_TASK)
#undef NEATM_DECLARE_TASK

#endif
