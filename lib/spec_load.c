/* Reading spec files: libyaml documents flattened into dotted keys, includes merged under the
 * including file's keys, then --set overrides on top. */
#include "spec_internal.h"
#include "spec_schema.h"
#include "util.h"

#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>
#include <yaml.h>

#define MAX_INCLUDE_DEPTH 32
#define MAX_SPEC_BYTES (16 * 1024 * 1024)
/* Includes may name a file more than once (that is no cycle), so a few short files could
 * otherwise make one load read exponentially many: this caps the files read per load. */
#define MAX_SPEC_FILES 1000
/* YAML nested deeper than this is refused before libyaml builds it: its scanner does work
 * proportional to the open flow collections for every token, quadratic in the depth, and a
 * spec needs two levels. */
#define MAX_YAML_DEPTH 64
/* libyaml's loader looks every anchor and alias up among the anchors so far, quadratic in
 * their number; a spec has some 70 keys, so more than this is no spec. */
#define MAX_YAML_ANCHORS 1000

typedef struct leaf {
    const spec_key *key;
    spec_value value;
} leaf;

typedef struct loader {
    leaf *leaves;
    int n_leaves, cap_leaves;
    char **files;            /* names used in messages, owned here */
    int n_files;
    int files_read;          /* spec files opened so far, includes counted */
    int include_failed;      /* an include could not be read: stop there (its keys are missing,
                              * and every error after it would follow from that) */
    char *stack[MAX_INCLUDE_DEPTH]; /* real paths of the files being read, for cycles */
    int depth;
    neatm_diag *diag;
} loader;

static const char *keep_file_name(loader *ld, const char *name)
{
    /* Every --set shares one "--set": 60,000 of them must not make 60,000 copies, each by a
     * realloc one longer (quadratic, and a minute under AddressSanitizer). */
    if (ld->n_files > 0 && !strcmp(ld->files[ld->n_files - 1], name))
        return ld->files[ld->n_files - 1];
    ld->files = neatm_xrealloc(ld->files, (size_t)(ld->n_files + 1) * sizeof(char *));
    ld->files[ld->n_files] = neatm_xstrdup(name);
    return ld->files[ld->n_files++];
}

static void free_value(spec_value *v)
{
    for (int i = 0; i < v->n_items; i++)
        free(v->items[i]);
    free(v->items);
}

/* A later value for the same key replaces the earlier one: the deep merge of includes. */
static void set_leaf(loader *ld, const spec_key *key, spec_value value)
{
    for (int i = 0; i < ld->n_leaves; i++) {
        if (ld->leaves[i].key == key) {
            free_value(&ld->leaves[i].value);
            ld->leaves[i].value = value;
            return;
        }
    }
    if (ld->n_leaves == ld->cap_leaves) {
        ld->cap_leaves = ld->cap_leaves ? 2 * ld->cap_leaves : 32;
        ld->leaves = neatm_xrealloc(ld->leaves, (size_t)ld->cap_leaves * sizeof *ld->leaves);
    }
    ld->leaves[ld->n_leaves].key = key;
    ld->leaves[ld->n_leaves].value = value;
    ld->n_leaves++;
}

static int mark_line(yaml_mark_t m)
{
    return (int)m.line + 1;
}

static int mark_col(yaml_mark_t m)
{
    return (int)m.column + 1;
}

/* YAML text to parse, and where its messages point: FILE:LINE:COL, or for a --set value
 * (set_col > 0, its column after "KEY=") --set:1:COL, as its command-line argument is one line. */
typedef struct yaml_source {
    const char *file;
    const unsigned char *text;
    size_t len;
    int set_col;
    const char *prefix;          /* "" for a file, "KEY: " for a --set value */
} yaml_source;

static int source_line(const yaml_source *src, yaml_mark_t m)
{
    return src->set_col ? 1 : mark_line(m);
}

static int source_col(const yaml_source *src, yaml_mark_t m)
{
    if (!src->set_col)
        return mark_col(m);
    return src->set_col + (m.line == 0 ? (int)m.column : 0);
}

static char *scalar_text(yaml_node_t *node)
{
    char *s = neatm_xmalloc(node->data.scalar.length + 1);
    memcpy(s, node->data.scalar.value, node->data.scalar.length);
    s[node->data.scalar.length] = '\0';
    return s;
}

/* A value node into a spec_value: a scalar, or a sequence of scalars. */
static int read_value(loader *ld, yaml_document_t *doc, yaml_node_t *node,
                      const yaml_source *src, const char *path, spec_value *out)
{
    memset(out, 0, sizeof *out);
    out->file = src->file;
    out->line = source_line(src, node->start_mark);
    out->col = source_col(src, node->start_mark);
    if (node->type == YAML_SCALAR_NODE) {
        out->n_items = 1;
        out->items = neatm_xmalloc(sizeof(char *));
        out->items[0] = scalar_text(node);
        return 0;
    }
    if (node->type == YAML_SEQUENCE_NODE) {
        out->is_sequence = 1;
        yaml_node_item_t *it = node->data.sequence.items.start;
        int n = (int)(node->data.sequence.items.top - it);
        out->items = neatm_xcalloc((size_t)(n ? n : 1), sizeof(char *));
        for (int i = 0; i < n; i++) {
            yaml_node_t *item = yaml_document_get_node(doc, it[i]);
            if (!item || item->type != YAML_SCALAR_NODE) {
                yaml_mark_t at = item ? item->start_mark : node->start_mark;
                diag_add(ld->diag, src->file, source_line(src, at), source_col(src, at),
                         "%s: list items must be plain values", path);
                free_value(out);
                return -1;
            }
            out->items[out->n_items++] = scalar_text(item);
        }
        return 0;
    }
    diag_add(ld->diag, src->file, out->line, out->col, "%s expects a value, got a mapping", path);
    return -1;
}

static void report_unknown(loader *ld, const char *file, int line, int col, const char *path)
{
    /* Past the messages kept, the error is only counted: no suggestion to look for. */
    const char *close = diag_full(ld->diag) ? NULL : spec_schema_suggest(path);
    char shown[SPEC_EXCERPT_SIZE];
    spec_excerpt(path, shown);
    if (close)
        diag_add(ld->diag, file, line, col, "unknown key '%s' (did you mean '%s'?)", shown,
                 close);
    else
        diag_add(ld->diag, file, line, col, "unknown key '%s'", shown);
}

/* One key of a mapping, for finding repeated ones by sorting. */
typedef struct key_ref {
    const unsigned char *text;
    size_t len;
    int index;                   /* its pair's place in the mapping */
} key_ref;

static unsigned long long key_comparisons;

unsigned long long spec_load_key_comparisons(void)
{
    return key_comparisons;
}

/* By text, then by place, so the first of equal keys sorts first. */
static int compare_keys(const void *a, const void *b)
{
    const key_ref *x = a, *y = b;
    key_comparisons++;
    int c = memcmp(x->text, y->text, x->len < y->len ? x->len : y->len);
    if (c == 0)
        c = (x->len > y->len) - (x->len < y->len);
    if (c == 0)
        c = (x->index > y->index) - (x->index < y->index);
    return c;
}

/* duplicate[i] = 1 for every pair whose key repeats an earlier key of the mapping: n log n,
 * so that a mapping of a million keys takes no 10^12 comparisons. */
static char *find_duplicates(yaml_document_t *doc, const yaml_node_pair_t *pairs, int n)
{
    char *duplicate = neatm_xcalloc((size_t)(n ? n : 1), 1);
    key_ref *keys = neatm_xmalloc((size_t)(n ? n : 1) * sizeof *keys);
    int m = 0;
    for (int i = 0; i < n; i++) {
        yaml_node_t *k = yaml_document_get_node(doc, pairs[i].key);
        if (k->type == YAML_SCALAR_NODE)
            keys[m++] = (key_ref){k->data.scalar.value, k->data.scalar.length, i};
    }
    qsort(keys, (size_t)m, sizeof *keys, compare_keys);
    for (int i = 1; i < m; i++)
        if (keys[i].len == keys[i - 1].len && !memcmp(keys[i].text, keys[i - 1].text, keys[i].len))
            duplicate[keys[i].index] = 1;
    free(keys);
    return duplicate;
}

static void flatten(loader *ld, yaml_document_t *doc, yaml_node_t *map, const char *prefix,
                    const yaml_source *src)
{
    const char *file = src->file;
    yaml_node_pair_t *pairs = map->data.mapping.pairs.start;
    int n = (int)(map->data.mapping.pairs.top - pairs);
    char *duplicate = find_duplicates(doc, pairs, n);
    for (int i = 0; i < n; i++) {
        yaml_node_t *k = yaml_document_get_node(doc, pairs[i].key);
        yaml_node_t *v = yaml_document_get_node(doc, pairs[i].value);
        if (k->type != YAML_SCALAR_NODE) {
            diag_add(ld->diag, file, mark_line(k->start_mark), mark_col(k->start_mark),
                     "keys must be plain names");
            continue;
        }
        char *name = scalar_text(k);
        size_t len = strlen(prefix) + strlen(name) + 2;
        char *path = neatm_xmalloc(len);
        snprintf(path, len, "%s%s%s", prefix, *prefix ? "." : "", name);
        const spec_key *key = spec_schema_lookup(path);
        spec_value value;
        char shown[SPEC_EXCERPT_SIZE];
        if (duplicate[i]) {
            diag_add(ld->diag, file, mark_line(k->start_mark), mark_col(k->start_mark),
                     "duplicate key '%s'", spec_excerpt(path, shown));
        } else if (!*prefix && strcmp(name, "include") == 0) {
            /* handled before the other keys */
        } else if (key) {
            if (read_value(ld, doc, v, src, path, &value) == 0)
                set_leaf(ld, key, value);
        } else if (spec_schema_is_section(path)) {
            if (v->type == YAML_MAPPING_NODE)
                flatten(ld, doc, v, path, src);
            else
                diag_add(ld->diag, file, mark_line(v->start_mark), mark_col(v->start_mark),
                         "'%s' is a section: expected a mapping of its keys", path);
        } else {
            report_unknown(ld, file, mark_line(k->start_mark), mark_col(k->start_mark), path);
        }
        free(path);
        free(name);
    }
    free(duplicate);
}

static void load_file(loader *ld, const char *path, const char *written, const char *from_file,
                      int from_line, int from_col);

/* Where `include: written` in file points: an absolute path as it is; a relative one in the
 * including file's folder, else, if it is not there, among the installed specs
 * (NEATM_SPECS_DIR), so that a spec anywhere may include table1.spec. Caller frees. */
static char *include_target(const char *file, const char *written)
{
    if (written[0] == '/')
        return neatm_xstrdup(written);
    const char *slash = strrchr(file, '/');
    int dir_len = slash ? (int)(slash - file) + 1 : 0;
    size_t len = (size_t)dir_len + strlen(written) + 1;
    char *beside = neatm_xmalloc(len);
    snprintf(beside, len, "%.*s%s", dir_len, file, written);
#ifdef NEATM_SPECS_DIR
    if (access(beside, F_OK) != 0) {
        char *installed = neatm_path_join(NEATM_SPECS_DIR, written);
        if (access(installed, F_OK) == 0) {
            free(beside);
            return installed;
        }
        free(installed);
    }
#endif
    return beside;
}

static void load_includes(loader *ld, yaml_document_t *doc, yaml_node_t *root,
                          const yaml_source *src)
{
    const char *file = src->file;
    yaml_node_pair_t *pairs = root->data.mapping.pairs.start;
    int n = (int)(root->data.mapping.pairs.top - pairs);
    for (int i = 0; i < n; i++) {
        yaml_node_t *k = yaml_document_get_node(doc, pairs[i].key);
        if (k->type != YAML_SCALAR_NODE || k->data.scalar.length != 7 ||
            memcmp(k->data.scalar.value, "include", 7) != 0)
            continue;
        spec_value v;
        if (read_value(ld, doc, yaml_document_get_node(doc, pairs[i].value), src, "include", &v))
            return;
        for (int j = 0; j < v.n_items && !ld->include_failed; j++) {
            char *target = include_target(file, v.items[j]);
            load_file(ld, target, v.items[j], file, v.line, v.col);
            free(target);
        }
        free_value(&v);
        return;
    }
}

static int event_anchors(const yaml_event_t *e)
{
    switch (e->type) {
    case YAML_ALIAS_EVENT:
        return 1;
    case YAML_SCALAR_EVENT:
        return e->data.scalar.anchor != NULL;
    case YAML_SEQUENCE_START_EVENT:
        return e->data.sequence_start.anchor != NULL;
    case YAML_MAPPING_START_EVENT:
        return e->data.mapping_start.anchor != NULL;
    default:
        return 0;
    }
}

/* A pass over the events, which libyaml makes in time linear in the text, refusing what would
 * make its loader slow (nesting deeper than MAX_YAML_DEPTH, more than MAX_YAML_ANCHORS anchors
 * and aliases) and a second document, which the load would silently ignore. Syntax errors are
 * left to the load, which reports them. Returns 0 if src may be loaded. */
static int yaml_precheck(loader *ld, const yaml_source *src)
{
    yaml_parser_t parser;
    yaml_event_t e;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_string(&parser, src->text, src->len);
    int depth = 0, anchors = 0, documents = 0, rc = 0, done = 0;
    while (!done && rc == 0 && yaml_parser_parse(&parser, &e)) {
        int line = source_line(src, e.start_mark), col = source_col(src, e.start_mark);
        anchors += event_anchors(&e);
        if (e.type == YAML_SEQUENCE_START_EVENT || e.type == YAML_MAPPING_START_EVENT)
            depth++;
        else if (e.type == YAML_SEQUENCE_END_EVENT || e.type == YAML_MAPPING_END_EVENT)
            depth--;
        else if (e.type == YAML_DOCUMENT_START_EVENT)
            documents++;
        done = e.type == YAML_STREAM_END_EVENT;
        if (depth > MAX_YAML_DEPTH) {
            diag_add(ld->diag, src->file, line, col,
                     "%sYAML nested deeper than %d levels (a spec needs two)", src->prefix,
                     MAX_YAML_DEPTH);
            rc = -1;
        } else if (anchors > MAX_YAML_ANCHORS) {
            diag_add(ld->diag, src->file, line, col, "%smore than %d YAML anchors and aliases",
                     src->prefix, MAX_YAML_ANCHORS);
            rc = -1;
        } else if (documents > 1) {
            diag_add(ld->diag, src->file, line, col,
                     "%sa second YAML document: a spec is one document", src->prefix);
            rc = -1;
        }
        yaml_event_delete(&e);
    }
    yaml_parser_delete(&parser);
    return rc;
}

/* src as a YAML document, or -1 with the reason reported. */
static int parse_yaml(loader *ld, const yaml_source *src, yaml_document_t *doc)
{
    if (yaml_precheck(ld, src))
        return -1;
    yaml_parser_t parser;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_string(&parser, src->text, src->len);
    int ok = yaml_parser_load(&parser, doc);
    if (!ok) {
        yaml_mark_t m = parser.problem_mark;
        /* libyaml's words for a tab where indentation is read do not say "tab". */
        int tab = m.index < src->len && src->text[m.index] == '\t';
        if (tab)
            diag_add(ld->diag, src->file, source_line(src, m), source_col(src, m),
                     "%sa tab: tabs are not allowed in YAML indentation; indent with spaces",
                     src->prefix);
        else
            diag_add(ld->diag, src->file, source_line(src, m), source_col(src, m),
                     "%sYAML syntax error: %s%s%s%s", src->prefix,
                     parser.problem ? parser.problem : "?", parser.context ? " (" : "",
                     parser.context ? parser.context : "", parser.context ? ")" : "");
    }
    yaml_parser_delete(&parser);
    return ok ? 0 : -1;
}

/* The whole of an open spec file, or NULL if it is larger than a spec may be. */
static unsigned char *read_spec_text(loader *ld, FILE *in, const char *file, size_t *len)
{
    long size = fseek(in, 0, SEEK_END) == 0 ? ftell(in) : -1;
    if (size > MAX_SPEC_BYTES) {
        diag_add(ld->diag, file, 1, 1, "spec larger than %d bytes", MAX_SPEC_BYTES);
        return NULL;
    }
    rewind(in);
    size_t cap = size > 0 ? (size_t)size : 0; /* what fits: a file growing meanwhile is cut */
    unsigned char *text = neatm_xmalloc(cap + 1);
    *len = fread(text, 1, cap, in);
    return text;
}

static void report_at_include(loader *ld, const char *from_file, int from_line, int from_col,
                              const char *path, const char *msg, const char *written)
{
    ld->include_failed = 1;
    int before = ld->diag->count;
    if (from_file)
        diag_add(ld->diag, from_file, from_line, from_col, "cannot include '%s': %s", written,
                 msg);
    else
        diag_add(ld->diag, path, 1, 1, "cannot open spec: %s", msg);
    if (ld->diag->count > before) /* kept, not only counted: a file that cannot be read */
        ld->diag->records[before].code = NEATM_STATUS_IO;
}

/* written: the path as the include line spells it, for messages. */
static void load_file(loader *ld, const char *path, const char *written, const char *from_file,
                      int from_line, int from_col)
{
    char real[PATH_MAX];
    if (ld->files_read >= MAX_SPEC_FILES) {
        ld->include_failed = 1;
        if (ld->files_read++ == MAX_SPEC_FILES) /* once: the rest would repeat it */
            diag_add(ld->diag, from_file, from_line, from_col,
                     "cannot include '%s': a spec may read at most %d files with its includes",
                     written, MAX_SPEC_FILES);
        return;
    }
    ld->files_read++;
    const char *file = keep_file_name(ld, path);
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        /* A FIFO or a device (include: /dev/zero) would never end. */
        report_at_include(ld, from_file, from_line, from_col, path, "not a regular file",
                          written);
        return;
    }
    FILE *in = fopen(path, "rb");
    if (!in || !realpath(path, real)) {
        int e = errno;
        report_at_include(ld, from_file, from_line, from_col, path, strerror(e), written);
        if (in)
            fclose(in);
        return;
    }
    for (int i = 0; i < ld->depth; i++) {
        if (strcmp(ld->stack[i], real) == 0) {
            ld->include_failed = 1;
            diag_add(ld->diag, from_file, from_line, from_col,
                     "include cycle: '%s' is already being read", written);
            fclose(in);
            return;
        }
    }
    if (ld->depth == MAX_INCLUDE_DEPTH) {
        ld->include_failed = 1;
        diag_add(ld->diag, from_file, from_line, from_col, "includes nested too deeply");
        fclose(in);
        return;
    }
    size_t len = 0;
    unsigned char *text = read_spec_text(ld, in, file, &len);
    fclose(in);
    if (!text)
        return;
    ld->stack[ld->depth++] = neatm_xstrdup(real);
    yaml_source src = {file, text, len, 0, ""};
    yaml_document_t doc;
    if (parse_yaml(ld, &src, &doc) == 0) {
        yaml_node_t *root = yaml_document_get_root_node(&doc);
        if (root && root->type == YAML_MAPPING_NODE) {
            load_includes(ld, &doc, root, &src);
            flatten(ld, &doc, root, "", &src);
        } else if (root && !(root->type == YAML_SCALAR_NODE && root->data.scalar.length == 0)) {
            diag_add(ld->diag, file, mark_line(root->start_mark), mark_col(root->start_mark),
                     "a spec must be a mapping of keys to values");
        }
        yaml_document_delete(&doc);
    }
    free(text);
    free(ld->stack[--ld->depth]);
}

/* "KEY=VALUE" from the command line; VALUE is read as YAML, so lists work too. */
static void load_override(loader *ld, const char *text)
{
    const char *file = keep_file_name(ld, "--set");
    const char *eq = strchr(text, '=');
    char shown[SPEC_EXCERPT_SIZE];
    if (!eq || eq == text) {
        diag_add(ld->diag, file, 1, 1, "expected KEY=VALUE, got '%s'",
                 spec_excerpt(text, shown));
        return;
    }
    char *path = neatm_xmalloc((size_t)(eq - text) + 1);
    memcpy(path, text, (size_t)(eq - text));
    path[eq - text] = '\0';
    const spec_key *key = spec_schema_lookup(path);
    if (!key) {
        report_unknown(ld, file, 1, 1, path);
        free(path);
        return;
    }
    int value_col = (int)(eq - text) + 2;
    char *prefix = neatm_xmalloc(strlen(path) + 3);
    sprintf(prefix, "%s: ", path);
    yaml_source src = {file, (const unsigned char *)(eq + 1), strlen(eq + 1), value_col, prefix};
    yaml_document_t doc;
    if (parse_yaml(ld, &src, &doc) == 0) {
        yaml_node_t *root = yaml_document_get_root_node(&doc);
        spec_value value;
        if (!root) {
            diag_add(ld->diag, file, 1, value_col, "%s: empty value", path);
        } else if (read_value(ld, &doc, root, &src, path, &value) == 0) {
            set_leaf(ld, key, value);
        }
        yaml_document_delete(&doc);
    }
    free(prefix);
    free(path);
}

static const spec_value *locate_leaf(void *ctx, const char *path)
{
    const loader *ld = ctx;
    for (int i = 0; i < ld->n_leaves; i++)
        if (strcmp(ld->leaves[i].key->path, path) == 0)
            return &ld->leaves[i].value;
    return NULL;
}

/* The task first (it resets the task's parameters to their defaults), then the spec's own
 * keys and those of its task. A key of another task is an error at its value, unless the
 * task itself was wrong: then its keys cannot be judged. */
static void apply_leaves(const loader *ld, neatm_spec *spec, neatm_diag *diag)
{
    const spec_key *task_key = spec_schema_find("task");
    int task_ok = 1;
    for (int i = 0; i < ld->n_leaves; i++) {
        if (ld->leaves[i].key == task_key) {
            int before = diag->count + diag->omitted;
            spec_schema_apply(task_key, &ld->leaves[i].value, spec, diag);
            task_ok = diag->count + diag->omitted == before;
        }
    }
    for (int i = 0; i < ld->n_leaves; i++) {
        const spec_key *key = ld->leaves[i].key;
        const spec_value *v = &ld->leaves[i].value;
        const neatm_task *owner = spec_schema_owner(key);
        if (key == task_key)
            continue;
        if (owner) {
            key = spec_schema_find_task(spec->task, key->path);
            if (!key && task_ok)
                diag_add(diag, v->file, v->line, v->col, "%s is a key of task %s, and this "
                         "spec's task is %s", ld->leaves[i].key->path, owner->name,
                         spec->task->name);
            if (!key)
                continue;
        }
        spec_schema_apply(key, v, spec, diag);
    }
}

static void spec_name_from_path(const char *path, char *name, size_t size)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    snprintf(name, size, "%s", base);
    char *dot = strrchr(name, '.');
    if (dot && dot != name)
        *dot = '\0';
}

int neatm_spec_load(const char *path, const char *const *overrides, int n_overrides,
                    neatm_spec *out, neatm_diag *diag)
{
    loader ld;
    memset(&ld, 0, sizeof ld);
    ld.diag = diag;
    load_file(&ld, path, path, NULL, 0, 0);
    for (int i = 0; i < n_overrides && !ld.include_failed; i++)
        load_override(&ld, overrides[i]);

    neatm_spec spec = neatm_default_spec();
    spec_name_from_path(path, spec.name, sizeof spec.name);
    if (!ld.include_failed) /* else the missing file's keys would make errors of their own */
        apply_leaves(&ld, &spec, diag);
    if (diag->count == 0) {
        spec_where where = {path, locate_leaf, &ld};
        spec_schema_check(&spec, &where, diag);
    }

    for (int i = 0; i < ld.n_leaves; i++)
        free_value(&ld.leaves[i].value);
    free(ld.leaves);
    for (int i = 0; i < ld.n_files; i++)
        free(ld.files[i]);
    free(ld.files);
    if (diag->count)
        return -1;
    *out = spec;
    return 0;
}
