/* The table of every spec key: its type, limits and place in neatm_spec. */
#ifndef NEATM_SPEC_SCHEMA_H
#define NEATM_SPEC_SCHEMA_H

#include "neatm/spec.h"

#include <stddef.h>

typedef enum spec_type {
    SPEC_INT,
    SPEC_SEED,
    SPEC_DOUBLE,
    SPEC_BOOL,
    SPEC_ENUM,
    SPEC_DIST,
    SPEC_METHODS
} spec_type;

typedef struct spec_key {
    const char *path;              /* dotted, e.g. "neat.population" */
    spec_type type;
    size_t offset;                 /* into neatm_spec */
    double min, max;               /* for numbers */
    int min_open, max_open;        /* exclusive bounds */
    const char *const *names;      /* for enums, NULL-terminated */
    const char *help;
} spec_key;

/* A value as the YAML gave it: one scalar, or a sequence of scalars. */
typedef struct spec_value {
    int is_sequence;
    int n_items;
    char **items;
    const char *file;
    int line, col;
} spec_value;

const spec_key *spec_schema_find(const char *path);
/* Is path a section (a prefix of some key followed by '.')? */
int spec_schema_is_section(const char *path);
/* The known key or section closest to path, or NULL if none is close. */
const char *spec_schema_suggest(const char *path);
/* Convert and range-check a value into spec; errors go to diag at the value's mark. */
void spec_schema_apply(const spec_key *key, const spec_value *value, neatm_spec *spec,
                       neatm_diag *diag);
/* Where the spec set each key, for the messages of checks that involve several. */
typedef struct spec_where {
    const char *file;            /* the spec, for what no key of it set */
    /* The value the spec gave key, or NULL if it kept the default. */
    const spec_value *(*locate)(void *ctx, const spec_key *key);
    void *ctx;
} spec_where;

/* Checks that involve several keys, after all are applied; each message points at the value
 * of one of the keys involved. */
void spec_schema_check(const neatm_spec *spec, const spec_where *where, neatm_diag *diag);

#endif
