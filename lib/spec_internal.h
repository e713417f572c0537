/* The pieces of the spec loader: value syntax and the key schema. */
#ifndef NEATM_SPEC_INTERNAL_H
#define NEATM_SPEC_INTERNAL_H

#include "neatm/spec.h"

#include <stddef.h>

/* A whole string as a number: decimal, `pi`, `40deg`, with + - * / and parentheses.
 * Returns 0 on success, else -1 with a reason in status. */
int spec_parse_number(const char *text, double *out, neatm_status *status);
/* `gaussian(m, s)`, `cauchy(x0, g)`, `uniform(a, b)`. */
int spec_parse_dist(const char *text, neatm_dist *out, neatm_status *status);
/* Shortest "%.Ng" that reads back as the same double. */
void spec_format_double(double v, char *buf, size_t size);
void spec_format_dist(const neatm_dist *d, char *buf, size_t size);

/* Levenshtein distance, for did-you-mean suggestions. */
int spec_edit_distance(const char *a, const char *b);

/* s as a message quotes it: whole if short, else its start and "...", so that a huge value
 * cannot push the reason out of the message. Returns buf. */
#define SPEC_EXCERPT_SIZE 64
const char *spec_excerpt(const char *s, char buf[SPEC_EXCERPT_SIZE]);

/* Adds "FILE:LINE:COL: message"; past NEATM_DIAG_MAX_MESSAGES it only counts the error. */
void diag_add(neatm_diag *diag, const char *file, int line, int col, const char *fmt, ...);
/* No more messages will be kept: work that only improves a message can be skipped. */
int diag_full(const neatm_diag *diag);

/* For tests: how many key comparisons the loader's duplicate-key check has made so far, to
 * bound its work (n log n in the keys of a mapping, not n^2). */
unsigned long long spec_load_key_comparisons(void);

#endif
