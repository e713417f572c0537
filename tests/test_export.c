/* neatm_export_c: a genome's controller as one C99 file. The file compiles alone with
 * -std=c99 -Wall -Wextra -Werror -pedantic, and on the sensor readings recorded in a real
 * lifetime it gives the outputs the library gave, bit for bit. */
#include "helpers.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RECORDED 400

/* The readings robots got in a lifetime and what the library's network answered. */
typedef struct recording {
    neatm_network *net;
    int n, width;
    double readings[RECORDED][NEATM_MAX_SENSORS + 1];
    double outputs[RECORDED][2];
} recording;

static void record(void *ctx, int robot, const double *sensors, int n, double *out)
{
    recording *r = ctx;
    neatm_gathering_controller(r->net, robot, sensors, n, out);
    if (r->n < RECORDED) {
        memcpy(r->readings[r->n], sensors, (size_t)n * sizeof *sensors);
        r->outputs[r->n][0] = out[0];
        r->outputs[r->n][1] = out[1];
        r->width = n;
        r->n++;
    }
}

static const char driver[] =
    "#include <stdio.h>\n"
    "void neatm_controller(const double *readings, double *outputs);\n"
    "int main(void)\n"
    "{\n"
    "    double in[32], out[2];\n"
    "    int n;\n"
    "    while (scanf(\"%d\", &n) == 1) {\n"
    "        for (int i = 0; i < n; i++)\n"
    "            if (scanf(\"%lf\", &in[i]) != 1)\n"
    "                return 1;\n"
    "        neatm_controller(in, out);\n"
    "        printf(\"%a %a\\n\", out[0], out[1]);\n"
    "    }\n"
    "    return 0;\n"
    "}\n";

static void check_genome(const char *relative)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", SOURCE_ROOT, relative);
    neatm_status err = {0};
    neatm_genome *g = neatm_genome_load(path, &err);
    ck_assert_msg(g != NULL, "%s: %s", path, status_text(&err));
    char *dir = make_temp_dir();
    char c_file[4200], main_file[4200], exe[4200], in_file[4200], out_file[4200], cmd[20000];
    snprintf(c_file, sizeof c_file, "%s/controller.c", dir);
    snprintf(main_file, sizeof main_file, "%s/main.c", dir);
    snprintf(exe, sizeof exe, "%s/controller", dir);
    snprintf(in_file, sizeof in_file, "%s/readings.txt", dir);
    snprintf(out_file, sizeof out_file, "%s/outputs.txt", dir);
    FILE *out = fopen(c_file, "w");
    ck_assert_ptr_nonnull(out);
    ck_assert_int_eq(neatm_export_c(g, 4.9, relative, out, &err), 0);
    fclose(out);
    write_text(main_file, driver);
    snprintf(cmd, sizeof cmd, "cc -std=c99 -Wall -Wextra -Werror -pedantic %s %s -lm -o %s",
             c_file, main_file, exe);
    ck_assert_msg(system(cmd) == 0, "does not compile: %s", cmd);

    /* A real lifetime of the genome's team, the readings as its robots got them. */
    recording *r = calloc(1, sizeof *r);
    r->net = neatm_network_compile(g, 4.9);
    neatm_sim_def def = neatm_default_sim_def();
    def.max_step = 0.013; /* robots that move: readings that change */
    neatm_morphology body = neatm_genome_morphology(g);
    neatm_world *w = neatm_world_create(&def, &body, 17, &err);
    ck_assert_msg(w != NULL, "%s", status_text(&err));
    while (r->n < RECORDED && !neatm_world_done(w))
        neatm_world_step(w, record, r);
    FILE *in = fopen(in_file, "w");
    ck_assert_ptr_nonnull(in);
    for (int k = 0; k < r->n; k++) {
        fprintf(in, "%d", r->width);
        for (int i = 0; i < r->width; i++)
            fprintf(in, " %a", r->readings[k][i]);
        fprintf(in, "\n");
    }
    fclose(in);
    snprintf(cmd, sizeof cmd, "%s <%s >%s", exe, in_file, out_file);
    ck_assert_int_eq(system(cmd), 0);
    FILE *got = fopen(out_file, "r");
    ck_assert_ptr_nonnull(got);
    int differ = 0, distinct = 0;
    for (int k = 0; k < r->n; k++) {
        double a, b;
        ck_assert_int_eq(fscanf(got, "%la %la", &a, &b), 2);
        differ += a != r->outputs[k][0] || b != r->outputs[k][1];
        distinct += k > 0 && (r->outputs[k][0] != r->outputs[k - 1][0]);
    }
    fclose(got);
    ck_assert_int_eq(r->n, RECORDED);
    ck_assert_msg(distinct > 10, "%s: the recorded outputs hardly change (%d)", relative, distinct);
    ck_assert_msg(differ == 0, "%s: %d of %d outputs differ from the library's", relative, differ,
                  r->n);
    neatm_world_destroy(w);
    neatm_network_destroy(r->net);
    free(r);
    remove_tree(dir);
    free(dir);
    neatm_genome_destroy(g);
}

START_TEST(exported_controllers_give_the_librarys_outputs)
{
    /* Champions of both methods, with and without hidden nodes. */
    static const char *const genomes[] = {
        "docs/results/runs/env1/neatm/run-00/champion.genome",
        "docs/results/runs/env1/neat/run-00/champion.genome",
        "docs/results/runs/env2/neatm/run-00/champion.genome",
        "docs/results/runs/env2/neat/run-00/champion.genome",
        "docs/results/runs/env3/neatm/run-01/champion.genome",
        "docs/results/runs/env3/neat/run-01/champion.genome",
    };
    for (size_t k = 0; k < sizeof genomes / sizeof genomes[0]; k++)
        check_genome(genomes[k]);
}
END_TEST

START_TEST(a_genome_without_a_body_is_refused)
{
    neatm_genome *g = bare_genome(2, 1); /* XOR's shape */
    neatm_status err = {0};
    FILE *out = tmpfile();
    ck_assert_int_eq(neatm_export_c(g, 4.9, NULL, out, &err), -1);
    ck_assert_msg(strstr(status_text(&err), "no body") != NULL, "%s", status_text(&err));
    ck_assert_int_eq(neatm_export_c(NULL, 4.9, NULL, out, &err), -1);
    fclose(out);
    neatm_genome_destroy(g);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("export");
    TCase *tc = tcase_create("export");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, exported_controllers_give_the_librarys_outputs);
    tcase_add_test(tc, a_genome_without_a_body_is_refused);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
