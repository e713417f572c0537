/* A genome in words, as Graphviz, and its body as a picture (paper Figure 1, left). */
#include "neatm/neatm.h"
#include "neatm/genome.h"
#include "neatm/sim.h"

#include <math.h>

static const char *type_name(int type)
{
    return type == NEATM_SENSOR_IR ? "IR" : "ultrasonic";
}

int neatm_genome_describe(const neatm_genome *g, FILE *out)
{
    int inputs = neatm_genome_count_nodes(g, NEATM_NODE_INPUT);
    fprintf(out, "fitness %.6g, task performance %.4g%s\n", g->fitness, g->score,
            g->solved ? ", solved" : "");
    fprintf(out, "network: %d inputs, %d hidden, %d outputs; %d connections (%d enabled)\n",
            inputs, neatm_genome_count_nodes(g, NEATM_NODE_HIDDEN),
            neatm_genome_count_nodes(g, NEATM_NODE_OUTPUT), g->n_conns,
            neatm_genome_count_enabled(g));
    if (g->n_sensors > 0) {
        int ir = 0;
        for (int s = 0; s < g->n_sensors; s++)
            ir += g->sensors[s].type == NEATM_SENSOR_IR;
        fprintf(out, "body: %d IR and %d ultrasonic sensors, plus the ground sensor (node 1)\n",
                ir, g->n_sensors - ir);
        for (int t = 0; t < 2; t++)
            fprintf(out, "  %s: FOV %.4g rad (%.1f deg), range %.4g\n", type_name(t), g->fov[t],
                    g->fov[t] * 180 / M_PI, g->range[t]);
        for (int s = 0; s < g->n_sensors; s++) {
            const neatm_sensor_gene *sg = &g->sensors[s];
            fprintf(out, "  sensor %d (gene %d, node %d): %s at bearing %.4g rad (%.1f deg), "
                         "facing %.4g rad from the normal\n",
                    s + 1, sg->id, sg->node, type_name(sg->type), sg->bearing,
                    sg->bearing * 180 / M_PI, sg->orientation);
        }
    }
    fprintf(out, "connections:\n");
    for (int c = 0; c < g->n_conns; c++)
        fprintf(out, "  %d -> %d  weight %+.4f%s%s (innovation %lld)\n", g->src[c], g->dst[c],
                g->weight[c], g->enabled[c] ? "" : "  disabled", g->frozen[c] ? "  fixed" : "",
                (long long)g->innov[c]);
    return ferror(out) ? -1 : 0;
}

static const char *node_label(const neatm_genome *g, int k, char *buf, size_t size)
{
    int id = g->node_id[k];
    switch (g->node_kind[k]) {
    case NEATM_NODE_BIAS:
        snprintf(buf, size, "bias");
        break;
    case NEATM_NODE_INPUT:
        snprintf(buf, size, "in %d", id);
        if (g->n_sensors > 0 && id == 1)
            snprintf(buf, size, "ground");
        for (int s = 0; s < g->n_sensors; s++)
            if (g->sensors[s].node == id)
                snprintf(buf, size, "%s %.0f deg", type_name(g->sensors[s].type),
                         g->sensors[s].bearing * 180 / M_PI);
        break;
    case NEATM_NODE_OUTPUT:
        snprintf(buf, size, "out %d", id);
        break;
    default:
        snprintf(buf, size, "h %d", id);
    }
    return buf;
}

int neatm_genome_dot(const neatm_genome *g, FILE *out)
{
    char label[64];
    fprintf(out, "digraph genome {\n  rankdir=LR;\n  node [fontname=\"sans-serif\"];\n");
    for (int k = 0; k < g->n_nodes; k++) {
        int kind = g->node_kind[k];
        const char *shape = kind == NEATM_NODE_HIDDEN ? "circle" : "box";
        fprintf(out, "  n%d [label=\"%s\", shape=%s%s];\n", g->node_id[k],
                node_label(g, k, label, sizeof label), shape,
                kind == NEATM_NODE_OUTPUT || kind == NEATM_NODE_INPUT || kind == NEATM_NODE_BIAS
                    ? kind == NEATM_NODE_OUTPUT ? ", rank=sink" : ", rank=source"
                    : "");
    }
    for (int c = 0; c < g->n_conns; c++)
        fprintf(out, "  n%d -> n%d [label=\"%.2f\", color=\"%s\"%s];\n", g->src[c], g->dst[c],
                g->weight[c], g->weight[c] >= 0 ? "#1f77b4" : "#d62728",
                g->enabled[c] ? "" : ", style=dashed");
    fprintf(out, "}\n");
    return ferror(out) ? -1 : 0;
}

int neatm_morphology_svg(const neatm_morphology *m, FILE *out)
{
    if (!m || !out || neatm_morphology_check(m, NULL, 0))
        return -1;
    /* The body 100 px across in a 400 px square; cones drawn to a display length that grows
     * with range (true ranges are up to 250 body widths). */
    const double c = 200, body = 50;
    fprintf(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"400\" height=\"400\" "
                 "viewBox=\"0 0 400 400\">\n<rect width=\"400\" height=\"400\" fill=\"#fbfbf8\"/>\n");
    for (int s = 0; s < m->n_sensors; s++) {
        const neatm_sensor *ss = &m->sensors[s];
        double half = m->fov[ss->type] / 2, facing = ss->bearing + ss->orientation;
        double len = 60 + 90 * sqrt(m->range[ss->type]);
        /* The heading points up the page; positive angles turn left (counterclockwise). */
        double ax = c - body * sin(ss->bearing), ay = c - body * cos(ss->bearing);
        double x1 = ax - len * sin(facing - half), y1 = ay - len * cos(facing - half);
        double x2 = ax - len * sin(facing + half), y2 = ay - len * cos(facing + half);
        const char *color = ss->type == NEATM_SENSOR_IR ? "#d62728" : "#1f77b4";
        fprintf(out, "<path class=\"cone\" d=\"M%.1f %.1f L%.1f %.1f A%.1f %.1f 0 0 0 %.1f %.1f Z\" "
                     "fill=\"%s\" fill-opacity=\"0.25\" stroke=\"%s\"/>\n",
                ax, ay, x1, y1, len, len, x2, y2, color, color);
        fprintf(out, "<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"11\">%d</text>\n",
                ax - 8 * sin(ss->bearing), ay - 8 * cos(ss->bearing), s + 1);
    }
    fprintf(out, "<circle cx=\"%.0f\" cy=\"%.0f\" r=\"%.0f\" fill=\"#ddd\" stroke=\"#333\"/>\n",
            c, c, body);
    fprintf(out, "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"#333\" "
                 "stroke-width=\"3\"/>\n", c, c, c, c - body);
    fprintf(out, "<text x=\"6\" y=\"16\" font-family=\"sans-serif\" font-size=\"12\">%d sensors; "
                 "red IR, blue ultrasonic; heading up</text>\n</svg>\n", m->n_sensors);
    return ferror(out) ? -1 : 0;
}
