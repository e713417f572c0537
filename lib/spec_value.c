/* The value syntax of specs: arithmetic numbers with pi and degrees, and distributions. */
#include "spec_internal.h"
#include "util.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* Signs and parentheses nest by recursion: past this depth a value is refused, not a stack
 * overflow. No real value needs more than a few levels. */
#define MAX_EXPRESSION_DEPTH 64

typedef struct parser {
    const char *p;
    neatm_status *status;
    int failed;
    int depth;                   /* signs and parentheses open around the current factor */
} parser;

static void skip_space(parser *ps)
{
    while (*ps->p == ' ' || *ps->p == '\t')
        ps->p++;
}

static double fail(parser *ps, const char *msg)
{
    if (!ps->failed)
        neatm_error(ps->status, "%s", msg);
    ps->failed = 1;
    return 0.0;
}

static double parse_sum(parser *ps);
static double parse_factor(parser *ps);

/* One level deeper for a sign or a parenthesis: its factor (or sum) parsed, or a failure. */
static double parse_nested(parser *ps, double (*parse)(parser *))
{
    if (ps->depth == MAX_EXPRESSION_DEPTH)
        return fail(ps, "expression nested deeper than 64 levels of signs or parentheses");
    ps->depth++;
    double v = parse(ps);
    ps->depth--;
    return v;
}

/* factor := ('+'|'-') factor | '(' sum ')' | 'pi' | number ['deg'] */
static double parse_factor(parser *ps)
{
    skip_space(ps);
    if (*ps->p == '-' || *ps->p == '+') {
        int negative = *ps->p == '-';
        ps->p++;
        double v = parse_nested(ps, parse_factor);
        return negative ? -v : v;
    }
    if (*ps->p == '(') {
        ps->p++;
        double v = parse_nested(ps, parse_sum);
        if (ps->failed)
            return 0.0;
        skip_space(ps);
        if (*ps->p != ')')
            return fail(ps, "missing ')'");
        ps->p++;
        return v;
    }
    if (strncmp(ps->p, "pi", 2) == 0 && !isalnum((unsigned char)ps->p[2])) {
        ps->p += 2;
        return M_PI;
    }
    if (!isdigit((unsigned char)*ps->p) && *ps->p != '.')
        return fail(ps, "expected a number");
    char *end;
    errno = 0;
    double v = strtod(ps->p, &end);
    if (end == ps->p || errno == ERANGE || !isfinite(v))
        return fail(ps, "number out of range or malformed");
    /* strtod also reads "inf", "nan" and hex; we only got here on a digit or '.', and reject
     * hex so that "0x10" is not silently 16. */
    if (memchr(ps->p, 'x', (size_t)(end - ps->p)) || memchr(ps->p, 'X', (size_t)(end - ps->p)))
        return fail(ps, "hexadecimal numbers are not allowed");
    ps->p = end;
    if (strncmp(ps->p, "deg", 3) == 0 && !isalnum((unsigned char)ps->p[3])) {
        ps->p += 3;
        v *= M_PI / 180.0;
    }
    return v;
}

static double parse_product(parser *ps)
{
    double v = parse_factor(ps);
    while (!ps->failed) {
        skip_space(ps);
        char op = *ps->p;
        if (op != '*' && op != '/')
            return v;
        ps->p++;
        double rhs = parse_factor(ps);
        if (op == '/' && rhs == 0.0)
            return fail(ps, "division by zero");
        v = op == '*' ? v * rhs : v / rhs;
    }
    return v;
}

static double parse_sum(parser *ps)
{
    double v = parse_product(ps);
    while (!ps->failed) {
        skip_space(ps);
        char op = *ps->p;
        if (op != '+' && op != '-')
            return v;
        ps->p++;
        double rhs = parse_product(ps);
        v = op == '+' ? v + rhs : v - rhs;
    }
    return v;
}

int spec_parse_number(const char *text, double *out, neatm_status *status)
{
    parser ps = {text, status, 0, 0};
    double v = parse_sum(&ps);
    skip_space(&ps);
    if (!ps.failed && *ps.p != '\0')
        fail(&ps, "unexpected text after the number");
    if (!ps.failed && !isfinite(v))
        fail(&ps, "number out of range");
    if (ps.failed)
        return -1;
    *out = v;
    return 0;
}

static const struct {
    const char *name;
    neatm_dist_kind kind;
} dist_names[] = {
    {"gaussian", NEATM_DIST_GAUSSIAN},
    {"cauchy", NEATM_DIST_CAUCHY},
    {"uniform", NEATM_DIST_UNIFORM},
};

int spec_parse_dist(const char *text, neatm_dist *out, neatm_status *status)
{
    const char *open = strchr(text, '(');
    size_t len = strlen(text);
    while (len && isspace((unsigned char)text[len - 1]))
        len--;
    if (!open || len == 0 || text[len - 1] != ')') {
        neatm_error(status, "expected a distribution: gaussian(mean, sigma), "
                                "cauchy(x0, gamma) or uniform(a, b)");
        return -1;
    }
    size_t name_len = (size_t)(open - text);
    while (name_len && isspace((unsigned char)text[name_len - 1]))
        name_len--;
    int kind = -1;
    for (size_t i = 0; i < sizeof dist_names / sizeof dist_names[0]; i++)
        if (strlen(dist_names[i].name) == name_len && !strncmp(text, dist_names[i].name, name_len))
            kind = (int)dist_names[i].kind;
    if (kind < 0) {
        neatm_error(status, "unknown distribution '%.*s' (gaussian, cauchy or uniform)",
                    (int)name_len, text);
        return -1;
    }
    /* The two arguments: split at the comma outside any parentheses. */
    const char *args = open + 1, *args_end = text + len - 1, *comma = NULL;
    int depth = 0;
    for (const char *c = args; c < args_end; c++) {
        if (*c == '(')
            depth++;
        else if (*c == ')')
            depth--;
        else if (*c == ',' && depth == 0) {
            if (comma) {
                neatm_error(status, "a distribution takes exactly two arguments");
                return -1;
            }
            comma = c;
        }
    }
    if (!comma) {
        neatm_error(status, "a distribution takes exactly two arguments");
        return -1;
    }
    char *first = neatm_xmalloc((size_t)(comma - args) + 1);
    char *second = neatm_xmalloc((size_t)(args_end - comma));
    memcpy(first, args, (size_t)(comma - args));
    first[comma - args] = '\0';
    memcpy(second, comma + 1, (size_t)(args_end - comma - 1));
    second[args_end - comma - 1] = '\0';
    double a, b;
    int rc = 0;
    if (spec_parse_number(first, &a, status) || spec_parse_number(second, &b, status)) {
        neatm_status_prefix(status, "bad distribution argument: ");
        rc = -1;
    } else if (kind != NEATM_DIST_UNIFORM && b <= 0.0) {
        neatm_error(status, "the second argument (the spread) must be positive");
        rc = -1;
    } else if (kind == NEATM_DIST_UNIFORM && a > b) {
        neatm_error(status, "uniform(a, b) needs a <= b");
        rc = -1;
    } else {
        *out = neatm_dist_make((neatm_dist_kind)kind, a, b);
    }
    free(first);
    free(second);
    return rc;
}

void spec_format_double(double v, char *buf, size_t size)
{
    for (int digits = 1; digits <= 17; digits++) {
        snprintf(buf, size, "%.*g", digits, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    /* Keep it a float in YAML's eyes too: "1" stays "1" (our loader reads either). */
}

void spec_format_dist(const neatm_dist *d, char *buf, size_t size)
{
    char a[32], b[32];
    spec_format_double(d->a, a, sizeof a);
    spec_format_double(d->b, b, sizeof b);
    snprintf(buf, size, "%s(%s, %s)", dist_names[d->kind].name, a, b);
}

const char *neatm_closest_name(const char *word, const char *const *names, int n)
{
    const char *close = NULL;
    int best = 3; /* within two edits, the closest first */
    for (int i = 0; word && names && i < n; i++) {
        int d = names[i] ? spec_edit_distance(word, names[i]) : best;
        if (d < best) {
            best = d;
            close = names[i];
        }
    }
    return close;
}

int spec_edit_distance(const char *a, const char *b)
{
    size_t n = strlen(a), m = strlen(b);
    int *row = neatm_xmalloc((m + 1) * sizeof *row);
    for (size_t j = 0; j <= m; j++)
        row[j] = (int)j;
    for (size_t i = 1; i <= n; i++) {
        int diag = row[0];
        row[0] = (int)i;
        for (size_t j = 1; j <= m; j++) {
            int up = row[j];
            int cost = a[i - 1] == b[j - 1] ? 0 : 1;
            int best = diag + cost;
            if (up + 1 < best)
                best = up + 1;
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    int d = row[m];
    free(row);
    return d;
}

const char *spec_excerpt(const char *s, char buf[SPEC_EXCERPT_SIZE])
{
    size_t n = strlen(s);
    if (n < SPEC_EXCERPT_SIZE) {
        memcpy(buf, s, n + 1);
        return buf;
    }
    snprintf(buf, SPEC_EXCERPT_SIZE, "%.*s...", SPEC_EXCERPT_SIZE - 4, s);
    return buf;
}

int diag_full(const neatm_diag *diag)
{
    return diag->count >= NEATM_DIAG_MAX_MESSAGES;
}

void diag_add(neatm_diag *diag, const char *file, int line, int col, const char *fmt, ...)
{
    if (diag_full(diag)) {
        diag->omitted++; /* counted, not kept: a million bad keys cost no million messages */
        return;
    }
    diag->records = neatm_xrealloc(diag->records,
                                   (size_t)(diag->count + 1) * sizeof *diag->records);
    neatm_status *s = &diag->records[diag->count++];
    va_list ap;
    va_start(ap, fmt);
    neatm_status_vset(s, NEATM_STATUS_INVALID, fmt, ap);
    va_end(ap);
    neatm_status_locate(s, file, line, col);
}

void neatm_diag_free(neatm_diag *diag)
{
    free(diag->records);
    diag->records = NULL;
    diag->count = 0;
    diag->omitted = 0;
}

void neatm_diag_print(const neatm_diag *diag, FILE *out)
{
    for (int i = 0; i < diag->count; i++)
        neatm_status_print(&diag->records[i], out);
    if (diag->omitted)
        neatm_fprintf(out, "... and %d more error%s (only the first %d are listed)\n",
                      diag->omitted,
                      diag->omitted == 1 ? "" : "s", diag->count);
}
