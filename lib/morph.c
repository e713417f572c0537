/* NEAT-M's morphology genes (paper section II, docs/model.md section 7, NEAT-M): the start
 * body, the three operators and the sensor terms of equation (1). */
#include "morph.h"
#include "util.h"

#include <limits.h>
#include <math.h>
#include <string.h>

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
    g->n_sensors = 0;
    if (m->mode == NEATM_MORPH_NONE)
        return;
    /* Input node 1 is the ground sensor; the cone sensors drive inputs 2, 3, ... */
    if (m->mode == NEATM_MORPH_FIXED) {
        for (int s = 0; s < m->n_fixed; s++) {
            neatm_sensor_gene *sg = &g->sensors[g->n_sensors++];
            sg->id = s;
            sg->type = m->fixed[s].type;
            sg->bearing = m->fixed[s].bearing;
            sg->orientation = m->fixed[s].orientation;
            sg->node = 2 + s;
        }
        memcpy(g->fov, m->fixed_fov, sizeof g->fov);
        memcpy(g->range, m->fixed_range, sizeof g->range);
        return;
    }
    int id = 0;
    for (int type = 0; type < 2; type++) {
        for (int k = 0; k < m->start_sensors[type]; k++) {
            neatm_sensor_gene *sg = &g->sensors[g->n_sensors++];
            sg->id = id;
            sg->type = type;
            sg->bearing = random_in(rng, -M_PI, M_PI);
            sg->orientation = random_in(rng, -M_PI / 2, M_PI / 2);
            sg->node = 2 + id;
            id++;
        }
    }
    for (int type = 0; type < 2; type++) {
        g->fov[type] = random_in(rng, m->fov_min, m->fov_max);
        g->range[type] = random_in(rng, m->range_min, m->range_max);
    }
}

int morph_start_inputs(const neatm_morph_def *m)
{
    if (m->mode == NEATM_MORPH_NONE)
        return 0;
    if (m->mode == NEATM_MORPH_FIXED)
        return 1 + m->n_fixed;
    return 1 + m->start_sensors[0] + m->start_sensors[1];
}

int morph_mutate_position(const neatm_morph_def *m, neatm_rng *rng, neatm_genome *g)
{
    if (g->n_sensors == 0)
        return 0;
    neatm_sensor_gene *sg = &g->sensors[neatm_rng_below(rng, (uint32_t)g->n_sensors)];
    double delta = neatm_dist_sample(&m->position_dist, rng);
    if (neatm_rng_chance(rng, 0.5))
        sg->bearing = morph_wrap_bearing(sg->bearing + delta);
    else
        sg->orientation = clamp(sg->orientation + delta, -M_PI / 2, M_PI / 2);
    return 1;
}

int morph_mutate_fov_range(const neatm_morph_def *m, neatm_rng *rng, neatm_genome *g)
{
    int type = neatm_rng_chance(rng, 0.5);
    double delta = neatm_dist_sample(&m->fov_range_dist, rng);
    if (neatm_rng_chance(rng, 0.5))
        g->fov[type] = clamp(g->fov[type] + delta, m->fov_min, m->fov_max);
    else
        g->range[type] = clamp(g->range[type] + delta, m->range_min, m->range_max);
    return 1;
}

/* A bearing at least min_spacing from every sensor, or NAN after a few tries. */
static double free_bearing(const neatm_morph_def *m, neatm_rng *rng, const neatm_genome *g)
{
    for (int attempt = 0; attempt < 64; attempt++) {
        double b = random_in(rng, -M_PI, M_PI);
        int ok = 1;
        for (int s = 0; s < g->n_sensors && ok; s++)
            ok = rim_distance(b, g->sensors[s].bearing) >= m->min_spacing;
        if (ok)
            return b;
    }
    return NAN;
}

int morph_add_sensor(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                     neatm_genome *g)
{
    const neatm_morph_def *m = &def->morph;
    if (g->n_sensors >= m->max_sensors || g->n_sensors >= NEATM_MAX_SENSOR_GENES ||
        t->next_node == INT_MAX || t->next_sensor == INT_MAX) /* ids used up: see mutation.c */
        return 0;
    int type = neatm_rng_chance(rng, m->add_ir) ? 0 : 1;
    double bearing = free_bearing(m, rng, g);
    if (isnan(bearing))
        return 0;
    int node = t->next_node++;
    neatm_genome_add_node(g, node, NEATM_NODE_INPUT);
    neatm_sensor_gene *sg = &g->sensors[g->n_sensors++]; /* the newest node: last in order */
    sg->id = t->next_sensor++;
    sg->type = type;
    sg->bearing = bearing;
    sg->orientation = random_in(rng, -M_PI / 2, M_PI / 2);
    sg->node = node;
    /* Sparse, small links, so that the new sense changes behaviour without breaking it. */
    for (int k = 0; k < g->n_nodes; k++) {
        int kind = g->node_kind[k], dst = g->node_id[k];
        if (kind != NEATM_NODE_HIDDEN && kind != NEATM_NODE_OUTPUT)
            continue;
        if (!neatm_rng_chance(rng, m->new_link_density))
            continue;
        double w = neatm_rng_gaussian(rng, 0.0, m->weight_sigma[type]);
        w = clamp(w, def->weight_min, def->weight_max);
        neat_add_new_link(g, t, node, dst, w, 0);
    }
    return 1;
}

int morph_remove_sensor(neatm_rng *rng, neatm_genome *g)
{
    if (g->n_sensors <= 1)
        return 0; /* never fewer than one evolvable sensor */
    int s = (int)neatm_rng_below(rng, (uint32_t)g->n_sensors);
    neatm_genome_remove_node(g, g->sensors[s].node);
    memmove(&g->sensors[s], &g->sensors[s + 1],
            (size_t)(g->n_sensors - s - 1) * sizeof g->sensors[0]);
    g->n_sensors--;
    return 1;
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
    if (neatm_rng_chance(rng, m->number_mutation)) {
        if (neatm_rng_chance(rng, 0.5))
            changed |= morph_add_sensor(def, t, rng, g);
        else
            changed |= morph_remove_sensor(rng, g);
    }
    return changed;
}

double morph_distance(const neatm_morph_def *m, const neatm_genome *a, const neatm_genome *b)
{
    /* Mean absolute differences over the sensors matched by gene id, each normalised to
     * [0, 1]: bearing by pi (the rim's farthest), orientation by pi (its span), range by the
     * range span, FOV by the FOV span. No matched sensor: no term. */
    double sb = 0, so = 0, sr = 0, sf = 0;
    int matched = 0;
    double range_span = m->range_max - m->range_min, fov_span = m->fov_max - m->fov_min;
    for (int i = 0; i < a->n_sensors; i++) {
        for (int j = 0; j < b->n_sensors; j++) {
            if (a->sensors[i].id != b->sensors[j].id)
                continue;
            int type = a->sensors[i].type;
            sb += rim_distance(a->sensors[i].bearing, b->sensors[j].bearing) / M_PI;
            so += fabs(a->sensors[i].orientation - b->sensors[j].orientation) / M_PI;
            sr += range_span > 0 ? fabs(a->range[type] - b->range[type]) / range_span : 0.0;
            sf += fov_span > 0 ? fabs(a->fov[type] - b->fov[type]) / fov_span : 0.0;
            matched++;
        }
    }
    if (matched == 0)
        return 0.0;
    return (m->c4 * sb + m->c5 * so + m->c6 * sr + m->c7 * sf) / matched;
}

/* The body's columns of generations.csv, for every task (zero without a body). */
const neatm_column morph_columns[MORPH_N_COLUMNS] = {
    {"best_ir_sensors", 1},        {"best_ultrasonic_sensors", 1},
    {"mean_ir_sensors", 0},        {"mean_ultrasonic_sensors", 0},
    {"best_ir_fov", 0},            {"best_ir_range", 0},
    {"best_ultrasonic_fov", 0},    {"best_ultrasonic_range", 0},
};

void morph_generation_values(const neatm_population *pop, double *values)
{
    int n = neatm_population_size(pop);
    double sensors[2] = {0, 0};
    for (int i = 0; i < n; i++) {
        const neatm_genome *g = neatm_population_genome(pop, i);
        for (int s = 0; s < g->n_sensors; s++)
            sensors[g->sensors[s].type] += 1.0;
    }
    const neatm_genome *best = neatm_population_genome(pop, neatm_population_best_index(pop));
    for (int t = 0; t < 2; t++) {
        int in_best = 0;
        for (int s = 0; s < best->n_sensors; s++)
            in_best += best->sensors[s].type == t;
        values[t] = in_best;
        values[2 + t] = sensors[t] / n;
        values[4 + 2 * t] = best->n_sensors ? best->fov[t] : 0.0;
        values[5 + 2 * t] = best->n_sensors ? best->range[t] : 0.0;
    }
}

void morph_champion_json(const neatm_genome *g, FILE *out)
{
    fprintf(out, ", \"sensors\": [");
    for (int s = 0; s < g->n_sensors; s++) {
        const neatm_sensor_gene *sg = &g->sensors[s];
        fprintf(out, "%s{\"type\": \"%s\", \"bearing\": %.6g, \"orientation\": %.6g, "
                     "\"fov\": %.6g, \"range\": %.6g}",
                s ? ", " : "", sg->type ? "ultrasonic" : "ir", sg->bearing, sg->orientation,
                g->fov[sg->type], g->range[sg->type]);
    }
    fprintf(out, "]");
}
