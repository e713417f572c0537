/* The task registry: the built-in tasks of lib/tasks.h, then those a program registers. */
#include "neatm/task.h"
#include "neatm/version.h"
#include "spec_schema.h"
#include "tasks.h"
#include "util.h"

#include <ctype.h>
#include <string.h>

#define NEATM_TASK_ENTRY(name) name,
static const neatm_task *(*const builtin[])(void) = {NEATM_BUILTIN_TASKS(NEATM_TASK_ENTRY)};
#undef NEATM_TASK_ENTRY
#define N_BUILTIN ((int)(sizeof builtin / sizeof builtin[0]))

static const neatm_task *added[NEATM_MAX_TASKS];
static int n_added;

int neatm_task_count(void)
{
    return N_BUILTIN + n_added;
}

const neatm_task *neatm_task_at(int index)
{
    if (index < 0 || index >= neatm_task_count())
        return NULL;
    return index < N_BUILTIN ? builtin[index]() : added[index - N_BUILTIN];
}

const neatm_task *neatm_task_find(const char *name)
{
    for (int i = 0; name && i < neatm_task_count(); i++)
        if (strcmp(neatm_task_at(i)->name, name) == 0)
            return neatm_task_at(i);
    return NULL;
}

static size_t param_size(neatm_param_type type)
{
    switch (type) {
    case NEATM_PARAM_SEED:
        return sizeof(uint64_t);
    case NEATM_PARAM_DOUBLE:
        return sizeof(double);
    case NEATM_PARAM_DIST:
        return sizeof(neatm_dist);
    case NEATM_PARAM_INT:
    case NEATM_PARAM_BOOL:
    case NEATM_PARAM_ENUM:
    default:
        return sizeof(int);
    }
}

/* Each key inside the struct, of a known type, not one of the spec's own keys. */
static int check_params(const neatm_task *t, neatm_status *status)
{
    if (t->n_params < 0 || (t->n_params > 0 && !t->params))
        return neatm_error(status, "task %s: n_params %d without a params table",
                           t->name, t->n_params);
    for (int i = 0; i < t->n_params; i++) {
        const neatm_param *p = &t->params[i];
        if (!p->path || !p->path[0])
            return neatm_error(status, "task %s: key %d has no path", t->name, i);
        if ((int)p->type < NEATM_PARAM_INT || (int)p->type > NEATM_PARAM_DIST ||
            (p->type == NEATM_PARAM_ENUM && !p->names))
            return neatm_error(status, "task %s: key %s has an unknown type", t->name,
                               p->path);
        if (p->offset > t->params_size || param_size(p->type) > t->params_size - p->offset)
            return neatm_error(status, "task %s: key %s lies outside its %zu-byte "
                               "parameter struct", t->name, p->path, t->params_size);
        if (spec_schema_find(p->path) || spec_schema_is_section(p->path))
            return neatm_error(status, "task %s: key %s is one of the spec's own",
                               t->name, p->path);
    }
    return 0;
}

/* The size and version first: a struct of another layout cannot be read past its name. */
static int check_layout(const neatm_task *t, neatm_status *status)
{
    if (t->struct_size == sizeof(neatm_task) && t->version == NEATM_TASK_VERSION)
        return 0;
    return neatm_error(status, "task %.31s: its struct is %zu bytes, version %d, but "
                       "this neatm (%s) takes %zu bytes, version %d: build it against this "
                       "neatm's neatm/task.h, beginning it with NEATM_TASK_INIT",
                       t->name ? t->name : "(unnamed)", t->struct_size, t->version,
                       NEATM_VERSION, sizeof(neatm_task), NEATM_TASK_VERSION);
}

static int check_task(const neatm_task *t, neatm_status *status)
{
    if (!t)
        return neatm_error(status, "no task to register");
    if (check_layout(t, status))
        return -1;
    if (!t->name || !t->name[0] || strlen(t->name) > 31)
        return neatm_error(status, "a task needs a name of 1 to 31 characters");
    for (const char *c = t->name; *c; c++)
        if (!isalnum((unsigned char)*c) && *c != '_')
            return neatm_error(status, "task name '%s': letters, digits and '_' only",
                               t->name);
    if (neatm_task_find(t->name))
        return neatm_error(status, "a task named %s is registered already", t->name);
    if (n_added == NEATM_MAX_TASKS)
        return neatm_error(status, "at most %d tasks can be registered",
                           NEATM_MAX_TASKS);
    if (!t->evaluate)
        return neatm_error(status, "task %s has no evaluate function", t->name);
    if (t->params_size > NEATM_TASK_PARAMS_SIZE)
        return neatm_error(status, "task %s: its parameters (%zu bytes) exceed "
                           "NEATM_TASK_PARAMS_SIZE (%d)", t->name, t->params_size,
                           NEATM_TASK_PARAMS_SIZE);
    if ((!t->has_body && t->n_inputs < 1) || t->n_outputs < 1)
        return neatm_error(status, "task %s: needs at least one input and one output",
                           t->name);
    if (t->n_columns < 0 || t->n_columns > NEATM_MAX_TASK_COLUMNS ||
        (t->n_columns > 0 && (!t->columns || !t->generation_values)))
        return neatm_error(status, "task %s: 0 to %d columns, each named, with a "
                           "generation_values function", t->name, NEATM_MAX_TASK_COLUMNS);
    return check_params(t, status);
}

int neatm_task_register(const neatm_task *task, neatm_status *status)
{
    if (check_task(task, status))
        return -1;
    added[n_added++] = task;
    return 0;
}

int neatm_spec_set_task(neatm_spec *spec, const char *name)
{
    const neatm_task *t = neatm_task_find(name);
    if (!t)
        return -1;
    spec->task = t;
    memset(spec->task_params.bytes, 0, sizeof spec->task_params.bytes);
    if (t->defaults)
        t->defaults(spec->task_params.bytes);
    return 0;
}

void *neatm_spec_params(neatm_spec *spec)
{
    return spec->task_params.bytes;
}

const void *neatm_spec_params_const(const neatm_spec *spec)
{
    return spec->task_params.bytes;
}

const char *neatm_spec_task_name(const neatm_spec *spec)
{
    return spec->task ? spec->task->name : "?";
}
