/* Reading spec files: libyaml documents flattened into dotted keys, includes merged under the
 * including file's keys, then --set overrides on top. */
#include "spec_internal.h"
#include "spec_schema.h"
#include "util.h"

#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <yaml.h>

#define MAX_INCLUDE_DEPTH 32
#define MAX_SPEC_BYTES (16 * 1024 * 1024)

typedef struct leaf {
    const spec_key *key;
    spec_value value;
} leaf;

typedef struct loader {
    leaf *leaves;
    int n_leaves, cap_leaves;
    char **files;            /* names used in messages, owned here */
    int n_files;
    char *stack[MAX_INCLUDE_DEPTH]; /* real paths of the files being read, for cycles */
    int depth;
    neatm_diag *diag;
} loader;

static const char *keep_file_name(loader *ld, const char *name)
{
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

static char *scalar_text(yaml_node_t *node)
{
    char *s = neatm_xmalloc(node->data.scalar.length + 1);
    memcpy(s, node->data.scalar.value, node->data.scalar.length);
    s[node->data.scalar.length] = '\0';
    return s;
}

/* A value node into a spec_value: a scalar, or a sequence of scalars. */
static int read_value(loader *ld, yaml_document_t *doc, yaml_node_t *node, const char *file,
                      const char *path, spec_value *out)
{
    memset(out, 0, sizeof *out);
    out->file = file;
    out->line = mark_line(node->start_mark);
    out->col = mark_col(node->start_mark);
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
                diag_add(ld->diag, file, mark_line(at), mark_col(at),
                         "%s: list items must be plain values", path);
                free_value(out);
                return -1;
            }
            out->items[out->n_items++] = scalar_text(item);
        }
        return 0;
    }
    diag_add(ld->diag, file, out->line, out->col, "%s expects a value, got a mapping", path);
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
                    const char *file)
{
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
        const spec_key *key = spec_schema_find(path);
        spec_value value;
        char shown[SPEC_EXCERPT_SIZE];
        if (duplicate[i]) {
            diag_add(ld->diag, file, mark_line(k->start_mark), mark_col(k->start_mark),
                     "duplicate key '%s'", spec_excerpt(path, shown));
        } else if (!*prefix && strcmp(name, "include") == 0) {
            /* handled before the other keys */
        } else if (key) {
            if (read_value(ld, doc, v, file, path, &value) == 0)
                set_leaf(ld, key, value);
        } else if (spec_schema_is_section(path)) {
            if (v->type == YAML_MAPPING_NODE)
                flatten(ld, doc, v, path, file);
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

static void load_includes(loader *ld, yaml_document_t *doc, yaml_node_t *root, const char *file)
{
    yaml_node_pair_t *pairs = root->data.mapping.pairs.start;
    int n = (int)(root->data.mapping.pairs.top - pairs);
    for (int i = 0; i < n; i++) {
        yaml_node_t *k = yaml_document_get_node(doc, pairs[i].key);
        if (k->type != YAML_SCALAR_NODE || k->data.scalar.length != 7 ||
            memcmp(k->data.scalar.value, "include", 7) != 0)
            continue;
        spec_value v;
        if (read_value(ld, doc, yaml_document_get_node(doc, pairs[i].value), file, "include",
                       &v))
            return;
        /* Included paths are relative to the including file's directory. */
        const char *slash = strrchr(file, '/');
        size_t dir_len = slash ? (size_t)(slash - file) + 1 : 0;
        for (int j = 0; j < v.n_items; j++) {
            size_t len = dir_len + strlen(v.items[j]) + 1;
            char *target = neatm_xmalloc(len);
            if (v.items[j][0] == '/')
                snprintf(target, len, "%s", v.items[j]);
            else
                snprintf(target, len, "%.*s%s", (int)dir_len, file, v.items[j]);
            load_file(ld, target, v.items[j], file, v.line, v.col);
            free(target);
        }
        free_value(&v);
        return;
    }
}

/* written: the path as the include line spells it, for messages. */
static void load_file(loader *ld, const char *path, const char *written, const char *from_file,
                      int from_line, int from_col)
{
    char real[PATH_MAX];
    const char *file = keep_file_name(ld, path);
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        /* A FIFO or a device (include: /dev/zero) would never end. */
        if (from_file)
            diag_add(ld->diag, from_file, from_line, from_col,
                     "cannot include '%s': not a regular file", written);
        else
            diag_add(ld->diag, path, 1, 1, "not a regular file");
        return;
    }
    FILE *in = fopen(path, "rb");
    if (!in || !realpath(path, real)) {
        int e = errno;
        if (from_file)
            diag_add(ld->diag, from_file, from_line, from_col, "cannot include '%s': %s", written,
                     strerror(e));
        else
            diag_add(ld->diag, path, 1, 1, "cannot open spec: %s", strerror(e));
        if (in)
            fclose(in);
        return;
    }
    for (int i = 0; i < ld->depth; i++) {
        if (strcmp(ld->stack[i], real) == 0) {
            diag_add(ld->diag, from_file, from_line, from_col,
                     "include cycle: '%s' is already being read", written);
            fclose(in);
            return;
        }
    }
    if (ld->depth == MAX_INCLUDE_DEPTH) {
        diag_add(ld->diag, from_file, from_line, from_col, "includes nested too deeply");
        fclose(in);
        return;
    }
    if (fseek(in, 0, SEEK_END) == 0 && ftell(in) > MAX_SPEC_BYTES) {
        diag_add(ld->diag, file, 1, 1, "spec larger than %d bytes", MAX_SPEC_BYTES);
        fclose(in);
        return;
    }
    rewind(in);
    ld->stack[ld->depth++] = neatm_xstrdup(real);

    yaml_parser_t parser;
    yaml_document_t doc;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, in);
    if (!yaml_parser_load(&parser, &doc)) {
        if (parser.context)
            diag_add(ld->diag, file, mark_line(parser.problem_mark), mark_col(parser.problem_mark),
                     "YAML syntax error: %s (%s)", parser.problem ? parser.problem : "?",
                     parser.context);
        else
            diag_add(ld->diag, file, mark_line(parser.problem_mark), mark_col(parser.problem_mark),
                     "YAML syntax error: %s", parser.problem ? parser.problem : "?");
    } else {
        yaml_node_t *root = yaml_document_get_root_node(&doc);
        if (root && root->type == YAML_MAPPING_NODE) {
            load_includes(ld, &doc, root, file);
            flatten(ld, &doc, root, "", file);
        } else if (root && !(root->type == YAML_SCALAR_NODE && root->data.scalar.length == 0)) {
            diag_add(ld->diag, file, mark_line(root->start_mark), mark_col(root->start_mark),
                     "a spec must be a mapping of keys to values");
        }
        yaml_document_delete(&doc);
    }
    yaml_parser_delete(&parser);
    fclose(in);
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
    const spec_key *key = spec_schema_find(path);
    if (!key) {
        report_unknown(ld, file, 1, 1, path);
        free(path);
        return;
    }
    int value_col = (int)(eq - text) + 2;
    yaml_parser_t parser;
    yaml_document_t doc;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_string(&parser, (const unsigned char *)(eq + 1), strlen(eq + 1));
    if (!yaml_parser_load(&parser, &doc)) {
        diag_add(ld->diag, file, 1, value_col + (int)parser.problem_mark.column,
                 "%s: YAML syntax error in value: %s", path, parser.problem ? parser.problem : "?");
    } else {
        yaml_node_t *root = yaml_document_get_root_node(&doc);
        spec_value value;
        if (!root) {
            diag_add(ld->diag, file, 1, value_col, "%s: empty value", path);
        } else if (read_value(ld, &doc, root, file, path, &value) == 0) {
            value.line = 1;
            value.col = value_col;
            set_leaf(ld, key, value);
        }
        yaml_document_delete(&doc);
    }
    yaml_parser_delete(&parser);
    free(path);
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
    for (int i = 0; i < n_overrides; i++)
        load_override(&ld, overrides[i]);

    neatm_spec spec = neatm_default_spec();
    spec_name_from_path(path, spec.name, sizeof spec.name);
    for (int i = 0; i < ld.n_leaves; i++)
        spec_schema_apply(ld.leaves[i].key, &ld.leaves[i].value, &spec, diag);
    if (diag->count == 0)
        spec_schema_check(&spec, path, diag);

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
