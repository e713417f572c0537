#include "genome_internal.h"
#include "neat_internal.h"
#include "util.h"

#include <math.h>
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
    g->body.n_sensors = 0;
    g->fitness = 0.0;
    g->score = 0.0;
    g->solved = 0;
    memset(g->values, 0, sizeof g->values);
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
    dst->body = src->body;
    memcpy(dst->sensor_genes, src->sensor_genes,
           (size_t)src->body.n_sensors * sizeof *src->sensor_genes);
    dst->fitness = src->fitness;
    memcpy(dst->values, src->values, sizeof dst->values);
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

/* Whole-genome invariants (see the header). Each part names the first problem it finds. */

static int check_nodes(const neatm_genome *g, neatm_status *status)
{
    if (g->n_nodes < 1 || g->node_kind[0] != NEATM_NODE_BIAS)
        return neatm_error(status, "the first node must be the bias");
    for (int i = 0; i < g->n_nodes; i++) {
        if (g->node_kind[i] > NEATM_NODE_OUTPUT)
            return neatm_error(status, "node %d is of an unknown kind (%d)", g->node_id[i],
                               g->node_kind[i]);
        if (i > 0 && g->node_kind[i] == NEATM_NODE_BIAS)
            return neatm_error(status, "node %d is a second bias", g->node_id[i]);
        if (g->node_id[i] < 0 || (i > 0 && g->node_id[i] <= g->node_id[i - 1]))
            return neatm_error(status, "node ids must be non-negative, increasing and "
                                              "unique (node %d at place %d)", g->node_id[i], i);
    }
    if (neatm_genome_count_nodes(g, NEATM_NODE_OUTPUT) < 1)
        return neatm_error(status, "the genome has no output node");
    return 0;
}

static int compare_int64(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

/* Two genes for the same link (src, dst): sorted keys side by side, O(links log links). */
static int check_no_twin_links(const neatm_genome *g, neatm_status *status)
{
    int64_t *key = neatm_xmalloc((size_t)(g->n_conns ? g->n_conns : 1) * sizeof *key);
    for (int c = 0; c < g->n_conns; c++)
        key[c] = ((int64_t)g->src[c] << 32) | (int64_t)g->dst[c];
    qsort(key, (size_t)g->n_conns, sizeof *key, compare_int64);
    int twin = -1;
    for (int c = 1; c < g->n_conns && twin < 0; c++)
        if (key[c] == key[c - 1])
            twin = c;
    int64_t k = twin >= 0 ? key[twin] : 0;
    free(key);
    if (twin >= 0)
        return neatm_error(status, "two connection genes link node %d to node %d",
                           (int)(k >> 32), (int)(k & 0xFFFFFFFF));
    return 0;
}

/* Node ids are valid here (check_nodes passed), so find_node's binary search is too. */
static int check_links(const neatm_genome *g, int recurrent, neatm_status *status)
{
    for (int c = 0; c < g->n_conns; c++) {
        long long innov = (long long)g->innov[c];
        if (g->innov[c] < 0 || (c > 0 && g->innov[c] <= g->innov[c - 1]))
            return neatm_error(status, "innovation numbers must be non-negative, "
                                              "increasing and unique (%lld)", innov);
        int s = neatm_genome_find_node(g, g->src[c]), d = neatm_genome_find_node(g, g->dst[c]);
        if (s < 0 || d < 0)
            return neatm_error(status, "connection %lld names a node that does not exist",
                               innov);
        if (g->node_kind[d] != NEATM_NODE_HIDDEN && g->node_kind[d] != NEATM_NODE_OUTPUT)
            return neatm_error(status, "connection %lld goes into the bias or an input",
                               innov);
        if (g->node_kind[s] == NEATM_NODE_OUTPUT && !recurrent)
            return neatm_error(status, "connection %lld comes out of an output", innov);
        if (!isfinite(g->weight[c]))
            return neatm_error(status, "connection %lld has a weight that is not finite",
                               innov);
        if (g->enabled[c] > 1 || g->frozen[c] > 1)
            return neatm_error(status, "connection %lld has flags other than 0 or 1",
                               innov);
    }
    return check_no_twin_links(g, status);
}

/* Over every link, enabled or not, as mutation checks before adding one. */
static int check_acyclic(const neatm_genome *g, neatm_status *status)
{
    size_t links = (size_t)(g->n_conns ? g->n_conns : 1);
    int *src_index = neatm_xmalloc(links * sizeof *src_index);
    int *dst_index = neatm_xmalloc(links * sizeof *dst_index);
    int *order = neatm_xmalloc((size_t)g->n_nodes * sizeof *order);
    uint8_t *live = neatm_xmalloc(links);
    for (int c = 0; c < g->n_conns; c++) {
        src_index[c] = neatm_genome_find_node(g, g->src[c]);
        dst_index[c] = neatm_genome_find_node(g, g->dst[c]);
        live[c] = 1;
    }
    int ordered = neat_topological_order(g, live, src_index, dst_index, order);
    free(src_index);
    free(dst_index);
    free(order);
    free(live);
    if (ordered < g->n_nodes)
        return neatm_error(status, "the connections form a cycle");
    return 0;
}

/* A tolerance for angles written as the limit itself (pi, pi/2) after a round trip. */
#define ANGLE_SLACK 1e-9

static int check_sensor(const neatm_genome *g, int s, int ground, neatm_status *status)
{
    const neatm_sensor *sensor = &g->body.sensors[s];
    const neatm_sensor_gene *sg = &g->sensor_genes[s];
    if (!neatm_sensor_types((int)sensor->type))
        return neatm_error(status, "sensor %d is of an unknown type (%d; this build has "
                                          "%d)", s, (int)sensor->type, neatm_sensor_type_count());
    if (sg->id < 0)
        return neatm_error(status, "sensor %d has a negative id", s);
    if (!(fabs(sensor->bearing) <= M_PI + ANGLE_SLACK) ||
        !(fabs(sensor->orientation) <= M_PI / 2 + ANGLE_SLACK))
        return neatm_error(status, "sensor %d: bearing must lie in [-pi, pi] and "
                                          "orientation in [-pi/2, pi/2]", s);
    int k = neatm_genome_find_node(g, sg->node);
    if (k < 0 || g->node_kind[k] != NEATM_NODE_INPUT || k == ground)
        return neatm_error(status, "sensor %d must drive an input node other than the "
                                          "ground sensor's", s);
    if (s > 0 && g->sensor_genes[s - 1].node >= sg->node)
        return neatm_error(status, "sensors must be listed by increasing node");
    return 0;
}

static int check_sensors(const neatm_genome *g, neatm_status *status)
{
    if (g->body.n_sensors < 0 || g->body.n_sensors > NEATM_MAX_SENSOR_GENES)
        return neatm_error(status, "%d sensors: at most %d", g->body.n_sensors,
                           NEATM_MAX_SENSOR_GENES);
    if (g->body.n_sensors == 0)
        return 0;
    int ground = 0;
    while (g->node_kind[ground] != NEATM_NODE_INPUT && ground + 1 < g->n_nodes)
        ground++;
    for (int s = 0; s < g->body.n_sensors; s++)
        if (check_sensor(g, s, ground, status))
            return -1;
    int inputs = neatm_genome_count_nodes(g, NEATM_NODE_INPUT);
    if (inputs != g->body.n_sensors + 1)
        return neatm_error(status, "a body of %d sensors needs %d inputs (the ground "
                                          "sensor, then one per sensor), not %d",
                           g->body.n_sensors, g->body.n_sensors + 1, inputs);
    /* A type some sensor has, or whose FOV or range was drawn; a type the genome's run never
     * used has neither (0, 0). */
    int used[NEATM_MAX_SENSOR_TYPES] = {0};
    for (int s = 0; s < g->body.n_sensors; s++)
        used[g->body.sensors[s].type] = 1;
    for (int t = 0; t < neatm_sensor_type_count(); t++)
        if ((used[t] || g->body.fov[t] != 0.0 || g->body.range[t] != 0.0) &&
            !(g->body.fov[t] > 0.0 && g->body.fov[t] <= M_PI + ANGLE_SLACK &&
              g->body.range[t] > 0.0 && g->body.range[t] <= 1.0))
            return neatm_error(status, "%s FOV must lie in (0, pi] and range in (0, 1]",
                               neatm_sensor_types(t)->label);
    return 0;
}

static int check_genome(const neatm_genome *g, int n_inputs, int n_outputs, int recurrent,
                        neatm_status *status)
{
    if (check_nodes(g, status) || check_links(g, recurrent, status) ||
        (!recurrent && check_acyclic(g, status)) || check_sensors(g, status))
        return -1;
    int inputs = neatm_genome_count_nodes(g, NEATM_NODE_INPUT);
    int outputs = neatm_genome_count_nodes(g, NEATM_NODE_OUTPUT);
    if (n_inputs > 0 && inputs != n_inputs)
        return neatm_error(status, "%d inputs where the task has %d", inputs, n_inputs);
    if (n_outputs > 0 && outputs != n_outputs)
        return neatm_error(status, "%d outputs where the task has %d", outputs, n_outputs);
    return 0;
}

int neatm_genome_check(const neatm_genome *g, int n_inputs, int n_outputs, neatm_status *status)
{
    return check_genome(g, n_inputs, n_outputs, 0, status);
}

int neatm_genome_check_recurrent(const neatm_genome *g, int n_inputs, int n_outputs,
                                 neatm_status *status)
{
    return check_genome(g, n_inputs, n_outputs, 1, status);
}

int neatm_genome_node_count(const neatm_genome *g)
{
    return g->n_nodes;
}

neatm_node_gene neatm_genome_node(const neatm_genome *g, int index)
{
    neatm_node_gene n = {-1, NEATM_NODE_BIAS};
    if (index >= 0 && index < g->n_nodes) {
        n.id = g->node_id[index];
        n.kind = (neatm_node_kind)g->node_kind[index];
    }
    return n;
}

int neatm_genome_conn_count(const neatm_genome *g)
{
    return g->n_conns;
}

neatm_conn_gene neatm_genome_conn(const neatm_genome *g, int index)
{
    neatm_conn_gene c = {-1, -1, -1, 0.0, 0, 0};
    if (index >= 0 && index < g->n_conns) {
        c.innov = g->innov[index];
        c.src = g->src[index];
        c.dst = g->dst[index];
        c.weight = g->weight[index];
        c.enabled = g->enabled[index];
        c.frozen = g->frozen[index];
    }
    return c;
}

/* With nothing past its sensors: a removed sensor's entry stays behind in the genome's
 * array, and a body should not depend on what the genome once had. */
neatm_morphology neatm_genome_morphology(const neatm_genome *g)
{
    neatm_morphology m = g->body;
    memset(m.sensors + m.n_sensors, 0,
           (size_t)(NEATM_MAX_SENSORS - m.n_sensors) * sizeof m.sensors[0]);
    return m;
}

neatm_sensor_gene neatm_genome_sensor_gene(const neatm_genome *g, int index)
{
    neatm_sensor_gene none = {-1, -1};
    return index >= 0 && index < g->body.n_sensors ? g->sensor_genes[index] : none;
}

int neatm_genome_set_body(neatm_genome *g, const neatm_morphology *body,
                          const neatm_sensor_gene *genes)
{
    if (!body || body->n_sensors < 0 || body->n_sensors > NEATM_MAX_SENSOR_GENES ||
        (body->n_sensors > 0 && !genes))
        return -1;
    /* A type indexes the type table (its name in files, its FOV and range): one the library
     * has not would be read past it. */
    for (int s = 0; s < body->n_sensors; s++)
        if (!neatm_sensor_types((int)body->sensors[s].type))
            return -1;
    g->body = *body;
    if (body->n_sensors > 0)
        memcpy(g->sensor_genes, genes, (size_t)body->n_sensors * sizeof *g->sensor_genes);
    return 0;
}

double neatm_genome_fitness(const neatm_genome *g)
{
    return g->fitness;
}

double neatm_genome_score(const neatm_genome *g)
{
    return g->score;
}

int neatm_genome_solved(const neatm_genome *g)
{
    return g->solved;
}

double neatm_genome_value(const neatm_genome *g, int k)
{
    return k >= 0 && k < NEATM_TASK_VALUES ? g->values[k] : 0.0;
}

void neatm_genome_set_solved(neatm_genome *g, int solved)
{
    g->solved = solved != 0;
}
