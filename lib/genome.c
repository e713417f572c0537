#include "neatm/genome.h"
#include "util.h"

#include <stdlib.h>
#include <string.h>

neatm_genome *neatm_genome_create(void)
{
    return neatm_xcalloc(1, sizeof(neatm_genome));
}

void neatm_genome_destroy(neatm_genome *g)
{
    if (!g)
        return;
    free(g->node_id);
    free(g->node_kind);
    free(g->innov);
    free(g->src);
    free(g->dst);
    free(g->weight);
    free(g->enabled);
    free(g->frozen);
    free(g);
}

void neatm_genome_clear(neatm_genome *g)
{
    g->n_nodes = 0;
    g->n_conns = 0;
    g->n_sensors = 0;
    g->fitness = 0.0;
    g->score = 0.0;
    g->solved = 0;
}

static void reserve_nodes(neatm_genome *g, int n)
{
    if (n <= g->cap_nodes)
        return;
    int cap = g->cap_nodes ? g->cap_nodes : 8;
    while (cap < n)
        cap *= 2;
    g->node_id = neatm_xrealloc(g->node_id, (size_t)cap * sizeof *g->node_id);
    g->node_kind = neatm_xrealloc(g->node_kind, (size_t)cap * sizeof *g->node_kind);
    g->cap_nodes = cap;
}

static void reserve_conns(neatm_genome *g, int n)
{
    if (n <= g->cap_conns)
        return;
    int cap = g->cap_conns ? g->cap_conns : 16;
    while (cap < n)
        cap *= 2;
    g->innov = neatm_xrealloc(g->innov, (size_t)cap * sizeof *g->innov);
    g->src = neatm_xrealloc(g->src, (size_t)cap * sizeof *g->src);
    g->dst = neatm_xrealloc(g->dst, (size_t)cap * sizeof *g->dst);
    g->weight = neatm_xrealloc(g->weight, (size_t)cap * sizeof *g->weight);
    g->enabled = neatm_xrealloc(g->enabled, (size_t)cap * sizeof *g->enabled);
    g->frozen = neatm_xrealloc(g->frozen, (size_t)cap * sizeof *g->frozen);
    g->cap_conns = cap;
}

void neatm_genome_copy(neatm_genome *dst, const neatm_genome *src)
{
    if (dst == src)
        return;
    reserve_nodes(dst, src->n_nodes);
    reserve_conns(dst, src->n_conns);
    dst->n_nodes = src->n_nodes;
    dst->n_conns = src->n_conns;
    size_t nn = (size_t)src->n_nodes, nc = (size_t)src->n_conns;
    if (nn) {
        memcpy(dst->node_id, src->node_id, nn * sizeof *src->node_id);
        memcpy(dst->node_kind, src->node_kind, nn * sizeof *src->node_kind);
    }
    if (nc) {
        memcpy(dst->innov, src->innov, nc * sizeof *src->innov);
        memcpy(dst->src, src->src, nc * sizeof *src->src);
        memcpy(dst->dst, src->dst, nc * sizeof *src->dst);
        memcpy(dst->weight, src->weight, nc * sizeof *src->weight);
        memcpy(dst->enabled, src->enabled, nc * sizeof *src->enabled);
        memcpy(dst->frozen, src->frozen, nc * sizeof *src->frozen);
    }
    dst->n_sensors = src->n_sensors;
    memcpy(dst->sensors, src->sensors, (size_t)src->n_sensors * sizeof *src->sensors);
    memcpy(dst->fov, src->fov, sizeof dst->fov);
    memcpy(dst->range, src->range, sizeof dst->range);
    dst->fitness = src->fitness;
    dst->score = src->score;
    dst->solved = src->solved;
}

int neatm_genome_find_node(const neatm_genome *g, int id)
{
    int lo = 0, hi = g->n_nodes - 1;
    while (lo <= hi) {
        int mid = lo + (hi - lo) / 2;
        if (g->node_id[mid] == id)
            return mid;
        if (g->node_id[mid] < id)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

int neatm_genome_add_node(neatm_genome *g, int id, neatm_node_kind kind)
{
    if (neatm_genome_find_node(g, id) >= 0)
        return -1;
    reserve_nodes(g, g->n_nodes + 1);
    int at = g->n_nodes;
    while (at > 0 && g->node_id[at - 1] > id)
        at--;
    size_t tail = (size_t)(g->n_nodes - at);
    memmove(g->node_id + at + 1, g->node_id + at, tail * sizeof *g->node_id);
    memmove(g->node_kind + at + 1, g->node_kind + at, tail * sizeof *g->node_kind);
    g->node_id[at] = id;
    g->node_kind[at] = (uint8_t)kind;
    g->n_nodes++;
    return at;
}

int neatm_genome_add_conn(neatm_genome *g, int64_t innov, int src, int dst, double weight,
                          int enabled, int frozen)
{
    /* A link to a node that is not there would send the network compiler out of bounds. */
    if (neatm_genome_find_node(g, src) < 0 || neatm_genome_find_node(g, dst) < 0)
        return -1;
    reserve_conns(g, g->n_conns + 1);
    int at = g->n_conns;
    while (at > 0 && g->innov[at - 1] > innov)
        at--;
    size_t tail = (size_t)(g->n_conns - at);
    memmove(g->innov + at + 1, g->innov + at, tail * sizeof *g->innov);
    memmove(g->src + at + 1, g->src + at, tail * sizeof *g->src);
    memmove(g->dst + at + 1, g->dst + at, tail * sizeof *g->dst);
    memmove(g->weight + at + 1, g->weight + at, tail * sizeof *g->weight);
    memmove(g->enabled + at + 1, g->enabled + at, tail * sizeof *g->enabled);
    memmove(g->frozen + at + 1, g->frozen + at, tail * sizeof *g->frozen);
    g->innov[at] = innov;
    g->src[at] = src;
    g->dst[at] = dst;
    g->weight[at] = weight;
    g->enabled[at] = (uint8_t)(enabled != 0);
    g->frozen[at] = (uint8_t)(frozen != 0);
    g->n_conns++;
    return at;
}

void neatm_genome_remove_conn(neatm_genome *g, int i)
{
    size_t tail = (size_t)(g->n_conns - i - 1);
    memmove(g->innov + i, g->innov + i + 1, tail * sizeof *g->innov);
    memmove(g->src + i, g->src + i + 1, tail * sizeof *g->src);
    memmove(g->dst + i, g->dst + i + 1, tail * sizeof *g->dst);
    memmove(g->weight + i, g->weight + i + 1, tail * sizeof *g->weight);
    memmove(g->enabled + i, g->enabled + i + 1, tail * sizeof *g->enabled);
    memmove(g->frozen + i, g->frozen + i + 1, tail * sizeof *g->frozen);
    g->n_conns--;
}

void neatm_genome_remove_node(neatm_genome *g, int id)
{
    for (int c = g->n_conns - 1; c >= 0; c--)
        if (g->src[c] == id || g->dst[c] == id)
            neatm_genome_remove_conn(g, c);
    int at = neatm_genome_find_node(g, id);
    if (at < 0)
        return;
    size_t tail = (size_t)(g->n_nodes - at - 1);
    memmove(g->node_id + at, g->node_id + at + 1, tail * sizeof *g->node_id);
    memmove(g->node_kind + at, g->node_kind + at + 1, tail * sizeof *g->node_kind);
    g->n_nodes--;
}

int neatm_genome_find_link(const neatm_genome *g, int src, int dst)
{
    for (int i = 0; i < g->n_conns; i++)
        if (g->src[i] == src && g->dst[i] == dst)
            return i;
    return -1;
}

int neatm_genome_count_nodes(const neatm_genome *g, neatm_node_kind kind)
{
    int n = 0;
    for (int i = 0; i < g->n_nodes; i++)
        n += g->node_kind[i] == kind;
    return n;
}

int neatm_genome_count_enabled(const neatm_genome *g)
{
    int n = 0;
    for (int i = 0; i < g->n_conns; i++)
        n += g->enabled[i];
    return n;
}
