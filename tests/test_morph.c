/* NEAT-M's rules (paper section II, docs/model.md section 7, NEAT-M). */
#include "helpers.h"
#include "morph.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static neatm_neat_def evolve_def(void)
{
    neatm_neat_def def = neatm_default_neat_def();
    def.n_outputs = 2;
    def.bias = NEATM_BIAS_FIXED;
    def.weight_min = -1;
    def.weight_max = 1;
    def.initial_density = 0.5;
    def.morph.mode = NEATM_MORPH_EVOLVE;
    def.n_inputs = morph_start_inputs(&def.morph);
    return def;
}

/* A NEAT-M start genome, as a population would make it. */
static neatm_genome *start(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng)
{
    neatm_genome *g = neatm_genome_create();
    neat_start_genome(def, t, rng, g);
    morph_start(def, rng, g);
    return g;
}

START_TEST(start_genome_has_one_ir_one_ultrasonic_and_the_ground)
{
    neatm_neat_def def = evolve_def();
    neatm_innovations t;
    innovations_init(&t, def.n_inputs + def.n_outputs + 1);
    neatm_rng rng = neatm_rng_seeded(3);
    int links = 0, possible = 0;
    for (int k = 0; k < 400; k++) {
        neatm_genome *g = start(&def, &t, &rng);
        ck_assert_int_eq(g->body.n_sensors, 2);
        ck_assert_int_eq(g->body.sensors[0].type, 0);
        ck_assert_int_eq(g->body.sensors[1].type, 1);
        ck_assert_int_eq(neatm_genome_count_nodes(g, NEATM_NODE_INPUT), 3); /* ground + 2 */
        for (int s = 0; s < 2; s++) {
            ck_assert(fabs(g->body.sensors[s].bearing) <= M_PI);
            ck_assert(fabs(g->body.sensors[s].orientation) <= M_PI / 2);
        }
        for (int ty = 0; ty < 2; ty++) {
            ck_assert(g->body.fov[ty] > 0 && g->body.fov[ty] <= M_PI);
            ck_assert(g->body.range[ty] > 0 && g->body.range[ty] <= 1.0);
        }
        for (int c = 0; c < g->n_conns; c++)
            links += !g->frozen[c];
        possible += 3 * 2;
        neatm_genome_destroy(g);
    }
    /* Initial density 0.5 of the input -> output links. */
    ck_assert_double_eq_tol((double)links / possible, 0.5, 0.03);
    innovations_free(&t);
}
END_TEST

START_TEST(bearing_wraps_and_orientation_clamps)
{
    ck_assert_double_eq_tol(morph_wrap_bearing(M_PI + 0.5), -M_PI + 0.5, 1e-12);
    ck_assert_double_eq_tol(morph_wrap_bearing(-M_PI - 0.25), M_PI - 0.25, 1e-12);
    ck_assert_double_eq_tol(morph_wrap_bearing(0.3 + 6 * M_PI), 0.3, 1e-9);
    ck_assert_double_eq(morph_wrap_bearing(1.0), 1.0);
    neatm_neat_def def = evolve_def();
    neatm_innovations t;
    innovations_init(&t, 10);
    neatm_rng rng = neatm_rng_seeded(4);
    neatm_genome *g = start(&def, &t, &rng);
    int at_limit = 0;
    for (int k = 0; k < 5000; k++) {
        morph_mutate_position(&def.morph, &rng, g);
        for (int s = 0; s < g->body.n_sensors; s++) {
            ck_assert(g->body.sensors[s].bearing >= -M_PI && g->body.sensors[s].bearing <= M_PI);
            ck_assert(g->body.sensors[s].orientation >= -M_PI / 2 &&
                      g->body.sensors[s].orientation <= M_PI / 2);
            at_limit += fabs(g->body.sensors[s].orientation) == M_PI / 2;
        }
    }
    ck_assert_int_gt(at_limit, 0); /* Cauchy(0, 5) often overshoots: clamped, not wrapped */
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

START_TEST(fov_and_range_belong_to_the_type_and_stay_in_limits)
{
    neatm_neat_def def = evolve_def();
    neatm_innovations t;
    innovations_init(&t, 10);
    neatm_rng rng = neatm_rng_seeded(5);
    neatm_genome *g = start(&def, &t, &rng);
    double before[2][2] = {{g->body.fov[0], g->body.range[0]}, {g->body.fov[1], g->body.range[1]}};
    int changed[2] = {0, 0};
    for (int k = 0; k < 2000; k++) {
        morph_mutate_fov_range(&def.morph, &rng, g);
        for (int ty = 0; ty < 2; ty++) {
            ck_assert(g->body.fov[ty] >= def.morph.fov_min && g->body.fov[ty] <= M_PI);
            ck_assert(g->body.range[ty] >= def.morph.range_min && g->body.range[ty] <= 1.0);
            changed[ty] |= g->body.fov[ty] != before[ty][0] || g->body.range[ty] != before[ty][1];
        }
    }
    ck_assert(changed[0] && changed[1]);
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

START_TEST(sensor_number_stays_between_one_and_the_maximum_with_spacing)
{
    neatm_neat_def def = evolve_def();
    def.morph.max_sensors = 7;
    def.morph.min_spacing = 0.3;
    neatm_innovations t;
    innovations_init(&t, 10);
    t.next_ext_gene = 2;
    neatm_rng rng = neatm_rng_seeded(6);
    neatm_genome *g = start(&def, &t, &rng);
    for (int k = 0; k < 100; k++)
        morph_add_sensor(&def, &t, &rng, g);
    ck_assert_int_le(g->body.n_sensors, 7);
    ck_assert_int_ge(g->body.n_sensors, 5);
    ck_assert_int_eq(neatm_genome_count_nodes(g, NEATM_NODE_INPUT), g->body.n_sensors + 1);
    /* Sensors added by the operator keep their distance from all others. */
    for (int i = 2; i < g->body.n_sensors; i++) {
        for (int j = 0; j < i; j++) {
            double d = fabs(morph_wrap_bearing(g->body.sensors[i].bearing - g->body.sensors[j].bearing));
            ck_assert_double_ge(d, 0.3 - 1e-12);
        }
        ck_assert_int_gt(g->sensor_genes[i].node, g->sensor_genes[i - 1].node); /* node order */
    }
    for (int k = 0; k < 100; k++)
        morph_remove_sensor(&rng, g);
    ck_assert_int_eq(g->body.n_sensors, 1); /* never fewer than one evolvable sensor */
    ck_assert_int_eq(neatm_genome_count_nodes(g, NEATM_NODE_INPUT), 2);
    /* No link is left from a removed sensor's node. */
    for (int c = 0; c < g->n_conns; c++)
        ck_assert_int_ge(neatm_genome_find_node(g, g->src[c]), 0);
    neatm_genome_destroy(g);
    innovations_free(&t);
}
END_TEST

START_TEST(new_sensor_links_are_sparse_and_small)
{
    neatm_neat_def def = evolve_def();
    def.morph.max_sensors = 16;
    def.morph.min_spacing = 0.0;
    neatm_innovations t;
    innovations_init(&t, 10);
    neatm_rng rng = neatm_rng_seeded(7);
    int links[2] = {0, 0}, added[2] = {0, 0};
    double sq[2] = {0, 0};
    for (int k = 0; k < 3000; k++) {
        neatm_genome *g = start(&def, &t, &rng);
        if (!morph_add_sensor(&def, &t, &rng, g)) {
            neatm_genome_destroy(g);
            continue;
        }
        int type = (int)g->body.sensors[g->body.n_sensors - 1].type;
        int node = g->sensor_genes[g->body.n_sensors - 1].node;
        added[type]++;
        for (int c = 0; c < g->n_conns; c++) {
            if (g->src[c] != node)
                continue;
            links[type]++;
            sq[type] += g->weight[c] * g->weight[c];
        }
        neatm_genome_destroy(g);
    }
    /* IR with p 0.6; each of the 2 outputs linked with p 0.1; weights N(0, 0.04) / N(0, 0.2). */
    ck_assert_double_eq_tol((double)added[0] / (added[0] + added[1]), 0.6, 0.03);
    for (int ty = 0; ty < 2; ty++)
        ck_assert_double_eq_tol((double)links[ty] / (2.0 * added[ty]), 0.1, 0.02);
    ck_assert_double_eq_tol(sqrt(sq[0] / links[0]), 0.04, 0.006);
    ck_assert_double_eq_tol(sqrt(sq[1] / links[1]), 0.2, 0.03);
    innovations_free(&t);
}
END_TEST

START_TEST(new_sensor_links_keep_the_weight_bounds)
{
    /* Ultrasonic links are N(0, 0.2): with bounds +-0.05 most are clamped, to the bound. */
    neatm_neat_def def = evolve_def();
    def.weight_min = -0.05;
    def.weight_max = 0.05;
    def.morph.add_ir = 0.0;
    def.morph.new_link_density = 1.0;
    def.morph.min_spacing = 0.0;
    neatm_innovations t;
    innovations_init(&t, 10);
    neatm_rng rng = neatm_rng_seeded(9);
    int at_bound = 0;
    for (int k = 0; k < 50; k++) {
        neatm_genome *g = start(&def, &t, &rng);
        ck_assert(morph_add_sensor(&def, &t, &rng, g));
        for (int c = 0; c < g->n_conns; c++) {
            if (g->src[c] != g->sensor_genes[g->body.n_sensors - 1].node)
                continue;
            ck_assert_double_le(fabs(g->weight[c]), 0.05);
            at_bound += fabs(g->weight[c]) == 0.05;
        }
        neatm_genome_destroy(g);
    }
    ck_assert_int_gt(at_bound, 50);
    innovations_free(&t);
}
END_TEST

static void set_sensor(neatm_genome *g, int s, int id, int type, double b, double o)
{
    g->sensor_genes[s].id = id;
    g->body.sensors[s].type = type;
    g->body.sensors[s].bearing = b;
    g->body.sensors[s].orientation = o;
    g->sensor_genes[s].node = 2 + s;
}

START_TEST(equation_1_matches_hand_computation)
{
    neatm_neat_def def = evolve_def();
    neatm_genome *a = bare_genome(3, 2), *b = bare_genome(3, 2);
    a->body.n_sensors = b->body.n_sensors = 2;
    set_sensor(a, 0, 0, 0, 3.0, 0.5);
    set_sensor(b, 0, 0, 0, -3.0, -0.5);  /* across the +-pi seam: 2pi - 6 apart */
    set_sensor(a, 1, 1, 1, 0.0, 0.0);
    set_sensor(b, 1, 1, 1, 1.0, 0.0);
    a->body.fov[0] = 1.0; b->body.fov[0] = 2.0;     /* IR */
    a->body.fov[1] = 0.5; b->body.fov[1] = 0.5;     /* ultrasonic */
    a->body.range[0] = 0.2; b->body.range[0] = 0.6;
    a->body.range[1] = 0.1; b->body.range[1] = 0.3;
    /* No connection genes: delta_n = 0. Per matched pair, normalised to [0, 1]: */
    double B = ((2 * M_PI - 6.0) / M_PI + 1.0 / M_PI) / 2;
    double O = (1.0 / M_PI + 0.0) / 2;
    double span_r = 1.0 - 0.01, span_f = M_PI - 0.01;
    double R = (0.4 / span_r + 0.2 / span_r) / 2;
    double F = (1.0 / span_f + 0.0) / 2;
    double want = 0.4 * B + 0.1 * O + 0.25 * R + 0.25 * F;
    ck_assert_double_eq_tol(neatm_compatibility(&def, a, b), want, 1e-12);
    /* No sensor matched by id: those terms are 0, not a division by zero. */
    b->sensor_genes[0].id = 7;
    b->sensor_genes[1].id = 8;
    ck_assert_double_eq(neatm_compatibility(&def, a, b), 0.0);
    neatm_genome_destroy(a);
    neatm_genome_destroy(b);
}
END_TEST

static neatm_eval eval_bearing(void *ctx, neatm_network *net, const neatm_genome *g,
                               neatm_trial *trial)
{
    double in[NEATM_MAX_SENSORS + 1] = {0}, out[2];
    (void)ctx;
    (void)trial;
    in[1] = 0.5;
    ck_assert_int_eq(neatm_network_activate(net, in, net->n_inputs, out, 2), 0);
    double f = out[0] + (g->body.n_sensors ? 0.1 * cos(g->body.sensors[0].bearing) : 0.0);
    neatm_eval e = {f > 0 ? f : 0, 0, 0};
    return e;
}

START_TEST(neat_never_changes_a_fixed_morphology)
{
    neatm_neat_def def = evolve_def();
    neatm_morphology body = neatm_khepera_morphology();
    neatm_morph_fix_body(&def.morph, &body);
    def.initial_density = 1.0;
    def.population = 30;
    def.add_node = 0.3;
    def.add_link = 0.3;
    def.remove_link = 0.2;
    neatm_population *pop = neatm_population_create(&def, 11);
    for (int gen = 0; gen < 40; gen++) {
        neatm_population_evaluate(pop, eval_bearing, NULL);
        neatm_population_reproduce(pop);
    }
    int hidden = 0;
    for (int i = 0; i < 30; i++) {
        const neatm_genome *g = neatm_population_genome(pop, i);
        ck_assert_int_eq(g->body.n_sensors, 6);
        for (int s = 0; s < 6; s++) {
            ck_assert_int_eq(g->body.sensors[s].type, body.sensors[s].type);
            ck_assert(g->body.sensors[s].bearing == body.sensors[s].bearing);
            ck_assert(g->body.sensors[s].orientation == 0.0);
            ck_assert_int_eq(g->sensor_genes[s].node, 2 + s); /* input 1 is the ground sensor */
        }
        ck_assert(g->body.fov[0] == 0.2 && g->body.fov[1] == 1.22);
        ck_assert(g->body.range[0] == 0.05 && g->body.range[1] == 0.1);
        ck_assert_int_eq(neatm_genome_count_nodes(g, NEATM_NODE_INPUT), 7);
        hidden += neatm_genome_count_nodes(g, NEATM_NODE_HIDDEN);
    }
    ck_assert_int_gt(hidden, 0); /* the controllers did evolve */
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(genome_file_keeps_the_body)
{
    neatm_neat_def def = evolve_def();
    neatm_innovations t;
    innovations_init(&t, 10);
    neatm_rng rng = neatm_rng_seeded(8);
    neatm_genome *g = start(&def, &t, &rng);
    morph_add_sensor(&def, &t, &rng, g);
    char *dir = make_temp_dir(), path[512];
    neatm_status err = {0};
    snprintf(path, sizeof path, "%s/m.genome", dir);
    ck_assert_int_eq(neatm_genome_save(g, path, NULL), 0);
    neatm_genome *back = neatm_genome_load(path, &err);
    ck_assert_msg(back != NULL, "%s", status_text(&err));
    ck_assert_int_eq(back->body.n_sensors, g->body.n_sensors);
    size_t n = (size_t)g->body.n_sensors;
    ck_assert(memcmp(back->body.sensors, g->body.sensors, n * sizeof g->body.sensors[0]) == 0);
    ck_assert(memcmp(back->sensor_genes, g->sensor_genes, n * sizeof g->sensor_genes[0]) == 0);
    ck_assert(memcmp(back->body.fov, g->body.fov, sizeof g->body.fov) == 0);
    ck_assert(memcmp(back->body.range, g->body.range, sizeof g->body.range) == 0);
    neatm_genome_destroy(g);
    neatm_genome_destroy(back);
    innovations_free(&t);
    remove_tree(dir);
    free(dir);
}
END_TEST

/* Links from or to a node. */
static int links_of(const neatm_genome *g, int node)
{
    int n = 0;
    for (int c = 0; c < g->n_conns; c++)
        n += g->src[c] == node || g->dst[c] == node;
    return n;
}

/* Does g still have before's (only) link from or to node? */
static int still_has_link_of(const neatm_genome *g, const neatm_genome *before, int node)
{
    for (int c = 0; c < before->n_conns; c++)
        if (before->src[c] == node || before->dst[c] == node)
            for (int d = 0; d < g->n_conns; d++)
                if (g->innov[d] == before->innov[c])
                    return 1;
    return 0;
}

static int has_sensor(const neatm_genome *g, int id)
{
    for (int s = 0; s < g->body.n_sensors; s++)
        if (g->sensor_genes[s].id == id)
            return 1;
    return 0;
}

START_TEST(remove_sensor_unlinked_removes_a_sensor_exactly_when_its_last_link_goes)
{
    /* The authors' rule: with remove_sensor unlinked a sensor goes when link removal takes
     * its input's last link (and only then: a sensor that never had a link stays), one
     * always stays, and the number mutation only adds. With remove_sensor operator, link
     * removal never takes a sensor. */
    for (int mode = 0; mode < 2; mode++) {
        neatm_neat_def def = evolve_def();
        def.morph.remove_sensor = mode ? NEATM_REMOVE_SENSOR_UNLINKED : NEATM_REMOVE_SENSOR_OPERATOR;
        def.morph.min_spacing = 0.0;
        def.morph.new_link_density = 0.5;
        neatm_innovations t;
        innovations_init(&t, 10);
        t.next_ext_gene = 2;
        neatm_rng rng = neatm_rng_seeded(40 + mode);
        int removed = 0, kept_unlinked = 0;
        for (int k = 0; k < 200; k++) {
            neatm_genome *g = start(&def, &t, &rng);
            for (int i = 0; i < 4; i++)
                morph_add_sensor(&def, &t, &rng, g);
            neatm_genome *before = neatm_genome_create();
            while (g->n_conns > 2) { /* the two fixed bias links stay */
                neatm_genome_copy(before, g);
                ck_assert(neat_mutate_remove_link(&def, &rng, g));
                /* One link goes, and only it: a sensor goes only with no links left. */
                ck_assert_int_eq(g->n_conns, before->n_conns - 1);
                for (int s = 0; s < before->body.n_sensors; s++) {
                    const neatm_sensor_gene *sg = &before->sensor_genes[s];
                    int lost_last = links_of(before, sg->node) == 1 && !still_has_link_of(g, before, sg->node);
                    int goes = mode && lost_last && before->body.n_sensors > 1;
                    ck_assert_int_eq(has_sensor(g, sg->id), !goes);
                    removed += goes;
                    kept_unlinked += !has_sensor(g, sg->id) ? 0 : links_of(g, sg->node) == 0;
                }
                ck_assert_int_eq(neatm_genome_count_nodes(g, NEATM_NODE_INPUT), g->body.n_sensors + 1);
            }
            neatm_genome_destroy(before);
            int n = g->body.n_sensors;
            for (int i = 0; i < 20; i++)
                morph_mutate(&def, &t, &rng, g);
            if (mode)
                ck_assert_int_ge(g->body.n_sensors, n); /* no remove-sensor operator */
            neatm_genome_destroy(g);
        }
        if (mode)
            ck_assert_int_gt(removed, 200);
        ck_assert_int_gt(kept_unlinked, 0);
        innovations_free(&t);
    }
}
END_TEST

START_TEST(a_new_sensor_linked_always_gets_a_link)
{
    /* new_sensor_linked: a new sensor whose density draws made no link gets one (the
     * authors' NEATMMutateAddSensor); without it, density 0 makes none. */
    for (int linked = 0; linked < 2; linked++) {
        neatm_neat_def def = evolve_def();
        def.morph.new_link_density = 0.0;
        def.morph.new_sensor_linked = linked;
        def.morph.min_spacing = 0.0;
        neatm_innovations t;
        innovations_init(&t, 10);
        neatm_rng rng = neatm_rng_seeded(12);
        for (int k = 0; k < 100; k++) {
            neatm_genome *g = start(&def, &t, &rng);
            ck_assert(morph_add_sensor(&def, &t, &rng, g));
            int node = g->sensor_genes[g->body.n_sensors - 1].node;
            ck_assert_int_eq(links_of(g, node), linked);
            neatm_genome_destroy(g);
        }
        innovations_free(&t);
    }
}
END_TEST

START_TEST(the_position_operator_moves_one_or_two_sensors_one_way)
{
    /* The authors' position operator: 1 or 2 distinct sensors, all bearings or all
     * orientations; both counts and both angles happen. */
    neatm_neat_def def = evolve_def();
    def.morph.min_spacing = 0.0;
    neatm_innovations t;
    innovations_init(&t, 10);
    neatm_rng rng = neatm_rng_seeded(13);
    int seen[3][2] = {{0}};
    neatm_genome *g = start(&def, &t, &rng), *before = neatm_genome_create();
    for (int i = 0; i < 3; i++)
        morph_add_sensor(&def, &t, &rng, g);
    for (int k = 0; k < 400; k++) {
        neatm_genome_copy(before, g);
        ck_assert(morph_mutate_positions(&def.morph, &rng, g));
        int bearings = 0, orientations = 0;
        for (int s = 0; s < g->body.n_sensors; s++) {
            bearings += g->body.sensors[s].bearing != before->body.sensors[s].bearing;
            orientations += g->body.sensors[s].orientation != before->body.sensors[s].orientation;
        }
        ck_assert_msg(!(bearings && orientations), "both angles moved");
        int moved = bearings + orientations;
        ck_assert_int_le(moved, 2);
        seen[moved][bearings > 0]++;
        ck_assert(!memcmp(g->body.fov, before->body.fov, sizeof g->body.fov));
    }
    /* A clamped orientation may not move: a few 0s and 1s of a 2 are fine. */
    ck_assert_int_gt(seen[1][1], 50);
    ck_assert_int_gt(seen[2][1], 50);
    ck_assert_int_gt(seen[1][0] + seen[2][0], 100);
    ck_assert_int_gt(seen[2][0], 20);
    neatm_genome_destroy(g);
    neatm_genome_destroy(before);
    innovations_free(&t);
}
END_TEST

START_TEST(one_operator_body_operators_change_only_the_body_and_follow_the_rates)
{
    /* NEAT-M under one_operator: the body's three operators follow the network's in the
     * table; position and FOV/range change only sensor genes, the number operator adds
     * (remove_sensor unlinked) a sensor and its links but no old weight. 16000 draws of the
     * authors' eight rates: a chi-square below 40 with 7 degrees of freedom (fixed seed). */
    neatm_neat_def def = evolve_def();
    def.variation = NEATM_VARIATION_ONE_OPERATOR;
    def.morph.remove_sensor = NEATM_REMOVE_SENSOR_UNLINKED;
    def.morph.min_spacing = 0.0;
    def.rate_crossover = 0.32;
    def.rate_weights = 0.375;
    def.rate_add_node = 0.05;
    def.rate_add_link = 0.05;
    def.rate_remove_link = 0.005;
    double rates[NEAT_MAX_OPS];
    int n = neat_operator_rates(&def, rates);
    ck_assert_int_eq(n, NEAT_N_CORE_OPS + 3);
    neatm_innovations t;
    innovations_init(&t, 10);
    t.next_ext_gene = 2;
    neatm_rng rng = neatm_rng_seeded(14);
    neatm_genome *parent = NULL, *child = neatm_genome_create();
    enum { DRAWS = 16000 };
    int count[NEAT_MAX_OPS] = {0};
    for (int k = 0; k < DRAWS; k++) {
        if (k % 200 == 0) {
            neatm_genome_destroy(parent);
            parent = start(&def, &t, &rng);
        }
        int op = neat_draw_operator(&rng, rates, n);
        count[op]++;
        if (op < NEAT_N_CORE_OPS)
            continue;
        neatm_genome_copy(child, parent);
        neat_apply_operator(&def, &t, &rng, child, op);
        int same_net = child->n_conns == parent->n_conns && child->n_nodes == parent->n_nodes;
        for (int c = 0; same_net && c < parent->n_conns; c++)
            same_net = child->weight[c] == parent->weight[c] && child->innov[c] == parent->innov[c];
        if (op < NEAT_N_CORE_OPS + 2) {
            ck_assert(same_net);
        } else {
            ck_assert_int_eq(child->body.n_sensors, parent->body.n_sensors + 1);
            for (int c = 0; c < parent->n_conns; c++) /* old genes unchanged, in place */
                ck_assert_double_eq(child->weight[c], parent->weight[c]);
        }
    }
    /* The authors' table, NEATMUtil.java:98-146 (it sums to 1). */
    static const double authors[] = {0.32, 0.375, 0.05, 0.05, 0.005, 0.1, 0.05, 0.05};
    double chi2 = 0.0;
    for (int op = 0; op < n; op++) {
        double expected = DRAWS * authors[op];
        chi2 += (count[op] - expected) * (count[op] - expected) / expected;
        /* And each alone within 5 standard deviations. */
        ck_assert_msg(fabs(count[op] - expected) < 5 * sqrt(expected), "operator %d: %d draws, "
                      "%g expected", op, count[op], expected);
    }
    ck_assert_msg(chi2 < 40.0, "chi-square %g", chi2);
    neatm_genome_destroy(parent);
    neatm_genome_destroy(child);
    innovations_free(&t);
}
END_TEST

START_TEST(a_fov_or_range_mutation_changes_the_whole_type_by_one_draw)
{
    /* FOV and range are genes of the type, not of a sensor (docs/model.md 7.5): one draw
     * changes what every sensor of that type sees, and one value of one type only. */
    neatm_neat_def def = evolve_def();
    def.morph.min_spacing = 0.0;
    def.morph.fov_range_dist = neatm_dist_make(NEATM_DIST_UNIFORM, 0.01, 0.01);
    neatm_innovations t;
    innovations_init(&t, 10);
    neatm_rng rng = neatm_rng_seeded(15);
    neatm_genome *g = start(&def, &t, &rng), *before = neatm_genome_create();
    for (int k = 0; k < 100; k++) {
        g->body.fov[0] = g->body.fov[1] = 1.0;
        g->body.range[0] = g->body.range[1] = 0.5;
        neatm_genome_copy(before, g);
        morph_mutate_fov_range(&def.morph, &rng, g);
        int changed = 0;
        for (int ty = 0; ty < neatm_sensor_type_count(); ty++)
            changed += (g->body.fov[ty] != before->body.fov[ty]) + (g->body.range[ty] != before->body.range[ty]);
        ck_assert_int_eq(changed, 1);
    }
    neatm_genome_destroy(g);
    neatm_genome_destroy(before);
    innovations_free(&t);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("morph");
    TCase *tc = tcase_create("morph");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, start_genome_has_one_ir_one_ultrasonic_and_the_ground);
    tcase_add_test(tc, bearing_wraps_and_orientation_clamps);
    tcase_add_test(tc, fov_and_range_belong_to_the_type_and_stay_in_limits);
    tcase_add_test(tc, sensor_number_stays_between_one_and_the_maximum_with_spacing);
    tcase_add_test(tc, new_sensor_links_are_sparse_and_small);
    tcase_add_test(tc, new_sensor_links_keep_the_weight_bounds);
    tcase_add_test(tc, equation_1_matches_hand_computation);
    tcase_add_test(tc, neat_never_changes_a_fixed_morphology);
    tcase_add_test(tc, genome_file_keeps_the_body);
    tcase_add_test(tc, remove_sensor_unlinked_removes_a_sensor_exactly_when_its_last_link_goes);
    tcase_add_test(tc, a_new_sensor_linked_always_gets_a_link);
    tcase_add_test(tc, the_position_operator_moves_one_or_two_sensors_one_way);
    tcase_add_test(tc, one_operator_body_operators_change_only_the_body_and_follow_the_rates);
    tcase_add_test(tc, a_fov_or_range_mutation_changes_the_whole_type_by_one_draw);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
