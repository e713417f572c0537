/* The table of every spec key: its type, limits and place in neatm_spec. */
#ifndef NEATM_SPEC_SCHEMA_H
#define NEATM_SPEC_SCHEMA_H

#include "neatm/spec.h"
#include "neatm/task.h"

#include <stddef.h>

/* A key is a task's (neatm/task.h), offset into its parameter struct, or one of the spec's
 * own, offset into neatm_spec. The spec's own have two more types. */
typedef neatm_param spec_key;
#define SPEC_INT NEATM_PARAM_INT
#define SPEC_SEED NEATM_PARAM_SEED
#define SPEC_DOUBLE NEATM_PARAM_DOUBLE
#define SPEC_BOOL NEATM_PARAM_BOOL
#define SPEC_ENUM NEATM_PARAM_ENUM
#define SPEC_DIST NEATM_PARAM_DIST
#define SPEC_METHODS ((neatm_param_type)100) /* the methods list */
#define SPEC_TASK ((neatm_param_type)101)    /* a registered task's name */

/* A value as the YAML gave it: one scalar, or a sequence of scalars. */
typedef struct spec_value {
    int is_sequence;
    int n_items;
    char **items;
    const char *file;
    int line, col;
} spec_value;

/* One of the spec's own keys, or NULL. */
const spec_key *spec_schema_find(const char *path);
/* A key of task t, or NULL. */
const spec_key *spec_schema_find_task(const neatm_task *t, const char *path);
/* The spec's own key, else the first registered task's of that path, or NULL. */
const spec_key *spec_schema_lookup(const char *path);
/* The registered task whose key this is, or NULL for the spec's own. */
const neatm_task *spec_schema_owner(const spec_key *key);
/* Is path a section (a prefix of some key, the spec's or a task's, followed by '.')? */
int spec_schema_is_section(const char *path);
/* The known key or section closest to path, or NULL if none is close. */
const char *spec_schema_suggest(const char *path);
/* Convert and range-check a value into spec; errors go to diag at the value's mark. */
void spec_schema_apply(const spec_key *key, const spec_value *value, neatm_spec *spec,
                       neatm_diag *diag);
/* Where the spec set each key, for the messages of checks that involve several. */
typedef struct spec_where {
    const char *file;            /* the spec, for what no key of it set */
    /* The value the spec gave the key of this path, or NULL if it kept the default. */
    const spec_value *(*locate)(void *ctx, const char *path);
    void *ctx;
} spec_where;

/* Checks that involve several keys, after all are applied; each message points at the value
 * of one of the keys involved. */
void spec_schema_check(const neatm_spec *spec, const spec_where *where, neatm_diag *diag);

/* The spec's own keys, in order: key i of spec_schema_count() (for the key reference). */
int spec_schema_count(void);
const spec_key *spec_schema_at(int i);
/* Key's value in spec as the YAML writer writes it. */
void spec_schema_format(const spec_key *key, const neatm_spec *spec, char *buf, size_t size);

#endif
