/* Heterogeneous teams (team.roles, docs/model.md 11): robot i plays role i % K with that
 * role's network and body; the roles are evolved by cooperative coevolution, one population
 * each, the same for any thread count, resumable, and the champion is a team. */
#include "genome_internal.h"
#include "helpers.h"
#include "task_gathering.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* A genome whose body is n IR sensors (spread round the robot) and whose outputs come from
 * the bias alone: weights left and right (0: no link, the output stays 0.5). */
static neatm_genome *body_genome(int n, double left, double right)
{
    neatm_genome *g = bare_genome(n + 1, 2);
    g->body.n_sensors = n;
    for (int s = 0; s < n; s++) {
        g->body.sensors[s].type = NEATM_SENSOR_IR;
        g->body.sensors[s].bearing = -1.0 + s;
        g->body.sensors[s].orientation = 0.0;
    }
    g->body.fov[NEATM_SENSOR_IR] = 0.5;
    g->body.range[NEATM_SENSOR_IR] = 0.1;
    if (left != 0.0)
        neatm_genome_add_conn(g, 0, 0, n + 2, left, 1, 0);
    if (right != 0.0)
        neatm_genome_add_conn(g, 1, 0, n + 3, right, 1, 0);
    return g;
}

static neatm_sim_def four_robots(int steps)
{
    neatm_sim_def d = neatm_default_sim_def();
    d.robots = 4;
    d.steps = steps;
    d.blocks[0] = 1;
    d.blocks[1] = d.blocks[2] = 0;
    return d;
}

/* Role 0 (robots 0 and 2): one IR sensor, both wheels forward at one speed. Role 1 (robots 1
 * and 3): two IR sensors, the wheels opposite, turning on the spot. Each robot reads its own
 * role's network: a network of the other role's input count is refused (the robot would not
 * move), and the other role's network would drive it the other way. */
START_TEST(each_role_drives_its_robots_with_its_own_network_and_body)
{
    enum { STEPS = 10 };
    neatm_sim_def d = four_robots(STEPS);
    neatm_genome *team[2] = {body_genome(1, 1.0, 1.0), body_genome(2, 1.0, -1.0)};
    neatm_network *nets[2] = {neatm_network_compile(team[0], 4.9),
                              neatm_network_compile(team[1], 4.9)};
    const uint64_t seed = 11;
    neatm_morphology bodies[2] = {neatm_genome_morphology(team[0]), neatm_genome_morphology(team[1])};
    neatm_status err = {0};
    neatm_world *start = neatm_world_create_team(&d, bodies, 2, seed, &err);
    ck_assert_ptr_nonnull(start);
    neatm_world *end = NULL;
    gathering_team_lifetime(&d, (const neatm_genome *const *)team, nets, 2, (gathering_seeds){seed, seed},
                            &end, NULL);
    ck_assert_ptr_nonnull(end);
    ck_assert_int_eq(neatm_world_steps(end), STEPS);
    /* What role 0's network makes of its inputs: one speed for both wheels. */
    double in[2] = {0.0, 0.0}, out[2];
    ck_assert_int_eq(neatm_network_activate(nets[0], in, 2, out, 2), 0);
    double forward = d.max_step * (2.0 * out[0] - 1.0);
    ck_assert(forward > 0.0);
    for (int i = 0; i < 4; i++) {
        ck_assert_int_eq(neatm_world_robot_morphology(end, i)->n_sensors, i % 2 ? 2 : 1);
        neatm_robot_state a = neatm_world_robot(start, i), b = neatm_world_robot(end, i);
        double moved = hypot(b.x - a.x, b.y - a.y);
        if (i % 2 == 0) {
            /* Straight ahead, STEPS steps of `forward`, the heading kept. */
            ck_assert_double_eq_tol(moved, STEPS * forward, 1e-12);
            ck_assert_double_eq_tol(b.heading, a.heading, 1e-12);
        } else {
            /* On the spot, turned. */
            ck_assert_double_eq_tol(moved, 0.0, 1e-12);
            ck_assert(fabs(remainder(b.heading - a.heading, 2 * M_PI)) > 0.01);
        }
    }
    neatm_world_destroy(start);
    neatm_world_destroy(end);
    for (int k = 0; k < 2; k++) {
        neatm_network_destroy(nets[k]);
        neatm_genome_destroy(team[k]);
    }
}
END_TEST

static neatm_spec roles_spec(int roles, int threads)
{
    neatm_spec spec = tiny_gathering_spec(8, 2, 600);
    neatm_gathering_params *p = neatm_gathering_edit(&spec);
    p->roles = roles;
    p->sim.robots = 6;
    spec.n_methods = 1; /* NEAT-M: each role evolves its body too */
    spec.runs = 1;
    spec.generations = 4;
    spec.threads = threads;
    spec.seed = 3;
    return spec;
}

static int run_into(const neatm_spec *spec, const char *dir, volatile sig_atomic_t *stop,
                    neatm_progress_fn progress, void *ctx, int resume)
{
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    opt.stop = stop;
    opt.progress = progress;
    opt.progress_ctx = ctx;
    opt.resume = resume;
    return neatm_experiment_run(spec, &opt);
}

static char *file_in(const char *dir, const char *leaf)
{
    char *p = malloc(strlen(dir) + strlen(leaf) + 2);
    sprintf(p, "%s/%s", dir, leaf);
    return p;
}

/* champion.genome and generations.csv (without its timing) of neatm/run-00. */
static void assert_same_results(const char *a, const char *b)
{
    const char *leaves[] = {"neatm/run-00/champion.genome", "neatm/run-00/generations.csv"};
    for (int k = 0; k < 2; k++) {
        char *pa = file_in(a, leaves[k]), *pb = file_in(b, leaves[k]);
        char *ta = read_text(pa), *tb = read_text(pb);
        ck_assert_msg(ta && tb, "missing %s", leaves[k]);
        char *ca = k ? without_timing_columns(ta) : strdup(ta);
        char *cb = k ? without_timing_columns(tb) : strdup(tb);
        ck_assert_str_eq(ca, cb);
        free(pa);
        free(pb);
        free(ta);
        free(tb);
        free(ca);
        free(cb);
    }
}

/* The champion is a team of one genome per role; replayed with the layouts of the generation
 * it was found in, it scores the fitness each of its genomes carries; the rows have each
 * role's best fitness and sensors, the best team's being the row's best. */
START_TEST(the_champion_is_a_team_that_replays_to_its_fitness)
{
    char *root = make_temp_dir();
    neatm_spec spec = roles_spec(3, 2);
    ck_assert_int_eq(run_into(&spec, root, NULL, NULL, NULL, 0), NEATM_STATUS_OK);
    char *path = file_in(root, "neatm/run-00/champion.genome");
    neatm_genome *team[NEATM_MAX_BODIES];
    neatm_status err = {0};
    ck_assert_int_eq(neatm_team_load(path, team, NEATM_MAX_BODIES, &err), 3);
    char *record = file_in(root, "neatm/run-00/run.txt");
    uint64_t seed;
    int generation;
    ck_assert_int_eq(neatm_run_origin(record, &seed, &generation, &err), 0);
    neatm_replay_result r;
    ck_assert_int_eq(neatm_replay_team(&spec, (const neatm_genome *const *)team, 3, seed,
                                       generation, &r, NULL, &err),
                     0);
    for (int k = 0; k < 3; k++)
        ck_assert(team[k]->fitness == r.fitness);
    ck_assert(r.fitness > 0.0);
    /* A team of another size is refused, saying why. */
    ck_assert_int_eq(neatm_replay_team(&spec, (const neatm_genome *const *)team, 2, seed,
                                       generation, &r, NULL, &err),
                     -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "team.roles is 3"));
    /* The team's picture is the replay's first lifetime, drawn under the source's name;
     * a team of another size gets none. */
    char *drawn = NULL, *titled = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&drawn, &len);
    ck_assert_int_eq(neatm_replay_team(&spec, (const neatm_genome *const *)team, 3, seed,
                                       generation, &r, f, &err),
                     0);
    fclose(f);
    f = open_memstream(&titled, &len);
    ck_assert_int_eq(neatm_replay_team_svg(&spec, (const neatm_genome *const *)team, 3, seed,
                                           generation, "the team", f, NULL),
                     0);
    neatm_status why = {0};
    ck_assert_int_eq(neatm_replay_team_svg(&spec, (const neatm_genome *const *)team, 2, seed,
                                           generation, "the team", f, &why),
                     -1);
    ck_assert_int_eq(why.code, NEATM_STATUS_INVALID);
    ck_assert_str_eq(why.message, "a team of 2 genomes, but the spec's team.roles is 3");
    fclose(f);
    ck_assert_ptr_nonnull(strstr(titled, ">the team, generation "));
    ck_assert_ptr_nonnull(strstr(titled, ">robot r has body r mod 3<"));
    ck_assert_str_eq(strstr(drawn, "<text class=\"state\""), strstr(titled, "<text class=\"state\""));
    free(drawn);
    free(titled);
    for (int k = 0; k < 3; k++)
        neatm_genome_destroy(team[k]);
    char *csv_path = file_in(root, "neatm/run-00/generations.csv");
    char *csv = read_text(csv_path);
    ck_assert_ptr_nonnull(strstr(csv, ",role0_best_fitness,role0_best_sensors,role1_best_fitness,"
                                      "role1_best_sensors,role2_best_fitness,role2_best_sensors,"));
    /* Every row: 3 x 8 genomes evaluated a generation. */
    ck_assert_ptr_nonnull(strstr(csv, ",96,"));
    free(csv);
    free(csv_path);
    /* summary.json describes every role of the champion team. */
    char *summary_path = file_in(root, "summary.json");
    char *summary = read_text(summary_path);
    ck_assert_ptr_nonnull(strstr(summary, "\"team\": [{\"hidden_nodes\""));
    int described = 0; /* the champion (role 0), then the team's 3 roles */
    for (const char *c = summary; (c = strstr(c, "\"hidden_nodes\"")); c++)
        described++;
    ck_assert_int_eq(described, 4);
    free(summary);
    free(summary_path);
    free(path);
    free(record);
    remove_tree(root);
    free(root);
}
END_TEST

START_TEST(same_results_for_any_thread_count)
{
    char *root = make_temp_dir();
    const int threads[] = {1, 2, 4};
    char *dirs[3];
    for (int t = 0; t < 3; t++) {
        char leaf[16];
        snprintf(leaf, sizeof leaf, "t%d", threads[t]);
        dirs[t] = file_in(root, leaf);
        neatm_spec spec = roles_spec(2, threads[t]);
        ck_assert_int_eq(run_into(&spec, dirs[t], NULL, NULL, NULL, 0), NEATM_STATUS_OK);
    }
    assert_same_results(dirs[0], dirs[1]);
    assert_same_results(dirs[0], dirs[2]);
    for (int t = 0; t < 3; t++)
        free(dirs[t]);
    remove_tree(root);
    free(root);
}
END_TEST

typedef struct stop_after {
    volatile sig_atomic_t flag;
    int generation;
} stop_after;

static void stop_at_generation(void *ctx, const neatm_progress *p)
{
    stop_after *s = ctx;
    if (p->generation == s->generation)
        s->flag = 1;
}

/* Stopped after generation 1 (the roles' populations, collaborators and champion team in
 * the checkpoint) and resumed, a run ends as one that never stopped. */
START_TEST(a_resumed_team_run_equals_an_uninterrupted_one)
{
    char *root = make_temp_dir();
    char *whole = file_in(root, "whole"), *split = file_in(root, "split");
    neatm_spec spec = roles_spec(2, 2);
    ck_assert_int_eq(run_into(&spec, whole, NULL, NULL, NULL, 0), NEATM_STATUS_OK);
    stop_after s = {0, 1};
    ck_assert_int_eq(run_into(&spec, split, &s.flag, stop_at_generation, &s, 0),
                     NEATM_STATUS_INTERRUPTED);
    char *checkpoint = file_in(split, "neatm/run-00/checkpoint");
    ck_assert_int_eq(access(checkpoint, F_OK), 0);
    ck_assert_int_eq(run_into(&spec, split, NULL, NULL, NULL, 1), NEATM_STATUS_OK);
    assert_same_results(whole, split);
    free(checkpoint);
    free(whole);
    free(split);
    remove_tree(root);
    free(root);
}
END_TEST

/* A role's population is its own: with two roles, role 0's is the homogeneous run's (the
 * run's seed), role 1's another; the rows of a one-role run have no role columns. */
START_TEST(one_role_is_the_homogeneous_team)
{
    char *root = make_temp_dir();
    char *one = file_in(root, "one"), *two = file_in(root, "two");
    neatm_spec spec = roles_spec(1, 2);
    ck_assert_int_eq(run_into(&spec, one, NULL, NULL, NULL, 0), NEATM_STATUS_OK);
    char *csv_path = file_in(one, "neatm/run-00/generations.csv");
    char *csv = read_text(csv_path);
    ck_assert_ptr_null(strstr(csv, "role0"));
    free(csv);
    free(csv_path);
    spec = roles_spec(2, 2);
    ck_assert_int_eq(run_into(&spec, two, NULL, NULL, NULL, 0), NEATM_STATUS_OK);
    char *path = file_in(two, "neatm/run-00/champion.genome");
    neatm_genome *team[NEATM_MAX_BODIES];
    neatm_status err = {0};
    ck_assert_int_eq(neatm_team_load(path, team, NEATM_MAX_BODIES, &err), 2);
    ck_assert_int_eq(neatm_team_load(path, team + 2, 1, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "more than 1 genomes"));
    for (int k = 0; k < 2; k++)
        neatm_genome_destroy(team[k]);
    free(path);
    free(one);
    free(two);
    remove_tree(root);
    free(root);
}
END_TEST

/* team.roles is 1 to sim.robots, and at most NEATM_MAX_BODIES: errors name the key. */
START_TEST(team_roles_limits)
{
    char *root = make_temp_dir();
    char *path = file_in(root, "s.spec");
    const char *bad[][2] = {
        {"task: gathering\nteam:\n  roles: 0\n", "team.roles"},
        {"task: gathering\nteam:\n  roles: 65\n", "team.roles"},
        {"task: gathering\nsim:\n  robots: 4\nteam:\n  roles: 5\n",
         "team.roles (5) must be 1 to sim.robots (4)"},
    };
    for (int k = 0; k < 3; k++) {
        write_text(path, bad[k][0]);
        neatm_spec spec;
        neatm_diag diag = {0};
        ck_assert_int_ne(neatm_spec_load(path, NULL, 0, &spec, &diag), 0);
        ck_assert_int_ge(diag.count, 1);
        ck_assert_msg(strstr(status_text(&diag.records[0]), bad[k][1]), "%s",
                      status_text(&diag.records[0]));
        neatm_diag_free(&diag);
    }
    const char *good[] = {"task: gathering\nsim:\n  robots: 4\nteam:\n  roles: 4\n",
                          "task: gathering\nsim:\n  robots: 64\nteam:\n  roles: 64\n"};
    for (int k = 0; k < 2; k++) {
        write_text(path, good[k]);
        neatm_spec spec;
        neatm_diag diag = {0};
        ck_assert_int_eq(neatm_spec_load(path, NULL, 0, &spec, &diag), 0);
        ck_assert_int_eq(neatm_gathering_of(&spec)->roles, k ? 64 : 4);
        neatm_diag_free(&diag);
    }
    free(path);
    remove_tree(root);
    free(root);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("roles");
    TCase *tc = tcase_create("roles");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, each_role_drives_its_robots_with_its_own_network_and_body);
    tcase_add_test(tc, the_champion_is_a_team_that_replays_to_its_fitness);
    tcase_add_test(tc, same_results_for_any_thread_count);
    tcase_add_test(tc, a_resumed_team_run_equals_an_uninterrupted_one);
    tcase_add_test(tc, one_role_is_the_homogeneous_team);
    tcase_add_test(tc, team_roles_limits);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
