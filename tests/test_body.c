/* The body module (include/neatm/body.h): the sensor types' table, the genome format that
 * names every body parameter (version 2) beside the positional one (version 1), and what a
 * spec's types in use decide (docs/model.md 3.11, 3.12). */
#include "helpers.h"
#include "morph.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Bias 0, ground 1, sensors 2 and 3, outputs 4 and 5: an IR and an ultrasonic sensor. */
static neatm_genome *two_sensor_genome(void)
{
    neatm_genome *g = bare_genome(3, 2);
    neatm_genome_add_conn(g, 0, 2, 4, 0.5, 1, 0);
    neatm_genome_add_conn(g, 1, 3, 5, -0.25, 1, 0);
    g->body.n_sensors = 2;
    g->body.sensors[0] = (neatm_sensor){NEATM_SENSOR_IR, 0.1, -0.2};
    g->sensor_genes[0] = (neatm_sensor_gene){0, 2};
    g->body.sensors[1] = (neatm_sensor){NEATM_SENSOR_ULTRASONIC, -M_PI, M_PI / 2};
    g->sensor_genes[1] = (neatm_sensor_gene){3, 3};
    g->body.fov[0] = 0.3;
    g->body.fov[1] = M_PI;
    g->body.range[0] = 1.0 / 3.0;
    g->body.range[1] = 0.7;
    return g;
}

static neatm_genome *read_text_genome(const char *text, neatm_status *status)
{
    FILE *f = fmemopen((void *)text, strlen(text), "r");
    neatm_genome *g = neatm_genome_read(f, status);
    fclose(f);
    return g;
}

static void assert_same_body(const neatm_genome *a, const neatm_genome *b)
{
    ck_assert_int_eq(a->body.n_sensors, b->body.n_sensors);
    for (int s = 0; s < a->body.n_sensors; s++) {
        ck_assert_int_eq(a->sensor_genes[s].id, b->sensor_genes[s].id);
        ck_assert_int_eq(a->body.sensors[s].type, b->body.sensors[s].type);
        ck_assert(a->body.sensors[s].bearing == b->body.sensors[s].bearing);
        ck_assert(a->body.sensors[s].orientation == b->body.sensors[s].orientation);
        ck_assert_int_eq(a->sensor_genes[s].node, b->sensor_genes[s].node);
    }
    for (int t = 0; t < neatm_sensor_type_count(); t++)
        ck_assert(a->body.fov[t] == b->body.fov[t] && a->body.range[t] == b->body.range[t]);
}

START_TEST(the_paper_s_two_types_are_written_in_format_1_as_always)
{
    neatm_genome *g = two_sensor_genome();
    char *text = text_of(g, 0);
    ck_assert_ptr_nonnull(strstr(text, "neatm-genome 1\n"));
    ck_assert_ptr_nonnull(strstr(text, "\nsensors 2 0x1.3333333333333p-2 0x1.921fb54442d18p+1 "
                                       "0x1.5555555555555p-2 0x1.6666666666666p-1\n"));
    ck_assert_ptr_nonnull(strstr(text, "\n0 ir 0x1.999999999999ap-4 -0x1.999999999999ap-3 2\n"));
    free(text);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(format_2_names_every_body_parameter_and_round_trips_exactly)
{
    neatm_genome *g = two_sensor_genome();
    char *text = text_of(g, 2);
    neatm_status err = {0};
    ck_assert_ptr_nonnull(text);
    ck_assert_ptr_nonnull(strstr(text, "neatm-genome 2\n"));
    ck_assert_ptr_nonnull(strstr(text, "\nbody sensors=2 types=2\n"
                                       "type name=ir fov=0x1.3333333333333p-2 "
                                       "range=0x1.5555555555555p-2\n"
                                       "type name=ultrasonic fov=0x1.921fb54442d18p+1 "
                                       "range=0x1.6666666666666p-1\n"
                                       "sensor id=0 type=ir bearing=0x1.999999999999ap-4 "
                                       "orientation=-0x1.999999999999ap-3 node=2\n"
                                       "sensor id=3 type=ultrasonic bearing=-0x1.921fb54442d18p+1 "
                                       "orientation=0x1.921fb54442d18p+0 node=3\n"
                                       "end\n"));
    neatm_genome *back = read_text_genome(text, &err);
    ck_assert_msg(back != NULL, "%s", status_text(&err));
    assert_same_body(g, back);
    char *again = text_of(back, 2);
    ck_assert_str_eq(text, again);
    /* The same genome in format 1 reads back the same. */
    char *v1 = text_of(g, 1);
    neatm_genome *back1 = read_text_genome(v1, &err);
    ck_assert_msg(back1 != NULL, "%s", status_text(&err));
    assert_same_body(back, back1);
    free(v1);
    free(again);
    free(text);
    neatm_genome_destroy(back1);
    neatm_genome_destroy(back);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(a_bodiless_genome_has_an_empty_body_in_format_2)
{
    neatm_genome *g = bare_genome(2, 1);
    char *text = text_of(g, 2);
    neatm_status err = {0};
    ck_assert_ptr_nonnull(strstr(text, "\nbody sensors=0 types=0\nend\n"));
    neatm_genome *back = read_text_genome(text, &err);
    ck_assert_msg(back != NULL, "%s", status_text(&err));
    ck_assert_int_eq(back->body.n_sensors, 0);
    free(text);
    neatm_genome_destroy(back);
    neatm_genome_destroy(g);
}
END_TEST

/* The genome's format 2 text with its first line starting with `from` replaced by `to`. */
static char *with_line(const char *from, const char *to)
{
    neatm_genome *g = two_sensor_genome();
    char *text = text_of(g, 2);
    neatm_genome_destroy(g);
    char *at = strstr(text, from);
    ck_assert_ptr_nonnull(at);
    char *eol = strchr(at, '\n');
    char *out = malloc(strlen(text) + strlen(to) + 1);
    sprintf(out, "%.*s%s%s", (int)(at - text), text, to, eol);
    free(text);
    return out;
}

/* What reading that text says; it must fail. */
static const char *refusal(const char *from, const char *to)
{
    static neatm_status err;
    char *text = with_line(from, to);
    neatm_genome *g = read_text_genome(text, &err);
    ck_assert_msg(g == NULL, "read: %s", text);
    free(text);
    return status_text(&err);
}

START_TEST(a_malformed_format_2_body_line_is_refused_naming_line_and_problem)
{
    /* The ir sensor is on line 18 (magic, 3 values, nodes 1 + 6, conns 1 + 2, body, 2 types). */
    const char *e = refusal("sensor id=0", "sensor id=0 type=ir bearing=0 orientation=0");
    ck_assert_msg(strstr(e, "line 18: 'sensor' line without 'node='") != NULL, "%s", e);
    e = refusal("sensor id=0", "sensor id=0 type=sonar bearing=0 orientation=0 node=2");
    ck_assert_msg(strstr(e, "line 18: unknown sensor type 'sonar' (known: ir, ultrasonic") != NULL,
                  "%s", e);
    e = refusal("sensor id=0", "sensor id=0 type=ir bearing=0 orientation=0 node=2 colour=red");
    ck_assert_msg(strstr(e, "line 18: unknown key 'colour'") != NULL, "%s", e);
    e = refusal("sensor id=0", "sensor id=0 type=ir bearing=zero orientation=0 node=2");
    ck_assert_msg(strstr(e, "line 18: bad number in 'bearing='") != NULL, "%s", e);
    e = refusal("sensor id=0", "sensor id=0 id=1 type=ir bearing=0 orientation=0 node=2");
    ck_assert_msg(strstr(e, "line 18: 'id' given twice") != NULL, "%s", e);
    e = refusal("type name=ir", "type name=ir fov=0.5");
    ck_assert_msg(strstr(e, "line 16: 'type' line without 'range='") != NULL, "%s", e);
    e = refusal("body sensors", "body sensors=99 types=2");
    ck_assert_msg(strstr(e, "line 15: bad count in 'sensors='") != NULL, "%s", e);
    e = refusal("body sensors", "sensors 2 0.3 3.14 0.3 0.7");
    ck_assert_msg(strstr(e, "line 15: expected 'body sensors=... types=...'") != NULL, "%s", e);
    /* Cut short after the body line: the end of the file is named. */
    neatm_genome *g = two_sensor_genome();
    char *text = text_of(g, 2);
    *(strstr(text, "\ntype name=ir") + 1) = '\0';
    neatm_status err = {0};
    ck_assert_ptr_null(read_text_genome(text, &err));
    ck_assert_msg(strstr(status_text(&err), "line 16: unexpected end of file") != NULL, "%s",
                  status_text(&err));
    free(text);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(an_earlier_champion_file_still_loads)
{
    /* A NEAT-M champion of the energy study, written before format 2 (docs/results). */
    char path[4096];
    neatm_status err = {0};
    snprintf(path, sizeof path, "%s/docs/results/energy/off/neatm/run-01/champion.genome",
             SOURCE_ROOT);
    neatm_genome *g = neatm_genome_load(path, &err);
    ck_assert_msg(g != NULL, "%s", status_text(&err));
    ck_assert_int_gt(g->body.n_sensors, 0);
    /* Written again, it is the same bytes: format 1 for the paper's types. */
    char *text = text_of(g, 0), *file = read_text(path);
    ck_assert_str_eq(text, file);
    free(text);
    free(file);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(every_type_has_its_row)
{
    ck_assert_int_ge(neatm_sensor_type_count(), 2);
    ck_assert_int_le(neatm_sensor_type_count(), NEATM_MAX_SENSOR_TYPES);
    for (int t = 0; t < neatm_sensor_type_count(); t++) {
        const neatm_sensor_type_info *row = neatm_sensor_types(t);
        ck_assert_ptr_nonnull(row->name);
        ck_assert_ptr_nonnull(row->label);
        ck_assert_ptr_nonnull(row->colour);
        ck_assert_ptr_nonnull(row->source);
        ck_assert_msg((row->read != NULL) != (row->sense != NULL),
                      "%s must see objects (read) or sense for itself, one of the two", row->name);
        ck_assert_int_eq(neatm_sensor_type_named(row->name), t);
    }
    ck_assert_str_eq(neatm_sensor_types(NEATM_SENSOR_IR)->name, "ir");
    ck_assert_str_eq(neatm_sensor_types(NEATM_SENSOR_ULTRASONIC)->name, "ultrasonic");
}
END_TEST

START_TEST(each_sensor_is_billed_at_its_own_type_s_fov_and_range)
{
    neatm_sim_def def = neatm_default_sim_def();
    def.energy_per_sensor = 1.0;
    def.energy_per_range = 10.0;
    def.energy_per_fov = 100.0;
    neatm_morphology m = {0};
    m.n_sensors = 3;
    m.sensors[0].type = NEATM_SENSOR_IR;
    m.sensors[1].type = NEATM_SENSOR_ULTRASONIC;
    m.sensors[2].type = NEATM_SENSOR_ULTRASONIC;
    m.fov[0] = 0.25;
    m.range[0] = 0.5;
    m.fov[1] = 0.125;
    m.range[1] = 0.0625;
    /* IR 1 + 5 + 25, ultrasonic twice 1 + 0.625 + 12.5. */
    ck_assert_double_eq(neatm_body_cost(&def, &m), 31.0 + 2 * 14.125);
}
END_TEST

START_TEST(a_type_no_spec_uses_draws_nothing_at_generation_0)
{
    /* The default NEAT-M start: one IR and one ultrasonic sensor, a bearing and an
     * orientation each, then a FOV and a range for each of the paper's two types: 8 uniform
     * draws, however many types the library has. */
    neatm_spec spec = neatm_gathering_spec();
    neatm_neat_def def = neatm_experiment_def(&spec, NEATM_METHOD_NEATM);
    neatm_rng a = neatm_rng_seeded(7), b = neatm_rng_seeded(7);
    neatm_genome *g = neatm_genome_create();
    morph_start(&def, &a, g);
    for (int k = 0; k < 8; k++)
        neatm_rng_uniform(&b);
    ck_assert_uint_eq(neatm_rng_next(&a), neatm_rng_next(&b));
    ck_assert_int_eq(g->body.n_sensors, 2);
    for (int t = NEATM_PAPER_SENSOR_TYPES; t < neatm_sensor_type_count(); t++) {
        ck_assert(g->body.fov[t] == 0.0 && g->body.range[t] == 0.0);
        ck_assert(!morph_type_in_use(&def.morph, t));
    }
    ck_assert(morph_type_in_use(&def.morph, NEATM_SENSOR_IR));
    ck_assert(morph_type_in_use(&def.morph, NEATM_SENSOR_ULTRASONIC));
    neatm_genome_destroy(g);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("body");
    TCase *tc = tcase_create("body");
    tcase_add_test(tc, every_type_has_its_row);
    tcase_add_test(tc, the_paper_s_two_types_are_written_in_format_1_as_always);
    tcase_add_test(tc, format_2_names_every_body_parameter_and_round_trips_exactly);
    tcase_add_test(tc, a_bodiless_genome_has_an_empty_body_in_format_2);
    tcase_add_test(tc, a_malformed_format_2_body_line_is_refused_naming_line_and_problem);
    tcase_add_test(tc, an_earlier_champion_file_still_loads);
    tcase_add_test(tc, each_sensor_is_billed_at_its_own_type_s_fov_and_range);
    tcase_add_test(tc, a_type_no_spec_uses_draws_nothing_at_generation_0);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
