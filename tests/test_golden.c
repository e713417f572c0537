/* Golden results: a short gathering run of both methods and an XOR run, pinned to checked-in
 * hashes of every generations.csv (timing columns aside) and champion.genome, at 1, 2 and 4
 * threads (the way Box2D pins a world hash). A speed-up must leave them unchanged; an intended
 * change of the model updates tests/golden/expected.txt in its own commit, saying why:
 *   NEATM_GOLDEN_WRITE=tests/golden/expected.txt build/tests/test_golden . */
#include "helpers.h"
#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *source_root = ".";

/* "CASE FILE HASH" lines for one run of a golden spec, appended to lines. */
static void run_case(const char *name, int threads, const char *const *files, int n_files,
                     char *lines, size_t size)
{
    char spec_path[4096];
    snprintf(spec_path, sizeof spec_path, "%s/tests/golden/%s.spec", source_root, name);
    neatm_spec spec;
    neatm_diag diag = {0};
    int loaded = neatm_spec_load(spec_path, NULL, 0, &spec, &diag);
    if (loaded)
        neatm_diag_print(&diag, stderr);
    neatm_diag_free(&diag);
    ck_assert_int_eq(loaded, 0);
    spec.threads = threads;

    char *dir = make_temp_dir();
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    for (int i = 0; i < n_files; i++) {
        char *path = neatm_path_join(dir, files[i]);
        char *text = read_text(path);
        ck_assert_msg(text != NULL, "%s: missing %s", name, files[i]);
        if (strstr(files[i], ".csv")) {
            char *kept = without_timing_columns(text);
            free(text);
            text = kept;
        }
        size_t used = strlen(lines);
        snprintf(lines + used, size - used, "%s %s %016llx\n", name, files[i],
                 (unsigned long long)neatm_fnv1a(NEATM_FNV_OFFSET, text, strlen(text)));
        free(text);
        free(path);
    }
    remove_tree(dir);
    free(dir);
}

static void golden_lines(int threads, char *lines, size_t size)
{
    static const char *const gathering[] = {
        "neatm/run-00/generations.csv", "neatm/run-00/champion.genome",
        "neatm/run-01/generations.csv", "neatm/run-01/champion.genome",
        "neat/run-00/generations.csv",  "neat/run-00/champion.genome",
        "neat/run-01/generations.csv",  "neat/run-01/champion.genome"};
    static const char *const xor[] = {
        "neat/run-00/generations.csv", "neat/run-00/champion.genome",
        "neat/run-01/generations.csv", "neat/run-01/champion.genome"};
    lines[0] = '\0';
    run_case("gathering", threads, gathering, 8, lines, size);
    run_case("xor", threads, xor, 4, lines, size);
}

static char *expected_lines(void)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/tests/golden/expected.txt", source_root);
    char *text = read_text(path);
    ck_assert_msg(text != NULL, "cannot read %s", path);
    return text;
}

static void check_threads(int threads)
{
    char lines[4096];
    golden_lines(threads, lines, sizeof lines);
    char *want = expected_lines();
    ck_assert_msg(strcmp(lines, want) == 0,
                  "golden results differ at %d threads:\n--- got\n%s--- want\n%s", threads,
                  lines, want);
    free(want);
}

/* NEATM_GOLDEN_WRITE=FILE: write the lines there instead of checking them. */
START_TEST(write_golden)
{
    char lines[4096];
    golden_lines(1, lines, sizeof lines);
    write_text(getenv("NEATM_GOLDEN_WRITE"), lines);
}
END_TEST

START_TEST(golden_at_one_thread) { check_threads(1); }
END_TEST

START_TEST(golden_at_two_threads) { check_threads(2); }
END_TEST

START_TEST(golden_at_four_threads) { check_threads(4); }
END_TEST

/* threads 0: every core, as many as each generation has work for. */
START_TEST(golden_at_every_core) { check_threads(0); }
END_TEST

int main(int argc, char **argv)
{
    if (argc > 1)
        source_root = argv[1];
    Suite *s = suite_create("golden");
    TCase *tc = tcase_create("golden");
    tcase_set_timeout(tc, 300);
    if (getenv("NEATM_GOLDEN_WRITE")) {
        tcase_add_test(tc, write_golden);
    } else {
        tcase_add_test(tc, golden_at_one_thread);
        tcase_add_test(tc, golden_at_two_threads);
        tcase_add_test(tc, golden_at_four_threads);
        tcase_add_test(tc, golden_at_every_core);
    }
    suite_add_tcase(s, tc);
    return run_suite(s);
}
