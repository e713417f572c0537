/* The key reference: every spec key with its type, default, limits and help, as text for
 * `neatm help spec`, as Markdown for docs/spec.md, or as troff for the man page neatm-spec(5).
 * All three come from the tables the loader checks values against, so none can go stale. */
#include "spec_schema.h"
#include "util.h"

#include <math.h>
#include <string.h>

typedef struct key_line {
    const char *type;
    char limits[512];
    char value[256];
} key_line;

static void format_bound(double x, char *buf, size_t size)
{
    if (isinf(x))
        snprintf(buf, size, "%sinf", x < 0 ? "-" : "");
    else
        snprintf(buf, size, "%g", x);
}

static void join_names(const char *const *names, char *buf, size_t size)
{
    buf[0] = '\0';
    for (int i = 0; names[i]; i++) {
        size_t n = strlen(buf);
        snprintf(buf + n, size - n, "%s%s", i ? ", " : "", names[i]);
    }
}

static void describe(const spec_key *key, const neatm_spec *spec, key_line *k)
{
    char lo[32], hi[32], names[400];
    spec_schema_format(key, spec, k->value, sizeof k->value);
    switch ((int)key->type) {
    case SPEC_INT:
        k->type = "integer";
        snprintf(k->limits, sizeof k->limits, "[%.0f, %.0f]", key->min, key->max);
        return;
    case SPEC_SEED:
        k->type = "integer";
        snprintf(k->limits, sizeof k->limits, "[0, 2^64 - 1]");
        return;
    case SPEC_DOUBLE:
        k->type = "number";
        format_bound(key->min, lo, sizeof lo);
        format_bound(key->max, hi, sizeof hi);
        snprintf(k->limits, sizeof k->limits, "%s%s, %s%s", key->min_open ? "(" : "[", lo, hi,
                 key->max_open ? ")" : "]");
        return;
    case SPEC_BOOL:
        k->type = "boolean";
        snprintf(k->limits, sizeof k->limits, "true or false");
        return;
    case SPEC_ENUM:
        k->type = "name";
        join_names(key->names, names, sizeof names);
        snprintf(k->limits, sizeof k->limits, "one of %s", names);
        return;
    case SPEC_DIST:
        k->type = "distribution";
        snprintf(k->limits, sizeof k->limits,
                 "gaussian(mean, sigma), cauchy(x0, gamma) or uniform(a, b)");
        return;
    case SPEC_TASK:
        k->type = "name";
        names[0] = '\0';
        for (int t = 0; t < neatm_task_count(); t++) {
            size_t n = strlen(names);
            snprintf(names + n, sizeof names - n, "%s%s", t ? ", " : "", neatm_task_at(t)->name);
        }
        snprintf(k->limits, sizeof k->limits, "a registered task: %s", names);
        return;
    case SPEC_METHODS:
    default:
        k->type = "list";
        join_names(key->names, names, sizeof names);
        snprintf(k->limits, sizeof k->limits, "1 to %d of %s", NEATM_MAX_METHODS, names);
        return;
    }
}

/* Text for a terminal: the help wrapped at 79 columns under the key. */
static void write_wrapped(FILE *out, const char *text, const char *indent)
{
    size_t width = 79 - strlen(indent), col = 0;
    fputs(indent, out);
    while (*text) {
        size_t word = strcspn(text, " ");
        if (col > 0 && col + 1 + word > width) {
            neatm_fprintf(out, "\n%s", indent);
            col = 0;
        } else if (col > 0) {
            fputc(' ', out);
            col++;
        }
        neatm_fprintf(out, "%.*s", (int)word, text);
        col += word;
        text += word;
        text += strspn(text, " ");
    }
    fputc('\n', out);
}

/* troff: a line starting with '.' or '\'' would be a request, a backslash an escape. */
static void write_troff(FILE *out, const char *text)
{
    if (text[0] == '.' || text[0] == '\'')
        fputs("\\&", out);
    for (; *text; text++) {
        if (*text == '\\')
            fputs("\\e", out);
        else if (*text == '-')
            fputs("\\-", out);
        else
            fputc(*text, out);
    }
}

static void write_key(FILE *out, neatm_reference_format format, const spec_key *key,
                      const neatm_spec *spec)
{
    key_line k;
    describe(key, spec, &k);
    const char *help = key->help && key->help[0] ? key->help : "(no help given)";
    switch (format) {
    case NEATM_REFERENCE_MARKDOWN:
        neatm_fprintf(out, "| `%s` | %s | `%s` | %s | %s |\n", key->path, k.type, k.value, k.limits,
                      help);
        return;
    case NEATM_REFERENCE_MAN:
        neatm_fprintf(out, ".TP\n.B %s\n", key->path);
        neatm_fprintf(out, "%s, default ", k.type);
        write_troff(out, k.value);
        fputs("; ", out);
        write_troff(out, k.limits);
        fputs(".\n.br\n", out);
        write_troff(out, help);
        fputc('\n', out);
        return;
    case NEATM_REFERENCE_TEXT:
    default:
        neatm_fprintf(out, "  %s = %s   (%s: %s)\n", key->path, k.value, k.type, k.limits);
        write_wrapped(out, help, "      ");
        return;
    }
}

static void write_section(FILE *out, neatm_reference_format format, const char *title,
                          const char *about)
{
    switch (format) {
    case NEATM_REFERENCE_MARKDOWN:
        neatm_fprintf(out, "\n## %s\n\n%s\n\n", title, about);
        return;
    case NEATM_REFERENCE_MAN:
        fputs(".SH ", out);
        write_troff(out, title);
        fputs("\n", out);
        write_troff(out, about);
        fputs("\n", out);
        return;
    case NEATM_REFERENCE_TEXT:
    default:
        neatm_fprintf(out, "\n%s\n", title);
        write_wrapped(out, about, "  ");
        return;
    }
}

static void write_table_head(FILE *out, neatm_reference_format format)
{
    if (format == NEATM_REFERENCE_MARKDOWN)
        fputs("| key | type | default | limits | meaning, unit and source |\n"
              "|---|---|---|---|---|\n",
              out);
}

/* The language itself, before its keys (docs/model.md 8.8). */
static const char *const language[] = {
    "A spec is one YAML mapping. A key is written nested (`neat:` then `  population: 150`) "
    "or dotted (`neat.population: 150`); an unknown key, a value of the wrong type or out of "
    "its limits is an error at FILE:LINE:COL, with the closest key when one is near. YAML's "
    "indentation takes spaces: a tab is an error.",
    "include: FILE, or a list [A, B], reads those specs first, in order; every key after them "
    "overrides theirs (a deep merge: `sim: {steps: 100}` changes sim.steps alone). A relative "
    "path is looked for beside the including spec, then among the installed specs "
    "(PREFIX/share/neatm/specs, so `include: table1.spec` works anywhere). An include that "
    "cannot be read is the one error reported.",
    "Numbers may be written as expressions: + - * / and parentheses over numbers, pi, and "
    "degrees (`pi/2`, `-pi`, `40deg`, `2 * pi / 3`). A distribution is `uniform(a, b)`, "
    "`gaussian(mean, sigma)` or `cauchy(x0, gamma)`. Lists are YAML's: `methods: [neatm, "
    "neat]`. Booleans are true or false.",
    "On the command line --set KEY=VALUE sets a key on top of the file (VALUE is read as YAML: "
    "--set methods=[neat] works); `neatm show SPEC` prints the resolved spec with every "
    "default filled in, which loads again as it is; `neatm validate SPEC` lists every error.",
    NULL,
};

static const char example[] =
    "# My experiment: the paper's environment 3, shorter, with a cost of a body.\n"
    "include: table2_env3.spec      # the paper's settings and its block mix\n"
    "runs: 5\n"
    "generations: 60\n"
    "sim:\n"
    "  steps: 3000\n"
    "energy:\n"
    "  capacity: 4000              # a battery per robot (docs/model.md 11)\n"
    "  per_sensor: 0.2\n"
    "neatm:\n"
    "  fov_max: 120deg\n"
    "  position_dist: cauchy(0, pi/8)\n";

static void write_language(FILE *out, neatm_reference_format format)
{
    write_section(out, format, "THE LANGUAGE", language[0]);
    for (int k = 1; language[k]; k++) {
        if (format == NEATM_REFERENCE_MAN) {
            fputs(".PP\n", out);
            write_troff(out, language[k]);
            fputs("\n", out);
        } else if (format == NEATM_REFERENCE_MARKDOWN) {
            neatm_fprintf(out, "%s\n\n", language[k]);
        } else {
            fputs("\n", out);
            write_wrapped(out, language[k], "  ");
        }
    }
    if (format == NEATM_REFERENCE_MAN) {
        fputs(".PP\nAn example:\n.nf\n", out);
        write_troff(out, example);
        fputs(".fi\n", out);
    } else if (format == NEATM_REFERENCE_MARKDOWN) {
        neatm_fprintf(out, "An example:\n\n```yaml\n%s```\n", example);
    } else {
        fputs("\n  An example:\n\n", out);
        for (const char *line = example; *line;) {
            const char *end = strchr(line, '\n');
            neatm_fprintf(out, "    %.*s\n", (int)(end - line), line);
            line = end + 1;
        }
    }
}

void neatm_spec_write_reference(FILE *out, neatm_reference_format format)
{
    neatm_spec spec = neatm_default_spec();
    write_language(out, format);
    write_section(out, format, "THE SPEC'S OWN KEYS",
                  "Every task has these. The default is what a spec that does not set the key "
                  "gets (the paper's values are in specs/table1.spec). Sources: Table I or a "
                  "section of the paper, NEAT (Stanley and Miikkulainen 2002, and its code), "
                  "the authors' code (docs/model.md), or ours.");
    write_table_head(out, format);
    for (int i = 0; i < spec_schema_count(); i++)
        write_key(out, format, spec_schema_at(i), &spec);
    for (int t = 0; t < neatm_task_count(); t++) {
        const neatm_task *task = neatm_task_at(t);
        char title[128], about[512];
        snprintf(title, sizeof title, "TASK %s", task->name);
        snprintf(about, sizeof about, "task: %s, %s.%s", task->name,
                 task->help ? task->help : "", task->n_params ? "" : " No keys of its own.");
        write_section(out, format, title, about);
        if (task->n_params == 0 || neatm_spec_set_task(&spec, task->name))
            continue;
        write_table_head(out, format);
        for (int i = 0; i < task->n_params; i++)
            write_key(out, format, &task->params[i], &spec);
    }
}
