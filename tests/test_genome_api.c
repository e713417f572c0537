/* The genome as a caller outside the library sees it: built and read through the public
 * header alone (this file includes nothing of lib/ and links the shared library), so every
 * accessor a caller needs is there and says what the genome holds. */
#include <neatm/neatm.h>

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* Bias 0, ground 1, an IR sensor on 2 and an ultrasonic one on 3, outputs 4 and 5, hidden 6;
 * links 2 -> 6 -> 4 and 3 -> 5 (disabled), and the bias to 4, frozen. */
static neatm_genome *built_genome(void)
{
    neatm_genome *g = neatm_genome_create();
    neatm_genome_add_node(g, 0, NEATM_NODE_BIAS);
    neatm_genome_add_node(g, 1, NEATM_NODE_INPUT);
    neatm_genome_add_node(g, 2, NEATM_NODE_INPUT);
    neatm_genome_add_node(g, 3, NEATM_NODE_INPUT);
    neatm_genome_add_node(g, 4, NEATM_NODE_OUTPUT);
    neatm_genome_add_node(g, 5, NEATM_NODE_OUTPUT);
    neatm_genome_add_node(g, 6, NEATM_NODE_HIDDEN);
    neatm_genome_add_conn(g, 7, 3, 5, -0.75, 0, 0);
    neatm_genome_add_conn(g, 3, 6, 4, 0.25, 1, 0);
    neatm_genome_add_conn(g, 2, 2, 6, 1.5, 1, 0);
    neatm_genome_add_conn(g, 0, 0, 4, -1.0, 1, 1);
    neatm_morphology body = {0};
    body.n_sensors = 2;
    body.sensors[0] = (neatm_sensor){NEATM_SENSOR_IR, 0.5, -0.25};
    body.sensors[1] = (neatm_sensor){NEATM_SENSOR_ULTRASONIC, -2.0, 1.0};
    body.fov[NEATM_SENSOR_IR] = 0.2;
    body.range[NEATM_SENSOR_IR] = 0.05;
    body.fov[NEATM_SENSOR_ULTRASONIC] = 1.22;
    body.range[NEATM_SENSOR_ULTRASONIC] = 0.1;
    const neatm_sensor_gene genes[2] = {{4, 2}, {9, 3}};
    ck_assert_int_eq(neatm_genome_set_body(g, &body, genes), 0);
    return g;
}

/* g holds built_genome's genes, whatever way it came (built, copied, read from a file). */
static void assert_built_genome(const neatm_genome *g)
{
    static const int ids[] = {0, 1, 2, 3, 4, 5, 6};
    static const neatm_node_kind kinds[] = {NEATM_NODE_BIAS,   NEATM_NODE_INPUT,
                                            NEATM_NODE_INPUT,  NEATM_NODE_INPUT,
                                            NEATM_NODE_OUTPUT, NEATM_NODE_OUTPUT,
                                            NEATM_NODE_HIDDEN};
    ck_assert_int_eq(neatm_genome_node_count(g), 7);
    for (int i = 0; i < 7; i++) {
        neatm_node_gene n = neatm_genome_node(g, i);
        ck_assert_int_eq(n.id, ids[i]);
        ck_assert_int_eq(n.kind, kinds[i]);
    }
    /* By innovation number, whatever order they were added in. */
    static const neatm_conn_gene conns[] = {{0, 0, 4, -1.0, 1, 1},
                                            {2, 2, 6, 1.5, 1, 0},
                                            {3, 6, 4, 0.25, 1, 0},
                                            {7, 3, 5, -0.75, 0, 0}};
    ck_assert_int_eq(neatm_genome_conn_count(g), 4);
    for (int i = 0; i < 4; i++) {
        neatm_conn_gene c = neatm_genome_conn(g, i);
        ck_assert_int_eq(c.innov, conns[i].innov);
        ck_assert_int_eq(c.src, conns[i].src);
        ck_assert_int_eq(c.dst, conns[i].dst);
        ck_assert(c.weight == conns[i].weight);
        ck_assert_int_eq(c.enabled, conns[i].enabled);
        ck_assert_int_eq(c.frozen, conns[i].frozen);
    }
    neatm_morphology m = neatm_genome_morphology(g);
    ck_assert_int_eq(m.n_sensors, 2);
    ck_assert_int_eq(m.sensors[0].type, NEATM_SENSOR_IR);
    ck_assert(m.sensors[0].bearing == 0.5 && m.sensors[0].orientation == -0.25);
    ck_assert_int_eq(m.sensors[1].type, NEATM_SENSOR_ULTRASONIC);
    ck_assert(m.sensors[1].bearing == -2.0 && m.sensors[1].orientation == 1.0);
    ck_assert(m.fov[NEATM_SENSOR_IR] == 0.2 && m.range[NEATM_SENSOR_IR] == 0.05);
    ck_assert(m.fov[NEATM_SENSOR_ULTRASONIC] == 1.22 && m.range[NEATM_SENSOR_ULTRASONIC] == 0.1);
    ck_assert_int_eq(neatm_genome_sensor_gene(g, 0).id, 4);
    ck_assert_int_eq(neatm_genome_sensor_gene(g, 0).node, 2);
    ck_assert_int_eq(neatm_genome_sensor_gene(g, 1).id, 9);
    ck_assert_int_eq(neatm_genome_sensor_gene(g, 1).node, 3);
}

START_TEST(test_a_genome_built_through_the_api_reads_back_through_its_accessors)
{
    neatm_genome *g = built_genome();
    neatm_status err = {0};
    ck_assert_msg(neatm_genome_check(g, 3, 2, &err) == 0, "%s", err.message);
    assert_built_genome(g);
    neatm_genome *copy = neatm_genome_create();
    neatm_genome_copy(copy, g);
    assert_built_genome(copy);
    neatm_genome_destroy(copy);
    neatm_genome_destroy(g);
}
END_TEST

/* g written to a file and read back. */
static neatm_genome *through_its_file(const neatm_genome *g)
{
    FILE *f = tmpfile();
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq(neatm_genome_write(g, f), 0);
    rewind(f);
    neatm_status err = {0};
    neatm_genome *back = neatm_genome_read(f, &err);
    fclose(f);
    ck_assert_msg(back != NULL, "%s", err.message);
    return back;
}

START_TEST(test_a_genome_read_from_its_file_has_the_same_genes_by_the_accessors)
{
    neatm_genome *g = built_genome();
    neatm_genome *back = through_its_file(g);
    assert_built_genome(back);
    neatm_genome_destroy(back);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(test_an_index_outside_gives_a_gene_of_minus_ones)
{
    neatm_genome *g = built_genome();
    ck_assert_int_eq(neatm_genome_node(g, 7).id, -1);
    ck_assert_int_eq(neatm_genome_node(g, -1).id, -1);
    neatm_conn_gene c = neatm_genome_conn(g, 4);
    ck_assert(c.innov == -1 && c.src == -1 && c.dst == -1 && c.weight == 0.0);
    ck_assert_int_eq(neatm_genome_sensor_gene(g, 2).id, -1);
    ck_assert_int_eq(neatm_genome_sensor_gene(g, 2).node, -1);
    ck_assert(neatm_genome_value(g, NEATM_TASK_VALUES) == 0.0);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(test_a_body_beyond_the_sensor_genes_is_refused_and_changes_nothing)
{
    neatm_genome *g = built_genome();
    neatm_morphology big = {0};
    big.n_sensors = NEATM_MAX_SENSOR_GENES + 1;
    neatm_sensor_gene genes[NEATM_MAX_SENSOR_GENES + 1] = {{0, 0}};
    ck_assert_int_eq(neatm_genome_set_body(g, &big, genes), -1);
    neatm_morphology one = {0};
    one.n_sensors = 1;
    ck_assert_int_eq(neatm_genome_set_body(g, &one, NULL), -1); /* a sensor needs its gene */
    assert_built_genome(g);
    neatm_genome_destroy(g);
}
END_TEST

/* A sensor's type indexes the library's tables (names, FOV, range): a body with a type the
 * library does not have is refused, or writing or describing the genome read past them. */
START_TEST(test_a_body_with_an_unknown_sensor_type_is_refused_and_changes_nothing)
{
    neatm_genome *g = built_genome();
    neatm_morphology body = neatm_genome_morphology(g);
    const neatm_sensor_gene genes[2] = {neatm_genome_sensor_gene(g, 0),
                                        neatm_genome_sensor_gene(g, 1)};
    const int unknown[] = {neatm_sensor_type_count(), NEATM_MAX_SENSOR_TYPES, -1};
    for (int k = 0; k < 3; k++) {
        body.sensors[1].type = (neatm_sensor_type)unknown[k];
        ck_assert_int_eq(neatm_genome_set_body(g, &body, genes), -1);
        assert_built_genome(g);
    }
    ck_assert_int_eq(neatm_genome_set_body(g, NULL, NULL), -1);
    assert_built_genome(g);
    FILE *f = tmpfile();
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq(neatm_genome_write(g, f), 0);
    fclose(f);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(test_the_network_of_a_genome_says_its_inputs_and_outputs)
{
    neatm_genome *g = built_genome();
    neatm_network *net = neatm_network_compile(g, 4.9);
    ck_assert_ptr_nonnull(net);
    ck_assert_int_eq(neatm_network_inputs(net), 3); /* the ground sensor and two cones */
    ck_assert_int_eq(neatm_network_outputs(net), 2);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

/* Fitness 10 + the genome's index, score its half, solved for even indices, and the index
 * and the trial as the task's values (a mean over the two trials). */
static neatm_eval by_index(void *ctx, neatm_network *net, const neatm_genome *g,
                           neatm_trial *trial)
{
    (void)ctx, (void)net, (void)g;
    trial->values[0] = trial->genome_index;
    trial->values[1] = trial->trial;
    neatm_eval e = {10.0 + trial->genome_index, 0.5 * (10.0 + trial->genome_index),
                    trial->genome_index % 2 == 0};
    return e;
}

START_TEST(test_what_evaluation_found_reads_through_the_accessors)
{
    neatm_neat_def def = neatm_default_neat_def();
    def.n_inputs = 2;
    def.n_outputs = 1;
    def.population = 6;
    def.trials = 2;
    def.threads = 1;
    neatm_population *pop = neatm_population_create(&def, 5);
    ck_assert_ptr_nonnull(pop);
    neatm_population_evaluate(pop, by_index, NULL);
    for (int i = 0; i < 6; i++) {
        const neatm_genome *g = neatm_population_genome(pop, i);
        ck_assert(neatm_genome_fitness(g) == 10.0 + i);
        ck_assert(neatm_genome_score(g) == 0.5 * (10.0 + i));
        ck_assert_int_eq(neatm_genome_solved(g), i % 2 == 0);
        ck_assert(neatm_genome_value(g, 0) == i);
        ck_assert(neatm_genome_value(g, 1) == 0.5); /* trials 0 and 1 */
    }
    neatm_population_destroy(pop);
}
END_TEST

START_TEST(test_a_genome_marked_solved_says_so_in_its_file)
{
    neatm_genome *g = built_genome();
    ck_assert_int_eq(neatm_genome_solved(g), 0);
    neatm_genome_set_solved(g, 1);
    ck_assert_int_eq(neatm_genome_solved(g), 1);
    neatm_genome *back = through_its_file(g);
    ck_assert_int_eq(neatm_genome_solved(back), 1);
    neatm_genome_set_solved(back, 0);
    ck_assert_int_eq(neatm_genome_solved(back), 0);
    neatm_genome_destroy(back);
    neatm_genome_destroy(g);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("genome_api");
    TCase *tc = tcase_create("public");
    tcase_add_test(tc, test_a_genome_built_through_the_api_reads_back_through_its_accessors);
    tcase_add_test(tc, test_a_genome_read_from_its_file_has_the_same_genes_by_the_accessors);
    tcase_add_test(tc, test_an_index_outside_gives_a_gene_of_minus_ones);
    tcase_add_test(tc, test_a_body_beyond_the_sensor_genes_is_refused_and_changes_nothing);
    tcase_add_test(tc, test_a_body_with_an_unknown_sensor_type_is_refused_and_changes_nothing);
    tcase_add_test(tc, test_the_network_of_a_genome_says_its_inputs_and_outputs);
    tcase_add_test(tc, test_what_evaluation_found_reads_through_the_accessors);
    tcase_add_test(tc, test_a_genome_marked_solved_says_so_in_its_file);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
