/* The body's lines of a genome file (docs/model.md 3.12), between the connections and "end".
 *   version 1: "sensors N FOV_IR FOV_US RANGE_IR RANGE_US", then per sensor gene
 *              "ID TYPE BEARING ORIENTATION NODE": the paper's two types only, by position;
 *   version 2: "body sensors=N types=K", then K lines "type name=NAME fov=F range=R" (each
 *              type whose FOV or range was ever set or that a sensor has), then N lines
 *              "sensor id=ID type=NAME bearing=B orientation=O node=NODE": every parameter
 *              named, so that a new type breaks no earlier file.
 * Numbers are C99 hex floats, for exact round trips; a reader takes decimal too. */
#include "morph.h"
#include "neat_extension.h"
#include "sensor_types.h"
#include "util.h"

#include <string.h>

/* The names of the sensor types, "ir, ultrasonic, ...", for messages. */
static const char *type_list(char *list, size_t size)
{
    list[0] = '\0';
    for (int t = 0; t < SENSOR_TYPE_COUNT; t++)
        snprintf(list + strlen(list), size - strlen(list), "%s%s", t ? ", " : "",
                 sensor_rows[t]->name);
    return list;
}

/* Does the genome hold anything of type t: a sensor, or a FOV or range once drawn? */
static int type_present(const neatm_genome *g, int t)
{
    for (int s = 0; s < g->body.n_sensors; s++)
        if ((int)g->body.sensors[s].type == t)
            return 1;
    return g->body.fov[t] != 0.0 || g->body.range[t] != 0.0;
}

int morph_oldest_version(const neatm_genome *g)
{
    for (int t = NEATM_PAPER_SENSOR_TYPES; t < SENSOR_TYPE_COUNT; t++)
        if (type_present(g, t))
            return 2;
    return 1;
}

static void write_v1(const neatm_genome *g, FILE *out)
{
    neatm_fprintf(out, "sensors %d", g->body.n_sensors);
    for (int t = 0; t < NEATM_PAPER_SENSOR_TYPES; t++)
        neatm_fprintf(out, " %a", g->body.fov[t]);
    for (int t = 0; t < NEATM_PAPER_SENSOR_TYPES; t++)
        neatm_fprintf(out, " %a", g->body.range[t]);
    neatm_fprintf(out, "\n");
    for (int i = 0; i < g->body.n_sensors; i++)
        neatm_fprintf(out, "%d %s %a %a %d\n", g->sensor_genes[i].id,
                sensor_rows[g->body.sensors[i].type]->name, g->body.sensors[i].bearing,
                g->body.sensors[i].orientation, g->sensor_genes[i].node);
}

static void write_v2(const neatm_genome *g, FILE *out)
{
    int n_types = 0;
    for (int t = 0; t < SENSOR_TYPE_COUNT; t++)
        n_types += type_present(g, t);
    neatm_fprintf(out, "body sensors=%d types=%d\n", g->body.n_sensors, n_types);
    for (int t = 0; t < SENSOR_TYPE_COUNT; t++)
        if (type_present(g, t))
            neatm_fprintf(out, "type name=%s fov=%a range=%a\n", sensor_rows[t]->name, g->body.fov[t],
                    g->body.range[t]);
    for (int i = 0; i < g->body.n_sensors; i++) {
        const neatm_sensor *sensor = &g->body.sensors[i];
        neatm_fprintf(out, "sensor id=%d type=%s bearing=%a orientation=%a node=%d\n",
                g->sensor_genes[i].id, sensor_rows[sensor->type]->name, sensor->bearing,
                sensor->orientation, g->sensor_genes[i].node);
    }
}

int morph_write(const neatm_genome *g, int version, FILE *out)
{
    if (version == 1)
        write_v1(g, out);
    else
        write_v2(g, out);
    return ferror(out) ? -1 : 0;
}

/* A sensor gene's checks against the genome read so far (both versions). */
static int check_gene(genome_reader *r, const neatm_genome *g, int i, long long node)
{
    int k = neatm_genome_find_node(g, (int)node);
    if (k < 0 || g->node_kind[k] != NEATM_NODE_INPUT)
        return genome_reader_fail(r, "a sensor must drive an input node (node %lld is not one)",
                                  node);
    if (i > 0 && g->sensor_genes[i - 1].node >= node)
        return genome_reader_fail(r, "sensors must be listed by increasing node");
    return 0;
}

/* The type named at p (its name ends at a space or the end of the line), or -1. */
static int type_at(const char *p, size_t len)
{
    for (int t = 0; t < SENSOR_TYPE_COUNT; t++)
        if (strlen(sensor_rows[t]->name) == len && !strncmp(p, sensor_rows[t]->name, len))
            return t;
    return -1;
}

static int read_v1(genome_reader *r, neatm_genome *g, const char *line)
{
    char *p, *end;
    long long n;
    if (strncmp(line, "sensors ", 8) != 0)
        return genome_reader_fail(r, "expected 'sensors N FOV_IR FOV_US RANGE_IR RANGE_US'");
    p = (char *)line + 8;
    int ok = genome_parse_long(p, &end, 0, NEATM_MAX_SENSOR_GENES, &n) == 0;
    for (int t = 0; t < NEATM_PAPER_SENSOR_TYPES && ok; t++)
        ok = genome_parse_double(end, &end, &g->body.fov[t]) == 0;
    for (int t = 0; t < NEATM_PAPER_SENSOR_TYPES && ok; t++)
        ok = genome_parse_double(end, &end, &g->body.range[t]) == 0;
    if (!ok || !genome_only_space(end))
        return genome_reader_fail(r, "expected 'sensors N FOV_IR FOV_US RANGE_IR RANGE_US' "
                                     "(N at most %d)", NEATM_MAX_SENSOR_GENES);
    for (long long i = 0; i < n; i++) {
        neatm_sensor *sensor = &g->body.sensors[i];
        long long id, node;
        if (!(line = genome_reader_line(r)))
            return -1;
        if (genome_parse_long(line, &end, 0, INT32_MAX, &id) || *end != ' ')
            return genome_reader_fail(r, "expected 'ID TYPE BEARING ORIENTATION NODE'");
        p = end + 1;
        size_t len = strcspn(p, " ");
        int type = type_at(p, len);
        /* Format 1 holds the paper's two types alone: it has no FOV for any other. */
        char known[256];
        if (type < 0)
            return genome_reader_fail(r, "unknown sensor type '%.*s' (known: %s)", (int)len, p,
                                      type_list(known, sizeof known));
        if (type >= NEATM_PAPER_SENSOR_TYPES)
            return genome_reader_fail(r, "sensor type '%.*s' in a format 1 genome, which holds "
                                         "ir and ultrasonic alone (a later type needs format 2)",
                                      (int)len, p);
        sensor->type = (neatm_sensor_type)type;
        p += len;
        if (genome_parse_double(p, &end, &sensor->bearing) ||
            genome_parse_double(end, &end, &sensor->orientation) ||
            genome_parse_long(end, &end, 0, INT32_MAX, &node) || !genome_only_space(end))
            return genome_reader_fail(r, "expected 'ID TYPE BEARING ORIENTATION NODE'");
        if (check_gene(r, g, (int)i, node))
            return -1;
        g->sensor_genes[i].id = (int)id;
        g->sensor_genes[i].node = (int)node;
        g->body.n_sensors = (int)i + 1;
    }
    return 0;
}

/* A line of KEY=VALUE fields after its first word, each of the expected keys exactly once:
 * their values' starts into value[] (each ends at a space or the line's end). */
static int fields(genome_reader *r, const char *line, const char *word,
                  const char *const *keys, int n_keys, const char **value)
{
    size_t w = strlen(word);
    char expected[200] = "";
    for (int k = 0; k < n_keys; k++)
        snprintf(expected + strlen(expected), sizeof expected - strlen(expected), " %s=...",
                 keys[k]);
    if (strncmp(line, word, w) || line[w] != ' ')
        return genome_reader_fail(r, "expected '%s%s'", word, expected);
    for (int k = 0; k < n_keys; k++)
        value[k] = NULL;
    const char *p = line + w;
    while (*p) {
        while (*p == ' ' || *p == '\t' || *p == '\r')
            p++;
        if (!*p)
            break;
        size_t len = strcspn(p, "= \t\r");
        if (p[len] != '=')
            return genome_reader_fail(r, "'%.*s' is not KEY=VALUE (expected '%s%s')", (int)len,
                                      p, word, expected);
        int k = 0;
        while (k < n_keys && !(strlen(keys[k]) == len && !strncmp(p, keys[k], len)))
            k++;
        if (k == n_keys)
            return genome_reader_fail(r, "unknown key '%.*s' of a '%s' line (expected '%s%s')",
                                      (int)len, p, word, word, expected);
        if (value[k])
            return genome_reader_fail(r, "'%s' given twice", keys[k]);
        value[k] = p + len + 1;
        p = value[k] + strcspn(value[k], " \t\r");
    }
    for (int k = 0; k < n_keys; k++)
        if (!value[k])
            return genome_reader_fail(r, "'%s' line without '%s=' (expected '%s%s')", word,
                                      keys[k], word, expected);
    return 0;
}

/* The number that a field's value is: the whole value, nothing after it. */
static int field_double(genome_reader *r, const char *key, const char *v, double *out)
{
    char *end;
    if (genome_parse_double(v, &end, out) || (*end && *end != ' ' && *end != '\t' && *end != '\r'))
        return genome_reader_fail(r, "bad number in '%s=' (a finite number)", key);
    return 0;
}

static int field_long(genome_reader *r, const char *key, const char *v, long long lo,
                      long long hi, long long *out)
{
    char *end;
    if (genome_parse_long(v, &end, lo, hi, out) || (*end && *end != ' ' && *end != '\t' &&
                                                    *end != '\r'))
        return genome_reader_fail(r, "bad count in '%s=' (%lld to %lld)", key, lo, hi);
    return 0;
}

static int field_type(genome_reader *r, const char *v)
{
    size_t len = strcspn(v, " \t\r");
    int t = type_at(v, len);
    char known[256];
    if (t < 0)
        genome_reader_fail(r, "unknown sensor type '%.*s' (known: %s)", (int)len, v,
                           type_list(known, sizeof known));
    return t;
}

static int read_type_line(genome_reader *r, neatm_genome *g, int *seen)
{
    static const char *const keys[] = {"name", "fov", "range"};
    const char *v[3], *line = genome_reader_line(r);
    if (!line || fields(r, line, "type", keys, 3, v))
        return -1;
    int t = field_type(r, v[0]);
    if (t < 0)
        return -1;
    if (seen[t])
        return genome_reader_fail(r, "type '%s' given twice", sensor_rows[t]->name);
    seen[t] = 1;
    return field_double(r, "fov", v[1], &g->body.fov[t])
               ? -1
               : field_double(r, "range", v[2], &g->body.range[t]);
}

static int read_sensor_line(genome_reader *r, neatm_genome *g, int i, const int *seen)
{
    static const char *const keys[] = {"id", "type", "bearing", "orientation", "node"};
    const char *v[5], *line = genome_reader_line(r);
    long long id, node;
    int type;
    neatm_sensor *sensor = &g->body.sensors[i];
    if (!line || fields(r, line, "sensor", keys, 5, v) ||
        field_long(r, "id", v[0], 0, INT32_MAX, &id) || (type = field_type(r, v[1])) < 0 ||
        field_double(r, "bearing", v[2], &sensor->bearing) ||
        field_double(r, "orientation", v[3], &sensor->orientation) ||
        field_long(r, "node", v[4], 0, INT32_MAX, &node))
        return -1;
    sensor->type = (neatm_sensor_type)type;
    /* A type's FOV and range are its 'type' line's: without one the sensor has none. */
    if (!seen[type])
        return genome_reader_fail(r, "sensor of type '%s', which has no 'type name=%s' line "
                                     "(its FOV and range) above", sensor_rows[type]->name,
                                  sensor_rows[type]->name);
    if (check_gene(r, g, i, node))
        return -1;
    g->sensor_genes[i].id = (int)id;
    g->sensor_genes[i].node = (int)node;
    g->body.n_sensors = i + 1;
    return 0;
}

static int read_v2(genome_reader *r, neatm_genome *g, const char *line)
{
    static const char *const keys[] = {"sensors", "types"};
    const char *v[2];
    long long n, n_types;
    if (fields(r, line, "body", keys, 2, v) ||
        field_long(r, "sensors", v[0], 0, NEATM_MAX_SENSOR_GENES, &n) ||
        field_long(r, "types", v[1], 0, SENSOR_TYPE_COUNT, &n_types))
        return -1;
    int seen[NEATM_MAX_SENSOR_TYPES] = {0};
    for (long long k = 0; k < n_types; k++)
        if (read_type_line(r, g, seen))
            return -1;
    for (long long i = 0; i < n; i++)
        if (read_sensor_line(r, g, (int)i, seen))
            return -1;
    return 0;
}

int morph_read(genome_reader *r, neatm_genome *g)
{
    const char *line = genome_reader_line(r);
    if (!line)
        return -1;
    return genome_reader_version(r) == 1 ? read_v1(r, g, line) : read_v2(r, g, line);
}
