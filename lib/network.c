#include "neatm/network.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Topological order of the computed nodes by Kahn's algorithm, ties by node index so the
 * order (and with it every floating-point sum) is the same on every machine. */
static int topological_order(const neatm_genome *g, const int *conn_dst_index, int *order)
{
    int n = g->n_nodes, count = 0;
    int *indegree = neatm_xcalloc((size_t)n, sizeof *indegree);
    int *queue = neatm_xmalloc((size_t)n * sizeof *queue);
    int head = 0, tail = 0;
    for (int c = 0; c < g->n_conns; c++)
        if (g->enabled[c])
            indegree[conn_dst_index[c]]++;
    for (int i = 0; i < n; i++)
        if (indegree[i] == 0)
            queue[tail++] = i;
    while (head < tail) {
        int i = queue[head++];
        int kind = g->node_kind[i];
        if (kind == NEATM_NODE_HIDDEN || kind == NEATM_NODE_OUTPUT)
            order[count++] = i;
        for (int c = 0; c < g->n_conns; c++) {
            if (!g->enabled[c] || g->src[c] != g->node_id[i])
                continue;
            if (--indegree[conn_dst_index[c]] == 0)
                queue[tail++] = conn_dst_index[c];
        }
    }
    free(indegree);
    free(queue);
    return count;
}

neatm_network *neatm_network_compile(const neatm_genome *g, double slope)
{
    neatm_network *net = neatm_xcalloc(1, sizeof *net);
    int n = g->n_nodes;
    int *slot_of = neatm_xmalloc((size_t)n * sizeof *slot_of);
    int *dst_index = neatm_xmalloc((size_t)(g->n_conns ? g->n_conns : 1) * sizeof *dst_index);
    int *order = neatm_xmalloc((size_t)n * sizeof *order);
    int *src_index = neatm_xmalloc((size_t)(g->n_conns ? g->n_conns : 1) * sizeof *src_index);

    for (int c = 0; c < g->n_conns; c++) {
        dst_index[c] = neatm_genome_find_node(g, g->dst[c]);
        src_index[c] = neatm_genome_find_node(g, g->src[c]);
    }
    net->n_inputs = neatm_genome_count_nodes(g, NEATM_NODE_INPUT);
    net->n_outputs = neatm_genome_count_nodes(g, NEATM_NODE_OUTPUT);
    int next_slot = 1;
    for (int i = 0; i < n; i++) {
        slot_of[i] = -1;
        if (g->node_kind[i] == NEATM_NODE_BIAS)
            slot_of[i] = 0;
        else if (g->node_kind[i] == NEATM_NODE_INPUT)
            slot_of[i] = next_slot++;
    }
    net->n_computed = topological_order(g, dst_index, order);
    for (int k = 0; k < net->n_computed; k++)
        slot_of[order[k]] = next_slot++;
    net->n_slots = next_slot;

    net->first_in = neatm_xmalloc((size_t)(net->n_computed + 1) * sizeof *net->first_in);
    net->in_slot = neatm_xmalloc((size_t)(g->n_conns ? g->n_conns : 1) * sizeof *net->in_slot);
    net->in_weight = neatm_xmalloc((size_t)(g->n_conns ? g->n_conns : 1) * sizeof *net->in_weight);
    int m = 0;
    for (int k = 0; k < net->n_computed; k++) {
        net->first_in[k] = m;
        for (int c = 0; c < g->n_conns; c++) {
            if (!g->enabled[c] || dst_index[c] != order[k] || slot_of[src_index[c]] < 0)
                continue;
            net->in_slot[m] = slot_of[src_index[c]];
            net->in_weight[m] = g->weight[c];
            m++;
        }
    }
    net->first_in[net->n_computed] = m;

    net->output_slot = neatm_xmalloc((size_t)(net->n_outputs ? net->n_outputs : 1) *
                                     sizeof *net->output_slot);
    int o = 0;
    for (int i = 0; i < n; i++)
        if (g->node_kind[i] == NEATM_NODE_OUTPUT)
            net->output_slot[o++] = slot_of[i];
    net->value = neatm_xcalloc((size_t)net->n_slots, sizeof *net->value);
    net->slope = slope;
    free(slot_of);
    free(dst_index);
    free(src_index);
    free(order);
    return net;
}

void neatm_network_destroy(neatm_network *net)
{
    if (!net)
        return;
    free(net->first_in);
    free(net->in_slot);
    free(net->in_weight);
    free(net->output_slot);
    free(net->value);
    free(net);
}

void neatm_network_activate(neatm_network *net, const double *inputs, double *outputs)
{
    double *v = net->value;
    v[0] = 1.0;
    for (int i = 0; i < net->n_inputs; i++)
        v[1 + i] = inputs[i];
    int base = 1 + net->n_inputs;
    for (int k = 0; k < net->n_computed; k++) {
        double sum = 0.0;
        for (int j = net->first_in[k]; j < net->first_in[k + 1]; j++)
            sum += v[net->in_slot[j]] * net->in_weight[j];
        v[base + k] = 1.0 / (1.0 + exp(-net->slope * sum));
    }
    for (int o = 0; o < net->n_outputs; o++)
        outputs[o] = net->output_slot[o] >= 0 ? v[net->output_slot[o]] : 0.5;
}
