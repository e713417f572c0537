/* Experiment specs: YAML files (.spec) resolved into a plain struct with every default filled.
 * Errors are reported compiler-style, "FILE:LINE:COL: message", all of them at once. */
#ifndef NEATM_SPEC_H
#define NEATM_SPEC_H

#include "neatm/export.h"

#include "neatm/neat.h"
#include "neatm/sim.h"

#include <stdint.h>
#include <stdio.h>

#define NEATM_MAX_METHODS 2

typedef enum neatm_method {
    NEATM_METHOD_NEAT = 0,       /* controllers only, on the fixed Khepera III-like body */
    NEATM_METHOD_NEATM = 1       /* controllers and sensor morphology (NEAT-M) */
} neatm_method;

struct neatm_task;

/* Room for a task's parameter struct inside the spec (neatm/task.h). */
#define NEATM_TASK_PARAMS_SIZE 4096

/* A resolved spec. Make one with neatm_default_spec() or neatm_spec_load(). */
typedef struct neatm_spec {
    char name[128];          /* the spec file's name without directory and extension */
    const struct neatm_task *task; /* a registered task (neatm/task.h) */
    int n_methods;
    neatm_method methods[NEATM_MAX_METHODS];
    int runs;
    int generations;
    uint64_t seed;
    int threads;             /* 0: all cores */
    int stop_when_solved;    /* end a run at the first generation with a solution */
    double stop_at_fitness;  /* end a run once a generation's best fitness reaches it; 0: not */
    int checkpoint_generations; /* a run's checkpoint every this many generations; 0: not */
    double checkpoint_seconds;  /* also when this much wall time passed since the last; 0: not */
    neatm_neat_def neat;
    /* The task's own parameters (neatm_spec_params): its struct, aligned for any member. */
    union {
        long long align_ll;
        long double align_ld;
        void *align_p;
        unsigned char bytes[NEATM_TASK_PARAMS_SIZE];
    } task_params;
} neatm_spec;

/* Every error found while loading, one neatm_status each (neatm/status.h) with its file,
 * line and column, shown "FILE:LINE:COL: message": the first NEATM_DIAG_MAX_MESSAGES are
 * kept, the others only counted. Start from {0}; neatm_diag_free frees it. */
#define NEATM_DIAG_MAX_MESSAGES 50
typedef struct neatm_diag {
    int count;               /* records kept */
    neatm_status *records;
    int omitted;             /* errors found beyond those kept */
} neatm_diag;

NEATM_API void neatm_diag_free(neatm_diag *diag);
/* Each record as neatm_status_print shows it, then a line counting the omitted ones. */
NEATM_API void neatm_diag_print(const neatm_diag *diag, FILE *out);

NEATM_API neatm_spec neatm_default_spec(void);
/* Load path (following include:), then apply overrides "KEY=VALUE" in order. Returns 0 on
 * success; otherwise fills diag with every error found and returns -1. */
NEATM_API int neatm_spec_load(const char *path, const char *const *overrides, int n_overrides,
                    neatm_spec *out, neatm_diag *diag);
/* The resolved spec as YAML, every key present; loading it gives the same spec back. */
NEATM_API void neatm_spec_write(const neatm_spec *spec, FILE *out);
/* The name of names[0 .. n-1] closest to word (Levenshtein distance, the first of equals)
 * if it is within two edits, else NULL: the "did you mean" of spec keys, values and the
 * command's options. */
NEATM_API const char *neatm_closest_name(const char *word, const char *const *names, int n);

/* The keys whose values differ between two specs, comma-separated into out, leaving out the
 * keys listed in ignore (NULL-terminated). Returns how many differ. */
NEATM_API int neatm_spec_diff(const neatm_spec *a, const neatm_spec *b, const char *const *ignore,
                    char *out, size_t out_size);

/* The reference of every spec key, the spec's own then each registered task's: its type,
 * default, limits, meaning, unit and source. */
typedef enum neatm_reference_format {
    NEATM_REFERENCE_TEXT,        /* for a terminal: `neatm help spec` */
    NEATM_REFERENCE_MARKDOWN,    /* docs/spec.md */
    NEATM_REFERENCE_MAN          /* the body of the man page neatm-spec(5), in troff */
} neatm_reference_format;
NEATM_API void neatm_spec_write_reference(FILE *out, neatm_reference_format format);

NEATM_API const char *neatm_method_name(neatm_method method);
/* The name of the spec's task. */
NEATM_API const char *neatm_spec_task_name(const neatm_spec *spec);

#endif
