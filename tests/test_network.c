#include "genome_internal.h"
#include "helpers.h"

#include <math.h>
#include <unistd.h>

static double sigmoid(double x)
{
    return 1.0 / (1.0 + exp(-4.9 * x));
}

START_TEST(output_matches_a_hand_computed_network)
{
    /* inputs 1, 2; output 3; hidden 4 and 5, with 5 fed by 4 (two layers). */
    neatm_genome *g = bare_genome(2, 1);
    neatm_genome_add_node(g, 4, NEATM_NODE_HIDDEN);
    neatm_genome_add_node(g, 5, NEATM_NODE_HIDDEN);
    neatm_genome_add_conn(g, 0, 0, 3, -0.5, 1, 0);
    neatm_genome_add_conn(g, 1, 1, 3, 0.7, 1, 0);
    neatm_genome_add_conn(g, 2, 2, 3, 9.0, 0, 0); /* disabled: must not count */
    neatm_genome_add_conn(g, 3, 1, 4, 1.5, 1, 0);
    neatm_genome_add_conn(g, 4, 2, 4, -0.8, 1, 0);
    neatm_genome_add_conn(g, 5, 4, 5, 2.0, 1, 0);
    neatm_genome_add_conn(g, 6, 5, 3, -1.2, 1, 0);
    neatm_genome_add_conn(g, 7, 0, 5, 0.3, 1, 0);
    neatm_network *net = neatm_network_compile(g, 4.9);
    ck_assert_int_eq(net->n_inputs, 2);
    ck_assert_int_eq(net->n_outputs, 1);
    double in[2] = {0.25, 0.9}, out;
    ck_assert_int_eq(neatm_network_activate(net, in, 2, &out, 1), 0);
    double h4 = sigmoid(1.5 * 0.25 - 0.8 * 0.9);
    double h5 = sigmoid(2.0 * h4 + 0.3);
    double want = sigmoid(-0.5 + 0.7 * 0.25 - 1.2 * h5);
    ck_assert_double_eq_tol(out, want, 1e-15);
    ck_assert_double_eq_tol(out, 7.51595469713217553e-4, 1e-15); /* the same, by hand */
    /* Activation keeps no state: other inputs in between change nothing. */
    double other[2] = {5.0, -5.0};
    ck_assert_int_eq(neatm_network_activate(net, other, 2, &out, 1), 0);
    ck_assert_double_gt(fabs(out - want), 0.1);
    ck_assert_int_eq(neatm_network_activate(net, in, 2, &out, 1), 0);
    ck_assert_double_eq_tol(out, 7.51595469713217553e-4, 1e-15);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(outputs_come_in_node_id_order)
{
    neatm_genome *g = bare_genome(1, 2);
    neatm_genome_add_conn(g, 0, 1, 3, 1.0, 1, 0);  /* to the second output */
    neatm_genome_add_conn(g, 1, 1, 2, -1.0, 1, 0); /* to the first */
    neatm_network *net = neatm_network_compile(g, 4.9);
    double in = 1.0, out[2];
    ck_assert_int_eq(neatm_network_activate(net, &in, 1, out, 2), 0);
    /* 1 / (1 + e^(-+4.9)), by hand. */
    ck_assert_double_eq_tol(out[0], 0.00739154134428197304, 1e-15);
    ck_assert_double_eq_tol(out[1], 0.992608458655718027, 1e-15);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(the_slope_is_the_compiled_one)
{
    neatm_genome *g = bare_genome(1, 1);
    neatm_genome_add_conn(g, 0, 1, 2, 1.0, 1, 0);
    neatm_network *net = neatm_network_compile(g, 1.0);
    double in = 1.0, out;
    ck_assert_int_eq(neatm_network_activate(net, &in, 1, &out, 1), 0);
    ck_assert_double_eq_tol(out, 0.731058578630004879, 1e-15); /* 1 / (1 + e^-1) */
    in = 0.5;
    ck_assert_int_eq(neatm_network_activate(net, &in, 1, &out, 1), 0);
    ck_assert_double_eq_tol(out, 0.622459331201854565, 1e-15); /* 1 / (1 + e^-0.5) */
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(unconnected_output_is_half)
{
    neatm_genome *g = bare_genome(1, 1);
    neatm_network *net = neatm_network_compile(g, 4.9);
    double in = 1.0, out;
    ck_assert_int_eq(neatm_network_activate(net, &in, 1, &out, 1), 0);
    ck_assert_double_eq(out, 0.5);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(buffers_of_another_size_are_refused)
{
    neatm_genome *g = bare_genome(1, 1);
    neatm_genome_add_conn(g, 0, 0, 2, 1.0, 1, 0);
    neatm_network *net = neatm_network_compile(g, 4.9);
    double in[2] = {1.0, 1.0}, out[2] = {-1.0, -1.0};
    ck_assert_int_eq(neatm_network_activate(net, in, 2, out, 1), -1);
    ck_assert_int_eq(neatm_network_activate(net, in, 1, out, 2), -1);
    ck_assert_int_eq(neatm_network_activate(net, in, 0, out, 1), -1);
    ck_assert(out[0] == -1.0 && out[1] == -1.0);
    ck_assert_int_eq(neatm_network_activate(net, in, 1, out, 1), 0);
    ck_assert_double_eq_tol(out[0], sigmoid(1.0), 1e-15);
    ck_assert(out[1] == -1.0);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(links_to_missing_nodes_are_ignored)
{
    /* Arrays edited by hand past neatm_genome_add_conn: links from node 9 and into node 8,
     * neither of which exists. */
    neatm_genome *g = bare_genome(1, 1);
    neatm_genome_add_conn(g, 0, 1, 2, 0.7, 1, 0);
    neatm_genome_add_conn(g, 1, 1, 2, 0.0, 1, 0);
    neatm_genome_add_conn(g, 2, 1, 2, 0.0, 1, 0);
    g->src[1] = 9;
    g->dst[2] = 8;
    neatm_network *net = neatm_network_compile(g, 4.9);
    double in = 1.0, out;
    ck_assert_int_eq(neatm_network_activate(net, &in, 1, &out, 1), 0);
    ck_assert_double_eq_tol(out, sigmoid(0.7), 1e-15);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

/* A chain input -> hidden -> ... -> output of a million nodes: compiling takes time in
 * proportion to nodes + links. A quadratic compiler would need some 10^12 steps (hours); the
 * watchdog, far above the second or so this takes even under ASan, turns that into a failure. */
START_TEST(a_million_node_chain_compiles_in_linear_work)
{
    enum { NODES = 1000000 };
    alarm(60);
    neatm_genome *g = bare_genome(1, 1);
    int prev = 1;
    for (int id = 3; id < NODES; id++) {
        neatm_genome_add_node(g, id, NEATM_NODE_HIDDEN);
        neatm_genome_add_conn(g, id, prev, id, 1.0, 1, 0);
        prev = id;
    }
    neatm_genome_add_conn(g, NODES, prev, 2, 1.0, 1, 0);
    ck_assert_int_eq(g->n_nodes, NODES);
    neatm_network *net = neatm_network_compile(g, 4.9);
    ck_assert_int_eq(net->n_computed, NODES - 2);
    double in = 0.3, out, want = in;
    for (int k = 0; k < NODES - 2; k++)
        want = sigmoid(want);
    ck_assert_int_eq(neatm_network_activate(net, &in, 1, &out, 1), 0);
    ck_assert(out == want);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
    alarm(0);
}
END_TEST

/* Input 1 -> hidden 3 (w 1), 3 -> 3 (w 0.5, a loop), 3 -> output 2 (w 1), input -> output
 * (w -1); slope 1. Each step every node reads the values of the step before (the input's of
 * this one), so by hand, with x = 1 at every step and h, o starting at 0:
 *   step 1: h = s(1 + 0.5 * 0)        o = s(0 - 1)        (h was 0)
 *   step 2: h = s(1 + 0.5 * h1)       o = s(h1 - 1)
 *   step 3: h = s(1 + 0.5 * h2)       o = s(h2 - 1)
 * where s(x) = 1 / (1 + e^-x); the loop makes h grow step by step towards its fixed point. */
START_TEST(a_recurrent_loop_accumulates_as_computed_by_hand)
{
    neatm_genome *g = bare_genome(1, 1);
    neatm_genome_add_node(g, 3, NEATM_NODE_HIDDEN);
    neatm_genome_add_conn(g, 0, 1, 3, 1.0, 1, 0);
    neatm_genome_add_conn(g, 1, 3, 3, 0.5, 1, 0);
    neatm_genome_add_conn(g, 2, 3, 2, 1.0, 1, 0);
    neatm_genome_add_conn(g, 3, 1, 2, -1.0, 1, 0);
    neatm_network *net = neatm_network_compile_recurrent(g, 1.0);
    ck_assert_int_eq(net->n_computed, 2);
    double x = 1.0, out, h = 0.0;
    for (int step = 1; step <= 3; step++) {
        ck_assert_int_eq(neatm_network_activate(net, &x, 1, &out, 1), 0);
        ck_assert_double_eq_tol(out, 1.0 / (1.0 + exp(-(h - 1.0))), 1e-15);
        h = 1.0 / (1.0 + exp(-(1.0 + 0.5 * h)));
    }
    /* The same numbers typed out (Python): s(-1), s(s(1) - 1), s(s(1 + s(1) / 2) - 1). */
    neatm_network_reset(net);
    double want[3] = {0.268941421369995104, 0.433166992979405419, 0.449338664336001392};
    for (int step = 0; step < 3; step++) {
        ck_assert_int_eq(neatm_network_activate(net, &x, 1, &out, 1), 0);
        ck_assert_double_eq_tol(out, want[step], 1e-15);
    }
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

START_TEST(reset_forgets_the_past)
{
    neatm_genome *g = bare_genome(1, 1);
    neatm_genome_add_conn(g, 0, 2, 2, 2.0, 1, 0); /* the output feeds itself */
    neatm_genome_add_conn(g, 1, 1, 2, 1.0, 1, 0);
    neatm_network *net = neatm_network_compile_recurrent(g, 4.9);
    double x = 0.3, first, out;
    neatm_network_activate(net, &x, 1, &first, 1);
    neatm_network_activate(net, &x, 1, &out, 1);
    ck_assert_double_gt(fabs(out - first), 0.1); /* the loop remembered the first step */
    neatm_network_reset(net);
    neatm_network_activate(net, &x, 1, &out, 1);
    ck_assert(out == first);
    neatm_network_destroy(net);
    neatm_genome_destroy(g);
}
END_TEST

/* On an acyclic genome the recurrent network is the feed-forward one delayed: a path through
 * one hidden node answers one step later. The feed-forward network answers at once. */
START_TEST(feed_forward_and_recurrent_differ_only_by_delay)
{
    neatm_genome *g = bare_genome(1, 1);
    neatm_genome_add_node(g, 3, NEATM_NODE_HIDDEN);
    neatm_genome_add_conn(g, 0, 1, 3, 1.0, 1, 0);
    neatm_genome_add_conn(g, 1, 3, 2, 1.0, 1, 0);
    neatm_network *ff = neatm_network_compile(g, 4.9);
    neatm_network *rec = neatm_network_compile_recurrent(g, 4.9);
    double x = 0.7, a, b;
    neatm_network_activate(ff, &x, 1, &a, 1);
    ck_assert_double_eq_tol(a, sigmoid(sigmoid(0.7)), 1e-15);
    neatm_network_activate(rec, &x, 1, &b, 1);
    ck_assert_double_eq_tol(b, sigmoid(0.0), 1e-15); /* the hidden node was 0 */
    neatm_network_activate(rec, &x, 1, &b, 1);
    ck_assert(b == a);
    neatm_network_activate(ff, &x, 1, &a, 1);
    ck_assert(b == a); /* and feed-forward still keeps no state */
    neatm_network_destroy(ff);
    neatm_network_destroy(rec);
    neatm_genome_destroy(g);
}
END_TEST

/* neatm_network_compile_for reads the def: under neat.recurrent the output's self-loop makes
 * it remember (a second step with the same input answers otherwise, as with
 * neatm_network_compile_recurrent), without it the network is feed-forward and stateless;
 * the def's slope and bias value are the network's either way. */
START_TEST(compile_for_follows_the_defs_recurrent_slope_and_bias)
{
    neatm_genome *g = bare_genome(1, 1);
    neatm_genome_add_conn(g, 0, 2, 2, 2.0, 1, 0); /* the output feeds itself: a cycle */
    neatm_genome_add_conn(g, 1, 1, 2, 1.0, 1, 0);
    neatm_genome_add_conn(g, 2, 0, 2, 0.5, 1, 0); /* from the bias */
    neatm_neat_def def = neatm_default_neat_def();
    def.slope = 2.0;
    def.bias_value = 0.5;
    def.recurrent = 1;
    neatm_network *rec = neatm_network_compile_for(&def, g);
    neatm_network *by_hand = neatm_network_compile_recurrent(g, 2.0);
    by_hand->bias = 0.5;
    ck_assert_int_eq(rec->recurrent, 1);
    ck_assert(rec->slope == 2.0 && rec->bias == 0.5);
    double x = 0.3, first, second, want;
    neatm_network_activate(rec, &x, 1, &first, 1);
    neatm_network_activate(rec, &x, 1, &second, 1);
    ck_assert_double_gt(fabs(second - first), 0.1); /* the loop remembered the first step */
    ck_assert(first == 1.0 / (1.0 + exp(-2.0 * (0.3 + 0.25)))); /* the output was 0 */
    neatm_network_activate(by_hand, &x, 1, &want, 1);
    neatm_network_activate(by_hand, &x, 1, &want, 1);
    ck_assert(second == want);

    /* Feed-forward: a path through a hidden node answers at once, and again the same. */
    neatm_genome *a = bare_genome(1, 1);
    neatm_genome_add_node(a, 3, NEATM_NODE_HIDDEN);
    neatm_genome_add_conn(a, 0, 1, 3, 1.0, 1, 0);
    neatm_genome_add_conn(a, 1, 3, 2, 1.0, 1, 0);
    neatm_genome_add_conn(a, 2, 0, 2, 0.5, 1, 0);
    def.recurrent = 0;
    neatm_network *ff = neatm_network_compile_for(&def, a);
    ck_assert_int_eq(ff->recurrent, 0);
    ck_assert(ff->slope == 2.0 && ff->bias == 0.5);
    double h = 1.0 / (1.0 + exp(-2.0 * 0.3));
    neatm_network_activate(ff, &x, 1, &first, 1);
    ck_assert_double_eq_tol(first, 1.0 / (1.0 + exp(-2.0 * (h + 0.25))), 1e-15);
    neatm_network_activate(ff, &x, 1, &second, 1);
    ck_assert(first == second); /* no state */
    neatm_network_destroy(rec);
    neatm_network_destroy(by_hand);
    neatm_network_destroy(ff);
    neatm_genome_destroy(a);
    neatm_genome_destroy(g);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("network");
    TCase *tc = tcase_create("network");
    tcase_add_test(tc, output_matches_a_hand_computed_network);
    tcase_add_test(tc, outputs_come_in_node_id_order);
    tcase_add_test(tc, the_slope_is_the_compiled_one);
    tcase_add_test(tc, unconnected_output_is_half);
    tcase_add_test(tc, buffers_of_another_size_are_refused);
    tcase_add_test(tc, links_to_missing_nodes_are_ignored);
    tcase_add_test(tc, a_million_node_chain_compiles_in_linear_work);
    tcase_add_test(tc, a_recurrent_loop_accumulates_as_computed_by_hand);
    tcase_add_test(tc, reset_forgets_the_past);
    tcase_add_test(tc, feed_forward_and_recurrent_differ_only_by_delay);
    tcase_add_test(tc, compile_for_follows_the_defs_recurrent_slope_and_bias);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
