/* The light sensor (docs/model.md 3.13): a sensor type added as one file and one line of the
 * table, seen through the simulator, the genome file, evolution and generations.csv. */
#include "helpers.h"
#include "morph.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int light(void)
{
    int t = neatm_sensor_type_named("light");
    ck_assert_int_ge(t, NEATM_PAPER_SENSOR_TYPES);
    return t;
}

/* What one robot's light sensor (bearing 0, facing out) reads at (x, y) with this heading,
 * on the default arena (unit square, zone [0.25, 0.75] x [0, 0.1], robot radius 0.002). */
static double light_reads(double x, double y, double heading, double fov, double range,
                          int block_between)
{
    neatm_sim_def def = neatm_default_sim_def();
    neatm_morphology m = {0};
    m.n_sensors = 2;
    m.sensors[0].type = (neatm_sensor_type)light();
    m.sensors[1].type = NEATM_SENSOR_ULTRASONIC; /* to see what the light sensor does not */
    m.fov[light()] = fov;
    m.range[light()] = range;
    m.fov[NEATM_SENSOR_ULTRASONIC] = 0.5;
    m.range[NEATM_SENSOR_ULTRASONIC] = 1.0;
    neatm_world *w = neatm_world_create_empty(&def, &m);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(neatm_world_add_robot(w, x, y, heading), 0);
    if (block_between)
        ck_assert_int_ge(neatm_world_add_block(w, NEATM_BLOCK_LARGE, x, 0.3), 0);
    double v[3];
    neatm_world_sense(w, 0, v);
    if (block_between)
        ck_assert_double_gt(v[1], 0.5); /* the ultrasonic sensor sees the block ... */
    neatm_world_destroy(w);
    return v[0];
}

START_TEST(the_light_sensor_reads_the_zone_s_nearest_point_in_its_cone)
{
    /* Facing south from (0.5, 0.5): the apex at y 0.498, the zone's edge at 0.1. */
    ck_assert_double_eq_tol(light_reads(0.5, 0.5, -M_PI / 2, 0.2, 1.0, 0), 1 - 0.398, 1e-12);
    ck_assert_double_eq_tol(light_reads(0.5, 0.5, -M_PI / 2, 0.2, 0.5, 0), 1 - 0.398 / 0.5,
                            1e-12);
    /* ... and blocks do not hide the zone from it. */
    ck_assert_double_eq_tol(light_reads(0.5, 0.5, -M_PI / 2, 0.2, 1.0, 1), 1 - 0.398, 1e-12);
    /* Beyond the range, or facing away: 0. */
    ck_assert_double_eq(light_reads(0.5, 0.5, -M_PI / 2, 0.2, 0.3, 0), 0.0);
    ck_assert_double_eq(light_reads(0.5, 0.5, M_PI / 2, 0.2, 1.0, 0), 0.0);
    /* Its apex in the zone: 1. */
    ck_assert_double_eq(light_reads(0.5, 0.05, 0.0, 0.2, 0.1, 0), 1.0);
}
END_TEST

START_TEST(past_the_zone_s_nearest_point_it_reads_where_a_cone_edge_enters)
{
    /* Facing east from (0.3, 0.5), FOV 2: the zone's nearest point (straight below) is
     * outside the cone; its lower edge, 1 rad below the axis, enters the zone's top at
     * distance 0.4 / sin(1), at x 0.302 + 0.4 / tan(1) = 0.559. */
    ck_assert_double_eq_tol(light_reads(0.3, 0.5, 0.0, 2.0, 1.0, 0), 1 - 0.4 / sin(1.0), 1e-12);
    /* FOV 1: that edge meets y 0.1 at x 0.302 + 0.4 / tan(0.5) = 1.03, past the zone. */
    ck_assert_double_eq(light_reads(0.3, 0.5, 0.0, 1.0, 1.0, 0), 0.0);
}
END_TEST

/* Bias 0, ground 1, a light sensor on 2, outputs 3 and 4. */
static neatm_genome *light_genome(void)
{
    neatm_genome *g = bare_genome(2, 2);
    neatm_genome_add_conn(g, 0, 2, 3, 0.75, 1, 0);
    g->body.n_sensors = 1;
    g->body.sensors[0] = (neatm_sensor){(neatm_sensor_type)light(), -1.0, 0.25};
    g->sensor_genes[0] = (neatm_sensor_gene){5, 2};
    g->body.fov[light()] = 0.7;
    g->body.range[light()] = 0.9;
    g->body.fov[0] = g->body.fov[1] = 0.5; /* drawn at generation 0, as for every NEAT-M genome */
    g->body.range[0] = g->body.range[1] = 0.125;
    return g;
}

START_TEST(a_genome_with_a_light_sensor_is_written_in_format_2_and_reads_back)
{
    neatm_genome *g = light_genome();
    char *text = text_of(g, 0);
    neatm_status err = {0};
    ck_assert_ptr_nonnull(strstr(text, "neatm-genome 2\n"));
    ck_assert_ptr_nonnull(strstr(text, "\ntype name=light fov=0x1.6666666666666p-1 "
                                       "range=0x1.ccccccccccccdp-1\n"));
    ck_assert_ptr_nonnull(strstr(text, "\nsensor id=5 type=light bearing=-0x1p+0 "
                                       "orientation=0x1p-2 node=2\n"));
    ck_assert_ptr_null(text_of(g, 1)); /* format 1 cannot hold it */
    FILE *f = fmemopen(text, strlen(text), "r");
    neatm_genome *back = neatm_genome_read(f, &err);
    fclose(f);
    ck_assert_msg(back != NULL, "%s", status_text(&err));
    char *again = text_of(back, 0);
    ck_assert_str_eq(text, again);
    /* Described in words with its type. */
    char *words = NULL;
    size_t len = 0;
    f = open_memstream(&words, &len);
    neatm_genome_describe(back, f);
    fclose(f);
    ck_assert_msg(strstr(words, "body: 0 IR, 0 ultrasonic and 1 light sensors") != NULL, "%s",
                  words);
    ck_assert_msg(strstr(words, "light: FOV 0.7 rad") != NULL, "%s", words);
    free(words);
    free(again);
    free(text);
    neatm_genome_destroy(back);
    neatm_genome_destroy(g);
}
END_TEST

/* Found by the fault attack: a sensor whose type has no 'type' line had no FOV or range, and
 * the message said neither where nor why. */
START_TEST(a_sensor_of_a_type_without_its_type_line_is_refused_at_its_line)
{
    neatm_genome *g = light_genome();
    char *text = text_of(g, 0);
    neatm_status err = {0};
    char *line = strstr(text, "type name=light");
    ck_assert_ptr_nonnull(line);
    char *end = strchr(line, '\n') + 1;
    memmove(line, end, strlen(end) + 1);
    char *types = strstr(text, " types=");
    ck_assert_ptr_nonnull(types);
    types[7]--; /* one type line fewer */
    FILE *f = fmemopen(text, strlen(text), "r");
    ck_assert_ptr_null(neatm_genome_read(f, &err));
    fclose(f);
    ck_assert_msg(strstr(status_text(&err),
                         "sensor of type 'light', which has no 'type name=light' line") &&
                      strstr(status_text(&err), "line "),
                  "%s", status_text(&err));
    free(text);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(a_format_1_file_cannot_name_a_light_sensor)
{
    const char *text = "neatm-genome 1\nfitness 0\nscore 0\nsolved 0\nnodes 4\n0 bias\n1 input\n"
                       "2 input\n3 output\nconns 0\nsensors 1 0.5 0.5 0.5 0.5\n"
                       "0 light 0 0 2\nend\n";
    neatm_status err = {0};
    FILE *f = fmemopen((void *)text, strlen(text), "r");
    ck_assert_ptr_null(neatm_genome_read(f, &err));
    fclose(f);
    ck_assert_msg(strstr(status_text(&err),
                         "line 12: sensor type 'light' in a format 1 genome") != NULL, "%s",
                  status_text(&err));
}
END_TEST

START_TEST(a_spec_that_adds_light_sensors_gets_them)
{
    neatm_spec spec = neatm_gathering_spec();
    neatm_gathering_params *p = neatm_gathering_edit(&spec);
    p->neatm.add_ir = 0.0;
    p->neatm.add_type[light()] = 1.0;
    neatm_neat_def def = neatm_experiment_def(&spec, NEATM_METHOD_NEATM);
    ck_assert(morph_type_in_use(&def.morph, light()));
    neatm_population *pop = neatm_population_create(&def, 3);
    neatm_genome *g = neatm_genome_create();
    neatm_genome_copy(g, neatm_population_genome(pop, 0));
    /* Generation 0 drew the light type's FOV and range, after the paper's two. */
    ck_assert(g->body.fov[light()] > 0.0 && g->body.range[light()] > 0.0);
    neatm_innovations t = {0};
    t.next_node = 1000;
    t.next_ext_gene = 1000;
    neatm_rng rng = neatm_rng_seeded(1);
    int before = g->body.n_sensors;
    ck_assert_int_eq(morph_add_sensor(&def, &t, &rng, g), 1);
    ck_assert_int_eq(g->body.n_sensors, before + 1);
    ck_assert_int_eq(g->body.sensors[before].type, light());
    neatm_genome_destroy(g);
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(a_neatm_run_with_light_sensors_has_their_columns_after_the_paper_s)
{
    neatm_spec spec = tiny_gathering_spec(6, 1, 100);
    spec.n_methods = 1;
    spec.generations = 2;
    neatm_gathering_edit(&spec)->neatm.start_sensors[light()] = 1;
    char *dir = make_temp_dir();
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    char *csv_path = neatm_path_join(dir, "neatm/run-00/generations.csv");
    char *csv = read_text(csv_path);
    ck_assert_msg(strstr(csv, ",best_ir_sensors,best_ultrasonic_sensors,mean_ir_sensors,"
                              "mean_ultrasonic_sensors,best_ir_fov,best_ir_range,"
                              "best_ultrasonic_fov,best_ultrasonic_range,best_light_sensors,"
                              "mean_light_sensors,best_light_fov,best_light_range,") != NULL,
                  "%s", csv);
    char *genome_path = neatm_path_join(dir, "neatm/run-00/champion.genome");
    neatm_status err = {0};
    neatm_genome *champion = neatm_genome_load(genome_path, &err);
    ck_assert_msg(champion != NULL, "%s", status_text(&err));
    ck_assert(champion->body.fov[light()] > 0.0);
    neatm_genome_destroy(champion);
    free(genome_path);
    free(csv);
    free(csv_path);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(an_exported_controller_says_what_its_light_sensor_reads)
{
    neatm_genome *g = light_genome();
    char *text = NULL;
    neatm_status err = {0};
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    ck_assert_int_eq(neatm_export_c(g, 4.9, "test", f, &err), 0);
    fclose(f);
    ck_assert_msg(strstr(text, "0 with nothing in range.\n * light: 1 - d / range, d to the "
                               "nearest point of the gathering zone") != NULL, "%s", text);
    ck_assert_ptr_nonnull(strstr(text, "{\"light\", -1, 0.25, 0.69999999999999996, "));
    free(text);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(a_light_sensor_costs_its_own_fov_and_range)
{
    neatm_sim_def def = neatm_default_sim_def();
    def.energy_per_sensor = 1.0;
    def.energy_per_range = 10.0;
    def.energy_per_fov = 100.0;
    neatm_morphology m = {0};
    m.n_sensors = 1;
    m.sensors[0].type = (neatm_sensor_type)light();
    m.fov[NEATM_SENSOR_IR] = 3.0; /* not the light sensor's: never billed for it */
    m.range[NEATM_SENSOR_IR] = 1.0;
    m.fov[light()] = 0.25;
    m.range[light()] = 0.5;
    ck_assert_double_eq(neatm_body_cost(&def, &m), 1.0 + 5.0 + 25.0);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("light");
    TCase *tc = tcase_create("light");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, the_light_sensor_reads_the_zone_s_nearest_point_in_its_cone);
    tcase_add_test(tc, past_the_zone_s_nearest_point_it_reads_where_a_cone_edge_enters);
    tcase_add_test(tc, a_genome_with_a_light_sensor_is_written_in_format_2_and_reads_back);
    tcase_add_test(tc, a_sensor_of_a_type_without_its_type_line_is_refused_at_its_line);
    tcase_add_test(tc, a_format_1_file_cannot_name_a_light_sensor);
    tcase_add_test(tc, a_light_sensor_costs_its_own_fov_and_range);
    tcase_add_test(tc, an_exported_controller_says_what_its_light_sensor_reads);
    tcase_add_test(tc, a_spec_that_adds_light_sensors_gets_them);
    tcase_add_test(tc, a_neatm_run_with_light_sensors_has_their_columns_after_the_paper_s);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
