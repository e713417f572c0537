/* NEAT-M's morphology genes (paper section II, docs/model.md section 7, NEAT-M): the start
 * body, the three operators and the sensor terms of equation (1). */
#include "morph.h"
#include "neat_extension.h"
#include "sensor_types.h"
#include "util.h"

#include <limits.h>
#include <math.h>
#include <string.h>

neatm_morph_def neatm_default_morph_def(void)
{
    /* Paper Table I where it speaks; docs/model.md section 7, NEAT-M, and our choices where
     * it does not. */
    neatm_morph_def m;
    memset(&m, 0, sizeof m);
    m.mode = NEATM_MORPH_NONE;
    m.position_mutation = 0.1;
    m.fov_range_mutation = 0.1;
    m.number_mutation = 0.1;
    m.position_dist = neatm_dist_make(NEATM_DIST_CAUCHY, 0.0, 5.0);
    m.fov_range_dist = neatm_dist_make(NEATM_DIST_CAUCHY, 0.0, 5.0);
    m.new_link_density = 0.1;
    /* Each type's own defaults, from its row (lib/sensor_*.c). */
    m.add_ir = sensor_rows[NEATM_SENSOR_IR]->add;
    for (int t = 0; t < SENSOR_TYPE_COUNT; t++) {
        m.weight_sigma[t] = sensor_rows[t]->weight_sigma;
        m.start_sensors[t] = sensor_rows[t]->start;
        m.add_type[t] = t < NEATM_PAPER_SENSOR_TYPES ? 0.0 : sensor_rows[t]->add;
    }
    m.max_sensors = 10;
    m.min_spacing = 0.1;
    m.fov_min = 0.01;
    m.fov_max = M_PI;
    m.range_min = 0.01;
    m.range_max = 1.0;
    m.c4 = 0.4;
    m.c5 = 0.1;
    m.c6 = 0.25;
    m.c7 = 0.25;
    m.remove_sensor = NEATM_REMOVE_SENSOR_OPERATOR;
    m.new_sensor_linked = 0;
    /* The authors' NEAT-M rates of the body's operators (NEATMUtil.java:117, 134, 146). */
    m.rate_position = 0.1;
    m.rate_fov_range = 0.05;
    m.rate_number = 0.05;
    return m;
}

int morph_type_in_use(const neatm_morph_def *m, int type)
{
    /* The paper's two always: every run so far drew for both, and must draw the same. */
    if (type < NEATM_PAPER_SENSOR_TYPES)
        return type >= 0;
    if (type >= SENSOR_TYPE_COUNT)
        return 0;
    if (m->mode == NEATM_MORPH_FIXED) {
        for (int s = 0; s < m->fixed.n_sensors; s++)
            if ((int)m->fixed.sensors[s].type == type)
                return 1;
        return 0;
    }
    return m->mode == NEATM_MORPH_EVOLVE && (m->start_sensors[type] > 0 || m->add_type[type] > 0);
}

int morph_types_in_use(const neatm_morph_def *m, int *types)
{
    int n = 0;
    for (int t = 0; t < SENSOR_TYPE_COUNT; t++)
        if (morph_type_in_use(m, t))
            types[n++] = t;
    return n;
}

static double clamp(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

double morph_wrap_bearing(double b)
{
    /* Past pi comes back in at -pi (and the other way): the rim is a circle. */
    if (isfinite(b) && (b > M_PI || b < -M_PI))
        b -= 2.0 * M_PI * floor((b + M_PI) / (2.0 * M_PI));
    return isfinite(b) ? b : 0.0;
}

static double random_in(neatm_rng *rng, double lo, double hi)
{
    return lo + (hi - lo) * neatm_rng_uniform(rng);
}

/* Angular distance along the rim, in [0, pi]. */
static double rim_distance(double a, double b)
{
    double d = fabs(morph_wrap_bearing(a - b));
    return d > M_PI ? 2.0 * M_PI - d : d;
}

void morph_start(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g)
{
    const neatm_morph_def *m = &def->morph;
    g->body.n_sensors = 0;
    if (m->mode == NEATM_MORPH_NONE)
        return;
    /* Input node 1 is the ground sensor; the cone sensors drive inputs 2, 3, ... */
    if (m->mode == NEATM_MORPH_FIXED) {
        g->body = m->fixed;
        for (int s = 0; s < m->fixed.n_sensors; s++) {
            g->sensor_genes[s].id = s;
            g->sensor_genes[s].node = 2 + s;
        }
        return;
    }
    /* Sensors, then FOV and range, of the types in use only (a type the spec does not use
     * draws nothing: adding one to the library changes no run). */
    int id = 0, types[NEATM_MAX_SENSOR_TYPES], n_types = morph_types_in_use(m, types);
    for (int k = 0; k < n_types; k++) {
        int type = types[k];
        for (int k = 0; k < m->start_sensors[type]; k++) {
            neatm_sensor *sensor = &g->body.sensors[g->body.n_sensors];
            neatm_sensor_gene *sg = &g->sensor_genes[g->body.n_sensors++];
            sg->id = id;
            sensor->type = (neatm_sensor_type)type;
            sensor->bearing = random_in(rng, -M_PI, M_PI);
            sensor->orientation = random_in(rng, -M_PI / 2, M_PI / 2);
            sg->node = 2 + id;
            id++;
        }
    }
    for (int k = 0; k < n_types; k++) {
        int type = types[k];
        g->body.fov[type] = random_in(rng, m->fov_min, m->fov_max);
        g->body.range[type] = random_in(rng, m->range_min, m->range_max);
    }
}

int morph_start_inputs(const neatm_morph_def *m)
{
    if (m->mode == NEATM_MORPH_NONE)
        return 0;
    if (m->mode == NEATM_MORPH_FIXED)
        return 1 + m->fixed.n_sensors;
    int n = 1;
    for (int t = 0; t < SENSOR_TYPE_COUNT; t++)
        n += m->start_sensors[t];
    return n;
}

int morph_mutate_position(const neatm_morph_def *m, neatm_rng *rng, neatm_genome *g)
{
    if (g->body.n_sensors == 0)
        return 0;
    neatm_sensor *sensor = &g->body.sensors[neatm_rng_below(rng, (uint32_t)g->body.n_sensors)];
    double delta = neatm_dist_sample(&m->position_dist, rng);
    if (neatm_rng_chance(rng, 0.5))
        sensor->bearing = morph_wrap_bearing(sensor->bearing + delta);
    else
        sensor->orientation = clamp(sensor->orientation + delta, -M_PI / 2, M_PI / 2);
    return 1;
}

int morph_mutate_positions(const neatm_morph_def *m, neatm_rng *rng, neatm_genome *g)
{
    /* The authors' operator (NEATMUtil.java:105-115): 1 or 2 distinct sensors, all their
     * bearings or all their orientations, each by its own draw. */
    int count = neatm_rng_chance(rng, 0.5) ? 2 : 1;
    int bearing = neatm_rng_chance(rng, 0.5);
    if (count > g->body.n_sensors)
        count = g->body.n_sensors;
    int first = -1;
    for (int k = 0; k < count; k++) {
        int s;
        do
            s = (int)neatm_rng_below(rng, (uint32_t)g->body.n_sensors);
        while (s == first);
        first = s;
        neatm_sensor *sensor = &g->body.sensors[s];
        double delta = neatm_dist_sample(&m->position_dist, rng);
        if (bearing)
            sensor->bearing = morph_wrap_bearing(sensor->bearing + delta);
        else
            sensor->orientation = clamp(sensor->orientation + delta, -M_PI / 2, M_PI / 2);
    }
    return count > 0;
}

int morph_mutate_fov_range(const neatm_morph_def *m, neatm_rng *rng, neatm_genome *g)
{
    /* One type in use at random; with the paper's two alone, a coin, as runs have always
     * drawn it. */
    int types[NEATM_MAX_SENSOR_TYPES], n_types = morph_types_in_use(m, types);
    int type = types[n_types == 2 ? neatm_rng_chance(rng, 0.5)
                                  : (int)neatm_rng_below(rng, (uint32_t)n_types)];
    double delta = neatm_dist_sample(&m->fov_range_dist, rng);
    if (neatm_rng_chance(rng, 0.5))
        g->body.fov[type] = clamp(g->body.fov[type] + delta, m->fov_min, m->fov_max);
    else
        g->body.range[type] = clamp(g->body.range[type] + delta, m->range_min, m->range_max);
    return 1;
}

/* A bearing at least min_spacing from every sensor, or NAN after a few tries. */
static double free_bearing(const neatm_morph_def *m, neatm_rng *rng, const neatm_genome *g)
{
    for (int attempt = 0; attempt < 64; attempt++) {
        double b = random_in(rng, -M_PI, M_PI);
        int ok = 1;
        for (int s = 0; s < g->body.n_sensors && ok; s++)
            ok = rim_distance(b, g->body.sensors[s].bearing) >= m->min_spacing;
        if (ok)
            return b;
    }
    return NAN;
}

/* A link from a new sensor's node, its weight N(0, the type's sigma), clamped (7.7). */
static int link_new_sensor(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                           neatm_genome *g, int node, int dst, int type)
{
    double w = neatm_rng_gaussian(rng, 0.0, def->morph.weight_sigma[type]);
    return neat_add_new_link(g, t, node, dst, clamp(w, def->weight_min, def->weight_max), 0);
}

/* A hidden or output node uniformly (a genome always has its outputs). */
static int random_target(neatm_rng *rng, const neatm_genome *g)
{
    int n = 0;
    for (int k = 0; k < g->n_nodes; k++)
        n += g->node_kind[k] == NEATM_NODE_HIDDEN || g->node_kind[k] == NEATM_NODE_OUTPUT;
    int pick = (int)neatm_rng_below(rng, (uint32_t)n);
    for (int k = 0;; k++)
        if ((g->node_kind[k] == NEATM_NODE_HIDDEN || g->node_kind[k] == NEATM_NODE_OUTPUT) &&
            pick-- == 0)
            return g->node_id[k];
}

/* IR with p add_ir, each later type in use with its p add_type, ultrasonic the rest: one
 * uniform draw, compared as neatm_rng_chance(add_ir) compares it, so that with the paper's
 * two alone the draw is the one runs have always made. */
static int new_sensor_type(const neatm_morph_def *m, neatm_rng *rng)
{
    double u = neatm_rng_uniform(rng), below = m->add_ir;
    if (u < below)
        return NEATM_SENSOR_IR;
    for (int t = NEATM_PAPER_SENSOR_TYPES; t < SENSOR_TYPE_COUNT; t++) {
        below += morph_type_in_use(m, t) ? m->add_type[t] : 0.0;
        if (u < below)
            return t;
    }
    return NEATM_SENSOR_ULTRASONIC;
}

int morph_add_sensor(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                     neatm_genome *g)
{
    const neatm_morph_def *m = &def->morph;
    if (g->body.n_sensors >= m->max_sensors || g->body.n_sensors >= NEATM_MAX_SENSOR_GENES ||
        t->next_node == INT_MAX || t->next_ext_gene == INT_MAX) /* ids used up: see mutation.c */
        return 0;
    int type = new_sensor_type(m, rng);
    double bearing = free_bearing(m, rng, g);
    if (isnan(bearing))
        return 0;
    int node = t->next_node++;
    neatm_genome_add_node(g, node, NEATM_NODE_INPUT);
    /* The newest node: last in order. */
    neatm_sensor *sensor = &g->body.sensors[g->body.n_sensors];
    neatm_sensor_gene *sg = &g->sensor_genes[g->body.n_sensors++];
    sg->id = t->next_ext_gene++;
    sensor->type = (neatm_sensor_type)type;
    sensor->bearing = bearing;
    sensor->orientation = random_in(rng, -M_PI / 2, M_PI / 2);
    sg->node = node;
    /* Sparse, small links, so that the new sense changes behaviour without breaking it. */
    int links = 0;
    for (int k = 0; k < g->n_nodes; k++) {
        int kind = g->node_kind[k], dst = g->node_id[k];
        if (kind != NEATM_NODE_HIDDEN && kind != NEATM_NODE_OUTPUT)
            continue;
        if (!neatm_rng_chance(rng, m->new_link_density))
            continue;
        links += link_new_sensor(def, t, rng, g, node, dst, type);
    }
    if (links == 0 && m->new_sensor_linked)
        link_new_sensor(def, t, rng, g, node, random_target(rng, g), type);
    return 1;
}

static void remove_sensor_at(neatm_genome *g, int s)
{
    neatm_genome_remove_node(g, g->sensor_genes[s].node);
    size_t after = (size_t)(g->body.n_sensors - s - 1);
    memmove(&g->body.sensors[s], &g->body.sensors[s + 1], after * sizeof g->body.sensors[0]);
    memmove(&g->sensor_genes[s], &g->sensor_genes[s + 1], after * sizeof g->sensor_genes[0]);
    g->body.n_sensors--;
}

int morph_remove_sensor(neatm_rng *rng, neatm_genome *g)
{
    if (g->body.n_sensors <= 1)
        return 0; /* never fewer than one evolvable sensor */
    remove_sensor_at(g, (int)neatm_rng_below(rng, (uint32_t)g->body.n_sensors));
    return 1;
}

/* remove_sensor unlinked (docs/model.md 7.8): the sensor whose input lost its last link
 * goes, as in the authors' NEATMMutateRemoveLink.java:23-58; one always stays (the genome's
 * body needs a sensor). */
static void morph_node_unlinked(const neatm_neat_def *def, neatm_genome *g, int node)
{
    if (def->morph.mode != NEATM_MORPH_EVOLVE ||
        def->morph.remove_sensor != NEATM_REMOVE_SENSOR_UNLINKED || g->body.n_sensors <= 1)
        return;
    for (int s = 0; s < g->body.n_sensors; s++) {
        if (g->sensor_genes[s].node == node) {
            remove_sensor_at(g, s);
            return;
        }
    }
}

/* The number operator: add or remove 50/50, or (remove_sensor unlinked) only add. */
static int morph_mutate_number(const neatm_neat_def *def, neatm_innovations *t,
                               neatm_rng *rng, neatm_genome *g)
{
    if (def->morph.remove_sensor == NEATM_REMOVE_SENSOR_UNLINKED || neatm_rng_chance(rng, 0.5))
        return morph_add_sensor(def, t, rng, g);
    return morph_remove_sensor(rng, g);
}

int morph_mutate(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                 neatm_genome *g)
{
    const neatm_morph_def *m = &def->morph;
    if (m->mode != NEATM_MORPH_EVOLVE)
        return 0;
    int changed = 0;
    if (neatm_rng_chance(rng, m->position_mutation))
        changed |= morph_mutate_position(m, rng, g);
    if (neatm_rng_chance(rng, m->fov_range_mutation))
        changed |= morph_mutate_fov_range(m, rng, g);
    if (neatm_rng_chance(rng, m->number_mutation))
        changed |= morph_mutate_number(def, t, rng, g);
    return changed;
}

/* One-operator variation (docs/model.md 6.21): position, FOV/range, number. */
static int morph_operators(const neatm_neat_def *def, double *rates)
{
    if (def->morph.mode != NEATM_MORPH_EVOLVE)
        return 0;
    rates[0] = def->morph.rate_position;
    rates[1] = def->morph.rate_fov_range;
    rates[2] = def->morph.rate_number;
    return 3;
}

static int morph_apply_operator(const neatm_neat_def *def, neatm_innovations *t,
                                neatm_rng *rng, neatm_genome *g, int k)
{
    switch (k) {
    case 0:
        return morph_mutate_positions(&def->morph, rng, g);
    case 1:
        return morph_mutate_fov_range(&def->morph, rng, g);
    default:
        return morph_mutate_number(def, t, rng, g);
    }
}

double morph_distance(const neatm_morph_def *m, const neatm_genome *a, const neatm_genome *b)
{
    /* Mean absolute differences over the sensors matched by gene id, each normalised to
     * [0, 1]: bearing by pi (the rim's farthest), orientation by pi (its span), range by the
     * range span, FOV by the FOV span. No matched sensor: no term. */
    double sb = 0, so = 0, sr = 0, sf = 0;
    int matched = 0;
    double range_span = m->range_max - m->range_min, fov_span = m->fov_max - m->fov_min;
    for (int i = 0; i < a->body.n_sensors; i++) {
        for (int j = 0; j < b->body.n_sensors; j++) {
            if (a->sensor_genes[i].id != b->sensor_genes[j].id)
                continue;
            int type = a->body.sensors[i].type;
            sb += rim_distance(a->body.sensors[i].bearing, b->body.sensors[j].bearing) / M_PI;
            so += fabs(a->body.sensors[i].orientation - b->body.sensors[j].orientation) / M_PI;
            sr += range_span > 0 ? fabs(a->body.range[type] - b->body.range[type]) / range_span : 0.0;
            sf += fov_span > 0 ? fabs(a->body.fov[type] - b->body.fov[type]) / fov_span : 0.0;
            matched++;
        }
    }
    if (matched == 0)
        return 0.0;
    return (m->c4 * sb + m->c5 * so + m->c6 * sr + m->c7 * sf) / matched;
}

/* The body's columns of generations.csv, for every task (zero without a body): of the paper's
 * two types the best genome's sensors, then the population's mean, then the best's FOV and
 * range, as every generations.csv so far has them; then of each later type in use its own
 * four, in the same order. */
int morph_column_types(const neatm_morph_def *m, int *types)
{
    return morph_types_in_use(m, types);
}

static const char *const column_formats[] = {"best_%s_sensors", "mean_%s_sensors",
                                             "best_%s_fov", "best_%s_range"};

/* Column k's type (an index into types) and format. */
static void column_at(int k, int *type, int *format)
{
    enum { P = NEATM_PAPER_SENSOR_TYPES };
    if (k < 4 * P) {
        *type = k < 2 * P ? k % P : (k - 2 * P) / 2;
        *format = k < 2 * P ? k / P : 2 + (k - 2 * P) % 2;
    } else {
        *type = P + (k - 4 * P) / 4;
        *format = (k - 4 * P) % 4;
    }
}

void morph_column(const int *types, int k, char *name, size_t size, int *integer)
{
    int type, format;
    column_at(k, &type, &format);
    snprintf(name, size, column_formats[format], sensor_rows[types[type]]->name);
    *integer = format == 0;
}

void morph_generation_values(const neatm_population *pop, const int *types, int n_types,
                             double *values)
{
    int n = neatm_population_size(pop);
    double sensors[NEATM_MAX_SENSOR_TYPES] = {0};
    for (int i = 0; i < n; i++) {
        const neatm_genome *g = neatm_population_genome(pop, i);
        for (int s = 0; s < g->body.n_sensors; s++)
            sensors[g->body.sensors[s].type] += 1.0;
    }
    const neatm_genome *best = neatm_population_genome(pop, neatm_population_best_index(pop));
    for (int k = 0; k < 4 * n_types; k++) {
        int type, format;
        column_at(k, &type, &format);
        int t = types[type], in_best = 0;
        for (int s = 0; s < best->body.n_sensors; s++)
            in_best += (int)best->body.sensors[s].type == t;
        values[k] = format == 0   ? in_best
                    : format == 1 ? sensors[t] / n
                    : !best->body.n_sensors ? 0.0
                    : format == 2 ? best->body.fov[t]
                                  : best->body.range[t];
    }
}

void morph_champion_json(const neatm_genome *g, FILE *out)
{
    neatm_fprintf(out, ", \"sensors\": [");
    for (int s = 0; s < g->body.n_sensors; s++) {
        const neatm_sensor *sensor = &g->body.sensors[s];
        neatm_fprintf(out, "%s{\"type\": \"%s\", \"bearing\": %.6g, \"orientation\": %.6g, "
                     "\"fov\": %.6g, \"range\": %.6g}",
                s ? ", " : "", neatm_sensor_types((int)sensor->type)->name, sensor->bearing,
                sensor->orientation, g->body.fov[sensor->type], g->body.range[sensor->type]);
    }
    neatm_fprintf(out, "]");
}

/* The body part of a def: sensor counts within the genome's sensor genes, limits in range. */
static int check_morph_def(const neatm_morph_def *m, neatm_status *status)
{
    if (m->mode == NEATM_MORPH_NONE)
        return 0;
    if (m->mode == NEATM_MORPH_FIXED) {
        if (m->fixed.n_sensors < 1 || m->fixed.n_sensors > NEATM_MAX_SENSORS)
            return neatm_error(status, "a fixed body needs 1 to %d sensors",
                               NEATM_MAX_SENSORS);
        for (int s = 0; s < m->fixed.n_sensors; s++)
            if ((int)m->fixed.sensors[s].type < 0 ||
                (int)m->fixed.sensors[s].type >= SENSOR_TYPE_COUNT ||
                !isfinite(m->fixed.sensors[s].bearing) ||
                !isfinite(m->fixed.sensors[s].orientation))
                return neatm_error(status, "fixed sensor %d: unknown type or angles "
                                                  "that are not finite", s);
        for (int t = 0; t < SENSOR_TYPE_COUNT; t++)
            if (morph_type_in_use(m, t) &&
                (!(m->fixed.fov[t] > 0.0 && m->fixed.fov[t] <= M_PI + 1e-9) ||
                 !(m->fixed.range[t] > 0.0 && m->fixed.range[t] <= 1.0)))
                return neatm_error(status, "a fixed body's FOV must lie in (0, pi] and "
                                                  "its range in (0, 1]");
        return 0;
    }
    if (m->mode != NEATM_MORPH_EVOLVE)
        return neatm_error(status, "unknown morphology mode %d", (int)m->mode);
    if (m->remove_sensor != NEATM_REMOVE_SENSOR_OPERATOR &&
        m->remove_sensor != NEATM_REMOVE_SENSOR_UNLINKED)
        return neatm_error(status, "unknown remove_sensor %d", (int)m->remove_sensor);
    int start = 0, negative = 0;
    double add = m->add_ir;
    for (int t = 0; t < SENSOR_TYPE_COUNT; t++) {
        start += m->start_sensors[t];
        negative |= m->start_sensors[t] < 0;
        add += t >= NEATM_PAPER_SENSOR_TYPES && m->add_type[t] > 0 ? m->add_type[t] : 0.0;
    }
    if (!(add <= 1.0))
        return neatm_error(status, "add_ir and the later types' add probabilities sum "
                                          "to %g, above 1", add);
    if (m->max_sensors < 1 || m->max_sensors > NEATM_MAX_SENSOR_GENES || negative ||
        start < 1 || start > m->max_sensors)
        return neatm_error(status, "start sensors must be 1 to max_sensors, and "
                                          "max_sensors 1 to %d", NEATM_MAX_SENSOR_GENES);
    if (!(m->fov_min > 0.0 && m->fov_min <= m->fov_max && m->fov_max <= M_PI + 1e-9) ||
        !(m->range_min > 0.0 && m->range_min <= m->range_max && m->range_max <= 1.0))
        return neatm_error(status, "FOV limits must lie in (0, pi] and range limits in "
                                          "(0, 1], min not above max");
    neat_named_value p[] = {{"position_mutation", m->position_mutation},
                       {"fov_range_mutation", m->fov_range_mutation},
                       {"number_mutation", m->number_mutation},
                       {"add_ir", m->add_ir},
                       {"new_link_density", m->new_link_density},
                       {"rate_position", m->rate_position},
                       {"rate_fov_range", m->rate_fov_range},
                       {"rate_number", m->rate_number}};
    neat_named_value v[] = {{"position_dist", m->position_dist.a},
                       {"position_dist", m->position_dist.b},
                       {"fov_range_dist", m->fov_range_dist.a},
                       {"fov_range_dist", m->fov_range_dist.b},
                       {"ir_weight_sigma", m->weight_sigma[0]},
                       {"ultrasonic_weight_sigma", m->weight_sigma[1]},
                       {"min_spacing", m->min_spacing},
                       {"c4", m->c4}, {"c5", m->c5}, {"c6", m->c6}, {"c7", m->c7}};
    if (neat_check_probabilities(p, NEAT_COUNT(p), status) ||
        neat_check_finite(v, NEAT_COUNT(v), status))
        return -1;
    return 0;
}

/* The hooks of NEAT-M's sensor genes (neat_extension.h). */
static int morph_active(const neatm_neat_def *def)
{
    return def->morph.mode != NEATM_MORPH_NONE;
}

static int morph_check_def(const neatm_neat_def *def, neatm_status *status)
{
    return check_morph_def(&def->morph, status);
}

static int morph_inputs(const neatm_neat_def *def)
{
    return morph_start_inputs(&def->morph);
}

static double morph_extension_distance(const neatm_neat_def *def, const neatm_genome *a,
                                       const neatm_genome *b)
{
    return morph_distance(&def->morph, a, b);
}

static int morph_fits(const neatm_neat_def *def, const neatm_genome *g, neatm_status *status)
{
    int has_body = morph_active(def);
    if (has_body == (g->body.n_sensors > 0))
        return 0;
    neatm_error(status, has_body ? "it has no body, the spec's genomes have one"
                                     : "it has a body, the spec's genomes have none");
    return -1;
}

static int morph_below_counters(const neatm_genome *g, const neatm_innovations *t)
{
    for (int s = 0; s < g->body.n_sensors; s++)
        if (g->sensor_genes[s].id >= t->next_ext_gene)
            return 0;
    return 1;
}

const neat_extension morph_extension = {
    .name = "neatm-sensors",
    .active = morph_active,
    .check_def = morph_check_def,
    .inputs = morph_inputs,
    .start = morph_start,
    .mutate = morph_mutate,
    .operators = morph_operators,
    .apply_operator = morph_apply_operator,
    .node_unlinked = morph_node_unlinked,
    .distance = morph_extension_distance,
    .fits = morph_fits,
    .below_counters = morph_below_counters,
    .write = morph_write,
    .read = morph_read,
    .oldest_version = morph_oldest_version,
};
