/* One status type for the whole library (include/neatm/status.h): a refusal says its code,
 * its message and where it applies, the same way from every function. */
#include "helpers.h"

#include <stdlib.h>
#include <string.h>

static char *write_in(const char *dir, const char *leaf, const char *text)
{
    char *path = malloc(strlen(dir) + strlen(leaf) + 2);
    sprintf(path, "%s/%s", dir, leaf);
    write_text(path, text);
    return path;
}

START_TEST(a_bad_genome_file_is_invalid_at_its_file_and_line)
{
    char *dir = make_temp_dir();
    /* Cut after line 2: line 3 (the 'score' line) is missing. */
    char *path = write_in(dir, "broken.genome", "neatm-genome 1\nfitness 0x0p+0\n");
    neatm_status status = {0};
    ck_assert_ptr_null(neatm_genome_load(path, &status));
    ck_assert_int_eq(status.code, NEATM_STATUS_INVALID);
    ck_assert_str_eq(status.file, path);
    ck_assert_int_eq(status.line, 3);
    ck_assert_int_eq(status.column, 0);
    ck_assert_str_eq(status.message, "unexpected end of file (truncated genome?)");
    char want[1024];
    snprintf(want, sizeof want, "%s:3: unexpected end of file (truncated genome?)", path);
    ck_assert_str_eq(status_text(&status), want);
    /* A team's file says it the same way. */
    neatm_genome *team[4];
    neatm_status team_status = {0};
    ck_assert_int_eq(neatm_team_load(path, team, 4, &team_status), -1);
    ck_assert_str_eq(status_text(&team_status), want);
    free(path);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(a_stream_without_a_name_says_the_line_alone)
{
    const char *text = "neatm-genome 1\nfitness x\n";
    FILE *f = fmemopen((void *)text, strlen(text), "r");
    neatm_status status = {0};
    ck_assert_ptr_null(neatm_genome_read(f, &status));
    fclose(f);
    ck_assert_int_eq(status.code, NEATM_STATUS_INVALID);
    ck_assert_str_eq(status.file, "");
    ck_assert_int_eq(status.line, 2);
    ck_assert_str_eq(status_text(&status), "line 2: bad number after 'fitness'");
}
END_TEST

START_TEST(a_missing_file_is_an_io_error_naming_it)
{
    char *dir = make_temp_dir();
    char path[4096];
    snprintf(path, sizeof path, "%s/none.genome", dir);
    neatm_status status = {0};
    ck_assert_ptr_null(neatm_genome_load(path, &status));
    ck_assert_int_eq(status.code, NEATM_STATUS_IO);
    ck_assert_str_eq(status.file, path);
    ck_assert_int_eq(status.line, 0);
    ck_assert_str_eq(status.message, "cannot open: No such file or directory");
    /* A spec that is not there: its one record is an I/O one too. */
    snprintf(path, sizeof path, "%s/none.spec", dir);
    neatm_spec spec;
    neatm_diag diag = {0};
    ck_assert_int_eq(neatm_spec_load(path, NULL, 0, &spec, &diag), -1);
    ck_assert_int_eq(diag.count, 1);
    ck_assert_int_eq(diag.records[0].code, NEATM_STATUS_IO);
    ck_assert_str_eq(diag.records[0].file, path);
    neatm_diag_free(&diag);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(a_summary_that_cannot_be_written_is_an_io_error)
{
    neatm_spec spec = neatm_default_spec();
    neatm_status status = {0};
    ck_assert_int_eq(neatm_experiment_summarize(&spec, "/nonexistent/dir", 1, NULL, &status), -1);
    ck_assert_int_eq(status.code, NEATM_STATUS_IO);
    ck_assert_str_eq(status.message,
                     "cannot write /nonexistent/dir/summary.json: No such file or directory");
}
END_TEST

START_TEST(a_genome_that_cannot_be_saved_is_an_io_error_naming_its_file)
{
    neatm_genome *g = neatm_genome_create();
    neatm_genome_add_node(g, 0, NEATM_NODE_BIAS);
    neatm_genome_add_node(g, 1, NEATM_NODE_OUTPUT);
    neatm_status status = {0};
    ck_assert_int_eq(neatm_genome_save(g, "/nonexistent/dir/champion.genome", &status), -1);
    ck_assert_int_eq(status.code, NEATM_STATUS_IO);
    ck_assert_str_eq(status.file, "/nonexistent/dir/champion.genome");
    ck_assert_str_eq(status.message, "cannot write the genome: No such file or directory");
    ck_assert_int_eq(neatm_genome_save(NULL, "x.genome", &status), -1);
    ck_assert_int_eq(status.code, NEATM_STATUS_INVALID);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(a_replay_of_a_genome_without_a_body_says_why)
{
    neatm_spec spec = neatm_gathering_spec();
    neatm_genome *g = neatm_genome_create();
    neatm_genome_add_node(g, 0, NEATM_NODE_BIAS);
    neatm_genome_add_node(g, 1, NEATM_NODE_OUTPUT);
    neatm_replay_result r;
    neatm_status status = {0};
    ck_assert_int_eq(neatm_replay(&spec, g, 1, 0, &r, NULL, &status), -1);
    ck_assert_int_eq(status.code, NEATM_STATUS_INVALID);
    ck_assert_str_eq(status.message, "it has no body: not a gathering genome");
    neatm_status page = {0}, picture = {0};
    ck_assert_int_eq(neatm_replay_html(&spec, g, 1, 0, NULL, stdout, &page), -1);
    ck_assert_str_eq(page.message, status.message);
    ck_assert_int_eq(neatm_replay_svg(&spec, g, 1, 0, NULL, stdout, &picture), -1);
    ck_assert_str_eq(picture.message, status.message);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(spec_errors_carry_their_line_and_column)
{
    char *dir = make_temp_dir();
    char *path = write_in(dir, "bad.spec", "task: xor\nruns: 2\n  generatons: 5\nseed: -1\n");
    neatm_spec spec;
    neatm_diag diag = {0};
    ck_assert_int_eq(neatm_spec_load(path, NULL, 0, &spec, &diag), -1);
    ck_assert_int_ge(diag.count, 1);
    for (int i = 0; i < diag.count; i++) {
        const neatm_status *r = &diag.records[i];
        ck_assert_int_eq(r->code, NEATM_STATUS_INVALID);
        ck_assert_str_eq(r->file, path);
        ck_assert_int_gt(r->line, 0);
        ck_assert_int_gt(r->column, 0);
        /* Shown compiler-style, as `neatm spec` prints it. */
        char want[2048];
        snprintf(want, sizeof want, "%s:%d:%d: %s", path, r->line, r->column, r->message);
        ck_assert_str_eq(status_text(r), want);
    }
    neatm_diag_free(&diag);
    /* An override's error points into it: its column is where the value starts. */
    const char *overrides[] = {"runs=zero"};
    ck_assert_int_eq(neatm_spec_load(path, overrides, 1, &spec, &diag), -1);
    int found = 0;
    for (int i = 0; i < diag.count; i++)
        if (strstr(diag.records[i].message, "runs expects an integer, got 'zero'")) {
            found = 1;
            ck_assert_int_eq(diag.records[i].line, 1);
            ck_assert_int_eq(diag.records[i].column, 6);
        }
    ck_assert_msg(found, "no record for the override");
    neatm_diag_free(&diag);
    free(path);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(a_null_status_is_accepted_everywhere)
{
    char *dir = make_temp_dir();
    char *path = write_in(dir, "broken.genome", "neatm-genome 1\n");
    ck_assert_ptr_null(neatm_genome_load(path, NULL));
    neatm_genome *team[2];
    ck_assert_int_eq(neatm_team_load(path, team, 2, NULL), -1);
    ck_assert_ptr_null(neatm_genome_load("/nonexistent/none.genome", NULL));
    neatm_sim_def d = neatm_default_sim_def();
    d.robot_diameter = -1.0;
    ck_assert_int_eq(neatm_sim_def_check(&d, NULL), -1);
    ck_assert_int_eq(neatm_status_set(NULL, NEATM_STATUS_INVALID, "%s", "nowhere"), -1);
    neatm_status_locate(NULL, "f", 1, 2);
    char buf[8] = "x";
    ck_assert_str_eq(neatm_status_format(NULL, buf, sizeof buf), "");
    free(path);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(success_leaves_the_status_as_it_was)
{
    neatm_status status = {0};
    neatm_status_set(&status, NEATM_STATUS_BUSY, "earlier");
    neatm_sim_def d = neatm_default_sim_def();
    ck_assert_int_eq(neatm_sim_def_check(&d, &status), 0);
    ck_assert_int_eq(status.code, NEATM_STATUS_BUSY);
    ck_assert_str_eq(status.message, "earlier");
}
END_TEST

START_TEST(the_codes_have_names_and_the_place_formats_as_far_as_known)
{
    ck_assert_str_eq(neatm_status_code_name(NEATM_STATUS_OK), "ok");
    ck_assert_str_eq(neatm_status_code_name(NEATM_STATUS_IO), "io");
    ck_assert_str_eq(neatm_status_code_name(NEATM_STATUS_INVALID), "invalid");
    ck_assert_str_eq(neatm_status_code_name(NEATM_STATUS_BUSY), "busy");
    ck_assert_str_eq(neatm_status_code_name(NEATM_STATUS_UNSUPPORTED), "unsupported");
    ck_assert_str_eq(neatm_status_code_name(NEATM_STATUS_OUT_OF_MEMORY), "out-of-memory");
    ck_assert_str_eq(neatm_status_code_name(NEATM_STATUS_INTERNAL), "internal");
    ck_assert_str_eq(neatm_status_code_name(NEATM_STATUS_INTERRUPTED), "interrupted");
    ck_assert_str_eq(neatm_status_code_name(7), "unknown");
    ck_assert_str_eq(neatm_status_code_name(-1), "unknown");
    neatm_status s = {0};
    ck_assert_int_eq(neatm_status_set(&s, NEATM_STATUS_INVALID, "bad %d", 7), -1);
    ck_assert_str_eq(status_text(&s), "bad 7");
    neatm_status_locate(&s, "a.spec", 0, 0);
    ck_assert_str_eq(status_text(&s), "a.spec: bad 7");
    neatm_status_locate(&s, "a.spec", 3, 0);
    ck_assert_str_eq(status_text(&s), "a.spec:3: bad 7");
    neatm_status_locate(&s, "a.spec", 3, 9);
    ck_assert_str_eq(status_text(&s), "a.spec:3:9: bad 7");
    neatm_status_locate(&s, NULL, 4, 0);
    ck_assert_str_eq(status_text(&s), "line 4: bad 7");
    /* Setting again forgets the old place. */
    neatm_status_set(&s, NEATM_STATUS_IO, "again");
    ck_assert_str_eq(status_text(&s), "again");
    char small[6];
    ck_assert_str_eq(neatm_status_format(&s, small, sizeof small), "again");
    char tiny[4];
    ck_assert_str_eq(neatm_status_format(&s, tiny, sizeof tiny), "aga");
}
END_TEST

int main(void)
{
    Suite *s = suite_create("status");
    TCase *tc = tcase_create("status");
    tcase_add_test(tc, a_bad_genome_file_is_invalid_at_its_file_and_line);
    tcase_add_test(tc, a_stream_without_a_name_says_the_line_alone);
    tcase_add_test(tc, a_missing_file_is_an_io_error_naming_it);
    tcase_add_test(tc, a_genome_that_cannot_be_saved_is_an_io_error_naming_its_file);
    tcase_add_test(tc, a_replay_of_a_genome_without_a_body_says_why);
    tcase_add_test(tc, a_summary_that_cannot_be_written_is_an_io_error);
    tcase_add_test(tc, spec_errors_carry_their_line_and_column);
    tcase_add_test(tc, a_null_status_is_accepted_everywhere);
    tcase_add_test(tc, success_leaves_the_status_as_it_was);
    tcase_add_test(tc, the_codes_have_names_and_the_place_formats_as_far_as_known);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
