#include "neat_internal.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Per node, the links that leave it (or enter it), in link order: offsets first[i] ..
 * first[i + 1] into link[]. Built once, so walking a node's links costs only those links. */
typedef struct adjacency {
    int *first;
    int *link;
} adjacency;

static adjacency adjacency_build(int n_nodes, int n_links, const uint8_t *live, const int *end)
{
    adjacency a;
    a.first = neatm_xcalloc((size_t)n_nodes + 1, sizeof *a.first);
    a.link = neatm_xmalloc((size_t)(n_links ? n_links : 1) * sizeof *a.link);
    for (int c = 0; c < n_links; c++)
        if (live[c])
            a.first[end[c] + 1]++;
    for (int i = 0; i < n_nodes; i++)
        a.first[i + 1] += a.first[i];
    int *next = neatm_xmalloc((size_t)(n_nodes ? n_nodes : 1) * sizeof *next);
    memcpy(next, a.first, (size_t)n_nodes * sizeof *next);
    for (int c = 0; c < n_links; c++)
        if (live[c])
            a.link[next[end[c]]++] = c;
    free(next);
    return a;
}

static void adjacency_free(adjacency *a)
{
    free(a->first);
    free(a->link);
}

int neat_topological_order(const neatm_genome *g, const uint8_t *live, const int *src_index,
                           const int *dst_index, int *order)
{
    int n = g->n_nodes, count = 0;
    adjacency out = adjacency_build(n, g->n_conns, live, src_index);
    int *indegree = neatm_xcalloc((size_t)n, sizeof *indegree);
    for (int c = 0; c < g->n_conns; c++)
        if (live[c])
            indegree[dst_index[c]]++;
    /* order[] doubles as Kahn's queue: what is dequeued stays in place, in order. */
    for (int i = 0; i < n; i++)
        if (indegree[i] == 0)
            order[count++] = i;
    for (int head = 0; head < count; head++) {
        int i = order[head];
        for (int j = out.first[i]; j < out.first[i + 1]; j++)
            if (--indegree[dst_index[out.link[j]]] == 0)
                order[count++] = dst_index[out.link[j]];
    }
    free(indegree);
    adjacency_free(&out);
    return count;
}

static int is_computed(const neatm_genome *g, int i)
{
    return g->node_kind[i] == NEATM_NODE_HIDDEN || g->node_kind[i] == NEATM_NODE_OUTPUT;
}

/* Every node index in order: a recurrent network computes all its nodes from the last step's
 * values, so no order among them matters beyond being fixed (it fixes every floating-point
 * sum too). */
static int node_index_order(int n, int *order)
{
    for (int i = 0; i < n; i++)
        order[i] = i;
    return n;
}

static neatm_network *compile(const neatm_genome *g, double slope, int recurrent)
{
    neatm_network *net = neatm_xcalloc(1, sizeof *net);
    int n = g->n_nodes, n_links = g->n_conns;
    size_t link_slots = (size_t)(n_links ? n_links : 1);
    int *slot_of = neatm_xmalloc((size_t)(n ? n : 1) * sizeof *slot_of);
    int *order = neatm_xmalloc((size_t)(n ? n : 1) * sizeof *order);
    int *src_index = neatm_xmalloc(link_slots * sizeof *src_index);
    int *dst_index = neatm_xmalloc(link_slots * sizeof *dst_index);
    uint8_t *live = neatm_xmalloc(link_slots);

    /* Only enabled links between nodes that exist take part: a link naming a missing node
     * (possible only in a genome edited by hand) is ignored rather than followed. */
    for (int c = 0; c < n_links; c++) {
        src_index[c] = neatm_genome_find_node(g, g->src[c]);
        dst_index[c] = neatm_genome_find_node(g, g->dst[c]);
        live[c] = g->enabled[c] && src_index[c] >= 0 && dst_index[c] >= 0;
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
    /* Kahn's order, ties by node index, so the order (and with it every floating-point sum)
     * is the same on every machine; nodes on a cycle are left out. */
    int ordered = recurrent ? node_index_order(n, order)
                            : neat_topological_order(g, live, src_index, dst_index, order);
    for (int k = 0; k < ordered; k++)
        if (is_computed(g, order[k]))
            order[net->n_computed++] = order[k];
    for (int k = 0; k < net->n_computed; k++)
        slot_of[order[k]] = next_slot++;
    net->n_slots = next_slot;

    /* Each computed node sums its incoming links in link order. */
    adjacency in = adjacency_build(n, n_links, live, dst_index);
    net->first_in = neatm_xmalloc((size_t)(net->n_computed + 1) * sizeof *net->first_in);
    net->in_slot = neatm_xmalloc(link_slots * sizeof *net->in_slot);
    net->in_weight = neatm_xmalloc(link_slots * sizeof *net->in_weight);
    int m = 0;
    for (int k = 0; k < net->n_computed; k++) {
        net->first_in[k] = m;
        for (int j = in.first[order[k]]; j < in.first[order[k] + 1]; j++) {
            int c = in.link[j];
            if (slot_of[src_index[c]] < 0)
                continue;
            net->in_slot[m] = slot_of[src_index[c]];
            net->in_weight[m] = g->weight[c];
            m++;
        }
    }
    net->first_in[net->n_computed] = m;
    adjacency_free(&in);

    net->output_slot = neatm_xmalloc((size_t)(net->n_outputs ? net->n_outputs : 1) *
                                     sizeof *net->output_slot);
    int o = 0;
    for (int i = 0; i < n; i++)
        if (g->node_kind[i] == NEATM_NODE_OUTPUT)
            net->output_slot[o++] = slot_of[i];
    net->value = neatm_xcalloc((size_t)net->n_slots, sizeof *net->value);
    net->slope = slope;
    net->bias = 1.0;
    net->recurrent = recurrent;
    if (recurrent)
        net->next = neatm_xcalloc((size_t)(net->n_computed ? net->n_computed : 1),
                                  sizeof *net->next);
    free(slot_of);
    free(order);
    free(src_index);
    free(dst_index);
    free(live);
    return net;
}

neatm_network *neatm_network_compile(const neatm_genome *g, double slope)
{
    return compile(g, slope, 0);
}

neatm_network *neatm_network_compile_recurrent(const neatm_genome *g, double slope)
{
    return compile(g, slope, 1);
}

neatm_network *neatm_network_compile_for(const neatm_neat_def *def, const neatm_genome *g)
{
    neatm_network *net = compile(g, def->slope, def->recurrent);
    net->bias = def->bias_value;
    return net;
}

void neatm_network_reset(neatm_network *net)
{
    memset(net->value, 0, (size_t)net->n_slots * sizeof *net->value);
}

void neatm_network_destroy(neatm_network *net)
{
    if (!net)
        return;
    free(net->next);
    free(net->first_in);
    free(net->in_slot);
    free(net->in_weight);
    free(net->output_slot);
    free(net->value);
    free(net);
}

int neatm_network_activate(neatm_network *net, const double *inputs, int n_inputs,
                           double *outputs, int n_outputs)
{
    if (n_inputs != net->n_inputs || n_outputs != net->n_outputs)
        return -1;
    double *v = net->value;
    v[0] = net->bias;
    for (int i = 0; i < net->n_inputs; i++)
        v[1 + i] = inputs[i];
    int base = 1 + net->n_inputs;
    /* Feed-forward: each node in place, its sources already computed. Recurrent: the new
     * values aside until every node has read the old ones. */
    double *out = net->recurrent ? net->next : v + base;
    for (int k = 0; k < net->n_computed; k++) {
        double sum = 0.0;
        for (int j = net->first_in[k]; j < net->first_in[k + 1]; j++)
            sum += v[net->in_slot[j]] * net->in_weight[j];
        out[k] = 1.0 / (1.0 + exp(-net->slope * sum));
    }
    if (net->recurrent)
        memcpy(v + base, net->next, (size_t)net->n_computed * sizeof *v);
    for (int o = 0; o < net->n_outputs; o++)
        outputs[o] = net->output_slot[o] >= 0 ? v[net->output_slot[o]] : 0.5;
    return 0;
}

int neatm_network_inputs(const neatm_network *net)
{
    return net->n_inputs;
}

int neatm_network_outputs(const neatm_network *net)
{
    return net->n_outputs;
}
