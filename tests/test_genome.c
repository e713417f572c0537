#include "genome_internal.h"
#include "helpers.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

START_TEST(a_link_to_a_missing_node_is_refused)
{
    neatm_genome *g = bare_genome(1, 1);
    ck_assert_int_eq(neatm_genome_add_conn(g, 0, 1, 99, 1.0, 1, 0), -1);
    ck_assert_int_eq(neatm_genome_add_conn(g, 1, 99, 2, 1.0, 1, 0), -1);
    ck_assert_int_eq(g->n_conns, 0);
    ck_assert_int_eq(neatm_genome_add_conn(g, 2, 1, 2, 1.0, 1, 0), 0);
    neatm_genome_destroy(g);
}
END_TEST

static neatm_genome *sample_genome(void)
{
    neatm_genome *g = bare_genome(2, 1);
    neatm_genome_add_node(g, 7, NEATM_NODE_HIDDEN);
    neatm_genome_add_conn(g, 0, 0, 3, -1.0, 1, 1);
    neatm_genome_add_conn(g, 1, 1, 3, 0.1, 0, 0);
    neatm_genome_add_conn(g, 4, 1, 7, 1.0, 1, 0);
    neatm_genome_add_conn(g, 5, 7, 3, 1.0 / 3.0, 1, 0);
    neatm_genome_add_conn(g, 9, 2, 7, -2.718281828459045, 1, 0);
    g->fitness = 0.1 + 0.2;
    g->score = 42.5;
    g->solved = 1;
    return g;
}

static void assert_same_genome(const neatm_genome *a, const neatm_genome *b)
{
    ck_assert_int_eq(a->n_nodes, b->n_nodes);
    ck_assert_int_eq(a->n_conns, b->n_conns);
    for (int i = 0; i < a->n_nodes; i++) {
        ck_assert_int_eq(a->node_id[i], b->node_id[i]);
        ck_assert_int_eq(a->node_kind[i], b->node_kind[i]);
    }
    for (int i = 0; i < a->n_conns; i++) {
        ck_assert_int_eq(a->innov[i], b->innov[i]);
        ck_assert_int_eq(a->src[i], b->src[i]);
        ck_assert_int_eq(a->dst[i], b->dst[i]);
        ck_assert(memcmp(&a->weight[i], &b->weight[i], sizeof(double)) == 0);
        ck_assert_int_eq(a->enabled[i], b->enabled[i]);
        ck_assert_int_eq(a->frozen[i], b->frozen[i]);
    }
    ck_assert(memcmp(&a->fitness, &b->fitness, sizeof(double)) == 0);
    ck_assert(memcmp(&a->score, &b->score, sizeof(double)) == 0);
    ck_assert_int_eq(a->solved, b->solved);
}

START_TEST(genes_stay_sorted)
{
    neatm_genome *g = bare_genome(1, 1);
    neatm_genome_add_node(g, 10, NEATM_NODE_HIDDEN);
    neatm_genome_add_node(g, 5, NEATM_NODE_HIDDEN);
    ck_assert_int_eq(neatm_genome_add_node(g, 5, NEATM_NODE_HIDDEN), -1);
    for (int i = 1; i < g->n_nodes; i++)
        ck_assert_int_lt(g->node_id[i - 1], g->node_id[i]);
    neatm_genome_add_conn(g, 8, 1, 2, 0, 1, 0);
    neatm_genome_add_conn(g, 3, 0, 2, 0, 1, 0);
    neatm_genome_add_conn(g, 5, 1, 5, 0, 1, 0);
    ck_assert_int_eq(g->innov[0], 3);
    ck_assert_int_eq(g->innov[1], 5);
    ck_assert_int_eq(g->innov[2], 8);
    neatm_genome_remove_conn(g, 1);
    ck_assert_int_eq(g->n_conns, 2);
    ck_assert_int_eq(g->innov[1], 8);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(text_round_trip_is_exact)
{
    neatm_genome *g = sample_genome();
    char *dir = make_temp_dir();
    char path[512], text1[4096], text2[4096];
    neatm_status err = {0};
    snprintf(path, sizeof path, "%s/g.genome", dir);
    ck_assert_int_eq(neatm_genome_save(g, path, NULL), 0);
    neatm_genome *back = neatm_genome_load(path, &err);
    ck_assert_msg(back != NULL, "%s", status_text(&err));
    assert_same_genome(g, back);
    /* And writing the copy gives the same bytes. */
    FILE *f1 = fmemopen(text1, sizeof text1, "w"), *f2 = fmemopen(text2, sizeof text2, "w");
    neatm_genome_write(g, f1);
    neatm_genome_write(back, f2);
    fclose(f1);
    fclose(f2);
    ck_assert_str_eq(text1, text2);
    neatm_genome_destroy(g);
    neatm_genome_destroy(back);
    remove_tree(dir);
    free(dir);
}
END_TEST

static const char *read_error(const char *text)
{
    static neatm_status err;
    FILE *f = fmemopen((void *)text, strlen(text), "r");
    neatm_genome *g = neatm_genome_read(f, &err);
    fclose(f);
    ck_assert_ptr_null(g);
    return status_text(&err);
}

START_TEST(truncated_and_broken_files_are_refused_with_the_line)
{
    neatm_genome *g = sample_genome();
    char text[4096];
    FILE *f = fmemopen(text, sizeof text, "w");
    neatm_genome_write(g, f);
    fclose(f);
    /* Every strict prefix that ends at a line break is incomplete. */
    size_t n = strlen(text);
    for (size_t cut = 0; cut < n; cut++) {
        if (cut && text[cut - 1] != '\n')
            continue;
        char *prefix = strndup(text, cut);
        const char *why = read_error(prefix);
        ck_assert_msg(strstr(why, "line") != NULL, "no line in '%s'", why);
        free(prefix);
    }
    ck_assert_ptr_nonnull(strstr(read_error("neatm-genome 3\n"), "line 1"));
    ck_assert_ptr_nonnull(strstr(read_error("neatm-genome 3\n"), "newer than this build"));
    /* Found by the fault attack: these are no newer format, and a CR must not be echoed. */
    ck_assert_ptr_nonnull(strstr(read_error("neatm-genome 1\r\nfitness 0\r\n"),
                                 "line 1: CRLF line ends"));
    ck_assert_ptr_null(strchr(read_error("neatm-genome 2\r\n"), '\r'));
    ck_assert_ptr_nonnull(strstr(read_error("neatm-genome 2 \n"), "not a neatm genome"));
    ck_assert_ptr_nonnull(strstr(read_error("neatm-genome -1\n"), "not a neatm genome"));
    ck_assert_ptr_nonnull(strstr(read_error("neatm-genome 0\n"), "not a neatm genome"));
    ck_assert_ptr_nonnull(strstr(read_error("neatm-genome 17\n"), "newer than this build"));
    ck_assert_ptr_nonnull(strstr(read_error("neatm-genome 2\n"), "line 2"));
    ck_assert_ptr_nonnull(strstr(read_error("neatm-genome 1\nfitness x\n"), "line 2"));
    ck_assert_ptr_nonnull(strstr(
        read_error("neatm-genome 1\nfitness 0\nscore 0\nsolved 0\nnodes 99999999999\n"),
        "line 5"));
    ck_assert_ptr_nonnull(strstr(read_error("neatm-genome 1\nfitness 0\nscore 0\nsolved 0\n"
                                            "nodes 2\n0 bias\n1 output\nconns 1\n"
                                            "0 0 5 0x1p+0 1 0\nend\n"),
                                 "does not exist"));
    neatm_genome_destroy(g);
}
END_TEST

/* Bias 0, ground 1, sensor input 2, outputs 3 and 4, hidden 5: valid, with a body. */
static neatm_genome *body_genome(void)
{
    neatm_genome *g = bare_genome(2, 2);
    neatm_genome_add_node(g, 5, NEATM_NODE_HIDDEN);
    neatm_genome_add_conn(g, 0, 0, 3, -1.0, 1, 1);
    neatm_genome_add_conn(g, 1, 2, 5, 0.5, 1, 0);
    neatm_genome_add_conn(g, 2, 5, 4, 0.25, 0, 0);
    g->body.n_sensors = 1;
    g->body.sensors[0] = (neatm_sensor){NEATM_SENSOR_ULTRASONIC, M_PI, -M_PI / 2};
    g->sensor_genes[0] = (neatm_sensor_gene){0, 2};
    g->body.fov[0] = g->body.fov[1] = M_PI;
    g->body.range[0] = g->body.range[1] = 1.0;
    return g;
}

/* One broken invariant per case, and a word of what the check must say about it. */
static const char *break_invariant(neatm_genome *g, int how)
{
    switch (how) {
    case 0: neatm_genome_add_node(g, 9, NEATM_NODE_INPUT); return "needs 2 inputs";
    case 1: neatm_genome_add_node(g, 9, NEATM_NODE_BIAS); return "second bias";
    case 2: g->node_kind[0] = NEATM_NODE_HIDDEN; return "first node must be the bias";
    case 3: g->node_id[2] = 1; return "increasing and unique";
    case 4: g->node_kind[4] = 7; return "unknown kind";
    case 5: g->node_kind[3] = g->node_kind[4] = NEATM_NODE_HIDDEN; return "no output";
    case 6: g->dst[1] = 77; return "does not exist";
    case 7: g->innov[1] = 0; return "innovation numbers";
    case 8: neatm_genome_add_conn(g, 9, 2, 5, 1.0, 0, 0); return "two connection genes";
    case 9: neatm_genome_add_conn(g, 9, 5, 2, 1.0, 1, 0); return "into the bias or an input";
    case 10: neatm_genome_add_conn(g, 9, 3, 4, 1.0, 1, 0); return "out of an output";
    case 11: g->weight[2] = NAN; return "not finite";
    case 12: g->enabled[2] = 2; return "flags";
    case 13:
        neatm_genome_add_node(g, 6, NEATM_NODE_HIDDEN);
        neatm_genome_add_conn(g, 9, 5, 6, 1.0, 1, 0);
        neatm_genome_add_conn(g, 10, 6, 5, 1.0, 0, 0); /* disabled, still a loop */
        return "cycle";
    case 14: g->body.sensors[0].type = neatm_sensor_type_count(); return "unknown type";
    case 15: g->body.sensors[0].bearing = NAN; return "bearing";
    case 16: g->body.sensors[0].orientation = 2.0; return "orientation";
    case 17: g->sensor_genes[0].node = 1; return "other than the ground";
    case 18: g->sensor_genes[0].node = 5; return "must drive an input";
    case 19: g->body.fov[1] = 3.5; return "FOV";
    case 20: g->body.range[0] = INFINITY; return "range";
    case 21: g->body.n_sensors = NEATM_MAX_SENSOR_GENES + 1; return "at most";
    default: return NULL;
    }
}

START_TEST(the_check_names_each_broken_invariant)
{
    neatm_status err = {0};
    neatm_genome *g = body_genome();
    ck_assert_msg(neatm_genome_check(g, 0, 0, &err) == 0, "%s", status_text(&err));
    ck_assert_int_eq(neatm_genome_check(g, 2, 2, &err), 0);
    ck_assert_int_eq(neatm_genome_check(g, 0, 3, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "2 outputs where the task has 3"));
    ck_assert_int_eq(neatm_genome_check(g, 3, 0, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "2 inputs where the task has 3"));
    neatm_genome_destroy(g);
    for (int how = 0;; how++) {
        g = body_genome();
        const char *says = break_invariant(g, how);
        if (!says) {
            neatm_genome_destroy(g);
            break;
        }
        err = (neatm_status){0};
        ck_assert_msg(neatm_genome_check(g, 0, 0, &err) == -1, "case %d passed", how);
        ck_assert_msg(strstr(status_text(&err), says) != NULL, "case %d: '%s' does not say '%s'",
                      how, status_text(&err),
                      says);
        neatm_genome_destroy(g);
    }
}
END_TEST

/* The genome text of g, checksum and all, as neatm_genome_write makes it. */
static char *written(const neatm_genome *g)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    neatm_genome_write(g, f);
    fclose(f);
    return text;
}

START_TEST(a_well_formed_checksummed_but_invalid_genome_is_refused)
{
    /* More inputs than sensors + 1: the network would read past the simulator's inputs. */
    neatm_genome *g = body_genome();
    for (int id = 10; id < 50; id++)
        neatm_genome_add_node(g, id, NEATM_NODE_INPUT);
    char *text = written(g);
    const char *why = read_error(text);
    ck_assert_msg(strstr(why, "not a valid genome") && strstr(why, "needs 2 inputs"), "%s", why);
    free(text);
    neatm_genome_destroy(g);
    /* A valid one still reads. */
    g = body_genome();
    text = written(g);
    FILE *f = fmemopen(text, strlen(text), "r");
    neatm_status status = {0};
    neatm_genome *back = neatm_genome_read(f, &status);
    fclose(f);
    ck_assert_msg(back != NULL, "%s", status_text(&status));
    neatm_genome_destroy(back);
    free(text);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(a_corrupted_genome_fails_its_checksum)
{
    neatm_genome *g = sample_genome();
    char text[4096];
    FILE *f = fmemopen(text, sizeof text, "w");
    neatm_genome_write(g, f);
    fclose(f);
    /* Change one digit of a weight: still a well-formed genome, but not the one written. */
    char *w = strstr(text, "0x1.5555");
    ck_assert_ptr_nonnull(w);
    w[4] = '6';
    ck_assert_ptr_nonnull(strstr(read_error(text), "checksum mismatch"));
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(cycles_pass_only_the_recurrent_check)
{
    /* input 1 -> hidden 3 -> output 2, then a loop on 3 and a link back out of the output. */
    neatm_status err = {0};
    neatm_genome *g = bare_genome(1, 1);
    neatm_genome_add_node(g, 3, NEATM_NODE_HIDDEN);
    neatm_genome_add_conn(g, 0, 1, 3, 1.0, 1, 0);
    neatm_genome_add_conn(g, 1, 3, 2, 1.0, 1, 0);
    ck_assert_int_eq(neatm_genome_check(g, 1, 1, &err), 0);
    ck_assert_int_eq(neatm_genome_check_recurrent(g, 1, 1, &err), 0);
    neatm_genome_add_conn(g, 2, 3, 3, 0.5, 1, 0);
    ck_assert_int_eq(neatm_genome_check(g, 1, 1, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "cycle"));
    ck_assert_msg(neatm_genome_check_recurrent(g, 1, 1, &err) == 0, "%s", status_text(&err));
    neatm_genome_add_conn(g, 3, 2, 3, -1.0, 0, 0); /* disabled still counts, as in mutation */
    ck_assert_int_eq(neatm_genome_check_recurrent(g, 1, 1, &err), 0);
    neatm_genome_remove_conn(g, 2);
    ck_assert_int_eq(neatm_genome_check(g, 1, 1, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "out of an output"));
    /* The rest is checked as before: here, the inputs the task has. */
    ck_assert_int_eq(neatm_genome_check_recurrent(g, 2, 1, &err), -1);
    /* A file may hold it: it reads back (whoever runs it checks it fits). */
    char *text = written(g);
    FILE *f = fmemopen(text, strlen(text), "r");
    neatm_genome *back = neatm_genome_read(f, &err);
    fclose(f);
    ck_assert_msg(back != NULL, "%s", status_text(&err));
    ck_assert_int_eq(back->n_conns, 3);
    neatm_genome_destroy(back);
    free(text);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(a_genome_that_breaks_the_rules_is_refused_with_the_line)
{
#define HEAD "neatm-genome 1\nfitness 0\nscore 0\nsolved 0\n"
#define NODES "nodes 4\n0 bias\n1 input\n2 output\n3 hidden\n"
    ck_assert_ptr_nonnull(strstr(read_error(HEAD "nodes 2\n1 input\n0 bias\n"),
                                 "line 7: node ids must be increasing"));
    ck_assert_ptr_nonnull(strstr(read_error(HEAD NODES "conns 1\n0 3 1 0x1p+0 1 0\n"),
                                 "line 11: connection goes into the bias or an input"));
    ck_assert_ptr_nonnull(strstr(read_error(HEAD NODES "conns 0\n"
                                            "sensors 1 0x1p-1 0x1p-1 0x1p-1 0x1p-1\n"
                                            "0 ir 0x0p+0 0x0p+0 2\n"),
                                 "line 12: a sensor must drive an input node"));
#undef HEAD
#undef NODES
}
END_TEST


/* Sensor types are one table: the genome file, the simulator's checks and its messages all
 * read their names and limits from it. */
START_TEST(sensor_types_come_from_one_table)
{
    for (int t = 0; t < neatm_sensor_type_count(); t++) {
        const neatm_sensor_type_info *info = neatm_sensor_types(t);
        ck_assert_ptr_nonnull(info);
        ck_assert_int_eq(neatm_sensor_type_named(info->name), t);
        /* The simulator holds each type's FOV and range to the table's limits. */
        neatm_morphology m = neatm_khepera_morphology();
        for (int s = 0; s < m.n_sensors; s++)
            m.sensors[s].type = (neatm_sensor_type)t;
        m.fov[t] = info->fov_max;
        m.range[t] = info->range_max;
        ck_assert_int_eq(neatm_morphology_check(&m, NULL), 0);
        m.fov[t] = nextafter(info->fov_max, INFINITY);
        ck_assert_int_ne(neatm_morphology_check(&m, NULL), 0);
    }
    ck_assert_ptr_null(neatm_sensor_types(neatm_sensor_type_count()));
    ck_assert_ptr_null(neatm_sensor_types(-1));
    ck_assert_int_eq(neatm_sensor_type_named("sonar"), -1);
    for (int t = 0; t < NEATM_BLOCK_TYPES; t++)
        ck_assert_ptr_nonnull(neatm_block_types(t)->name);
    ck_assert_ptr_null(neatm_block_types(NEATM_BLOCK_TYPES));
    /* A genome names its sensors' types, and one of an unknown type is refused naming the
     * known ones. */
    neatm_genome *g = body_genome();
    char text[4096];
    FILE *f = fmemopen(text, sizeof text, "w");
    neatm_genome_write(g, f);
    fclose(f);
    char *line = strstr(text, " ultrasonic ");
    ck_assert_ptr_nonnull(line);
    char *bad = malloc(strlen(text) + 8);
    sprintf(bad, "%.*s sonar%s", (int)(line - text), text, line + strlen(" ultrasonic"));
    const char *why = read_error(bad);
    ck_assert_msg(strstr(why, "unknown sensor type 'sonar' (known: ir, ultrasonic") != NULL,
                  "%s", why);
    free(bad);
    neatm_genome_destroy(g);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("genome");
    TCase *tc = tcase_create("genome");
    tcase_add_test(tc, genes_stay_sorted);
    tcase_add_test(tc, a_link_to_a_missing_node_is_refused);
    tcase_add_test(tc, text_round_trip_is_exact);
    tcase_add_test(tc, sensor_types_come_from_one_table);
    tcase_add_test(tc, truncated_and_broken_files_are_refused_with_the_line);
    tcase_add_test(tc, a_corrupted_genome_fails_its_checksum);
    tcase_add_test(tc, the_check_names_each_broken_invariant);
    tcase_add_test(tc, a_well_formed_checksummed_but_invalid_genome_is_refused);
    tcase_add_test(tc, a_genome_that_breaks_the_rules_is_refused_with_the_line);
    tcase_add_test(tc, cycles_pass_only_the_recurrent_check);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
