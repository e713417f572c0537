/* A genome in words, as Graphviz, and its body as a picture (paper Figure 1, left). */
#include "genome_internal.h"
#include "neatm/neatm.h"
#include "neatm/genome.h"
#include "neatm/sim.h"
#include "util.h"

#include <math.h>
#include <string.h>

static const char *type_name(int type)
{
    return neatm_sensor_types(type)->label;
}

/* The paper's two types always (as every description so far), a later one when the genome
 * has it: a sensor, or a FOV and range drawn. */
static int type_shown(const neatm_genome *g, int t)
{
    int has = t < NEATM_PAPER_SENSOR_TYPES || g->body.fov[t] != 0.0 || g->body.range[t] != 0.0;
    for (int s = 0; s < g->body.n_sensors && !has; s++)
        has = (int)g->body.sensors[s].type == t;
    return has;
}

/* Enabled links leaving node id: a sensor with none is read but changes nothing. */
static int enabled_links_from(const neatm_genome *g, int id)
{
    int n = 0;
    for (int c = 0; c < g->n_conns; c++)
        n += g->src[c] == id && g->enabled[c];
    return n;
}

int neatm_genome_describe(const neatm_genome *g, FILE *out)
{
    int inputs = neatm_genome_count_nodes(g, NEATM_NODE_INPUT);
    neatm_fprintf(out, "fitness %.6g, task performance %.4g%s\n", g->fitness, g->score,
            g->solved ? ", solved" : "");
    neatm_fprintf(out, "network: %d inputs, %d hidden, %d outputs; %d connections (%d enabled)\n",
            inputs, neatm_genome_count_nodes(g, NEATM_NODE_HIDDEN),
            neatm_genome_count_nodes(g, NEATM_NODE_OUTPUT), g->n_conns,
            neatm_genome_count_enabled(g));
    if (g->body.n_sensors > 0) {
        neatm_fprintf(out, "body: ");
        int shown[NEATM_MAX_SENSOR_TYPES], n_shown = 0;
        for (int t = 0; t < neatm_sensor_type_count(); t++)
            if (type_shown(g, t))
                shown[n_shown++] = t;
        for (int k = 0; k < n_shown; k++) {
            int n = 0;
            for (int s = 0; s < g->body.n_sensors; s++)
                n += (int)g->body.sensors[s].type == shown[k];
            neatm_fprintf(out, "%s%d %s", k == 0 ? "" : k + 1 < n_shown ? ", " : " and ", n,
                    type_name(shown[k]));
        }
        int unlinked = 0;
        for (int s = 0; s < g->body.n_sensors; s++)
            unlinked += enabled_links_from(g, g->sensor_genes[s].node) == 0;
        neatm_fprintf(out, " sensors, plus the ground sensor (node 1)");
        if (unlinked)
            neatm_fprintf(out, "; %d of them with no enabled link: the network ignores %s",
                          unlinked,
                          unlinked == 1 ? "it" : "them");
        neatm_fprintf(out, "\n");
        for (int t = 0; t < neatm_sensor_type_count(); t++)
            if (type_shown(g, t))
                neatm_fprintf(out, "  %s: FOV %.4g rad (%.1f deg), range %.4g\n", type_name(t),
                        g->body.fov[t], g->body.fov[t] * 180 / M_PI, g->body.range[t]);
        for (int s = 0; s < g->body.n_sensors; s++) {
            const neatm_sensor *sensor = &g->body.sensors[s];
            const neatm_sensor_gene *sg = &g->sensor_genes[s];
            neatm_fprintf(out, "  sensor %d (gene %d, node %d): %s at bearing %.4g rad (%.1f deg), "
                         "facing %.4g rad from the normal%s\n",
                    s + 1, sg->id, sg->node, type_name((int)sensor->type), sensor->bearing,
                    sensor->bearing * 180 / M_PI, sensor->orientation,
                    enabled_links_from(g, sg->node) ? "" : "; unlinked");
        }
    }
    neatm_fprintf(out, "connections:\n");
    for (int c = 0; c < g->n_conns; c++)
        neatm_fprintf(out, "  %d -> %d  weight %+.4f%s%s (innovation %lld)\n", g->src[c], g->dst[c],
                      g->weight[c], g->enabled[c] ? "" : "  disabled",
                      g->frozen[c] ? "  fixed" : "",
                      (long long)g->innov[c]);
    return ferror(out) ? -1 : 0;
}

/* A gathering genome's two outputs drive the left and right wheels, in node order (the
 * simulator's o1 and o2). */
static const char *wheel_name(const neatm_genome *g, int k)
{
    if (g->body.n_sensors == 0 || neatm_genome_count_nodes(g, NEATM_NODE_OUTPUT) != 2)
        return NULL;
    for (int before = 0; before < k; before++)
        if (g->node_kind[before] == NEATM_NODE_OUTPUT)
            return "right wheel";
    return "left wheel";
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
        if (g->body.n_sensors > 0 && id == 1)
            snprintf(buf, size, "ground");
        for (int s = 0; s < g->body.n_sensors; s++)
            if (g->sensor_genes[s].node == id)
                snprintf(buf, size, "%s %.0f deg", type_name(g->body.sensors[s].type),
                         g->body.sensors[s].bearing * 180 / M_PI);
        break;
    case NEATM_NODE_OUTPUT:
        if (wheel_name(g, k))
            snprintf(buf, size, "%s", wheel_name(g, k));
        else
            snprintf(buf, size, "out %d", id);
        break;
    default:
        snprintf(buf, size, "h %d", id);
    }
    return buf;
}

/* Graphviz ranks are subgraphs: { rank=source; n0; n1; }. */
static void write_rank(const neatm_genome *g, const char *rank, int bias_and_inputs, FILE *out)
{
    neatm_fprintf(out, "  { rank=%s;", rank);
    for (int k = 0; k < g->n_nodes; k++) {
        int kind = g->node_kind[k];
        int in = kind == NEATM_NODE_BIAS || kind == NEATM_NODE_INPUT;
        if (bias_and_inputs ? in : kind == NEATM_NODE_OUTPUT)
            neatm_fprintf(out, " n%d;", g->node_id[k]);
    }
    neatm_fprintf(out, " }\n");
}

int neatm_genome_dot(const neatm_genome *g, FILE *out)
{
    char label[64];
    double heaviest = 0;
    for (int c = 0; c < g->n_conns; c++)
        heaviest = fmax(heaviest, fabs(g->weight[c]));
    neatm_fprintf(out, "digraph genome {\n  rankdir=LR;\n  fontname=\"sans-serif\";\n"
                       "  label=\"blue: positive weight, red: negative, grey dashed: disabled; "
                       "line width: |weight|\";\n  labelloc=b;\n"
                       "  node [fontname=\"sans-serif\"];\n"
                       "  edge [fontname=\"sans-serif\", fontsize=10];\n");
    write_rank(g, "source", 1, out);
    write_rank(g, "sink", 0, out);
    for (int k = 0; k < g->n_nodes; k++)
        neatm_fprintf(out, "  n%d [label=\"%s\", shape=%s];\n", g->node_id[k],
                      node_label(g, k, label, sizeof label),
                      g->node_kind[k] == NEATM_NODE_HIDDEN ? "circle" : "box");
    for (int c = 0; c < g->n_conns; c++) {
        const char *color = !g->enabled[c]      ? "#aaaaaa"
                            : g->weight[c] >= 0 ? "#1f77b4"
                                                : "#d62728";
        double width = 0.5 + 2.5 * (heaviest > 0 ? fabs(g->weight[c]) / heaviest : 0);
        neatm_fprintf(out, "  n%d -> n%d [label=\"%.2f\", color=\"%s\", fontcolor=\"%s\", "
                           "penwidth=%.2f%s];\n",
                      g->src[c], g->dst[c], g->weight[c], color, color, width,
                      g->enabled[c] ? "" : ", style=dashed");
    }
    neatm_fprintf(out, "}\n");
    return ferror(out) ? -1 : 0;
}

/* The body's picture: the body a fixed 100 px across, heading up the page, and its cones to
 * a linear scale (the longest 200 px long), since true ranges are up to 250 body widths. */
#define BODY_RADIUS 50.0
#define LONGEST_CONE 200.0
#define MARGIN 8.0
#define FONT 12.0
#define LINE 16.0
#define SVG_CONE_SAMPLES 32

typedef struct svg_box {
    double x0, y0, x1, y1;
} svg_box;

static void box_grow(svg_box *b, double x, double y)
{
    b->x0 = fmin(b->x0, x);
    b->y0 = fmin(b->y0, y);
    b->x1 = fmax(b->x1, x);
    b->y1 = fmax(b->y1, y);
}

/* Page directions for an angle from the heading: the heading points up the page and positive
 * angles turn left (counterclockwise), as in the world. */
static double page_x(double angle)
{
    return -sin(angle);
}

static double page_y(double angle)
{
    return -cos(angle);
}

/* Where a cone's apex is, relative to the body's centre. */
static void cone_apex(const neatm_sensor *s, double *ax, double *ay)
{
    *ax = BODY_RADIUS * page_x(s->bearing);
    *ay = BODY_RADIUS * page_y(s->bearing);
}

/* The body, every cone (its arc sampled, for its bulge) and the sensor numbers. */
static svg_box drawing_box(const neatm_morphology *m, double px_per_unit)
{
    svg_box b = {-BODY_RADIUS, -BODY_RADIUS, BODY_RADIUS, BODY_RADIUS};
    for (int s = 0; s < m->n_sensors; s++) {
        const neatm_sensor *ss = &m->sensors[s];
        double ax, ay, len = m->range[ss->type] * px_per_unit, fov = m->fov[ss->type];
        cone_apex(ss, &ax, &ay);
        for (int k = 0; k <= SVG_CONE_SAMPLES; k++) {
            double a = ss->bearing + ss->orientation - fov / 2 + fov * k / SVG_CONE_SAMPLES;
            box_grow(&b, ax + len * page_x(a), ay + len * page_y(a));
        }
    }
    return b;
}

/* A bar of 1, 2 or 5 times a power of ten, at most 150 px long at this scale. */
static double scale_bar_value(double px_per_unit)
{
    double v = pow(10, floor(log10(150 / px_per_unit)));
    return 5 * v * px_per_unit <= 150 ? 5 * v : 2 * v * px_per_unit <= 150 ? 2 * v : v;
}

static int types_in_use(const neatm_morphology *m, int in_use[NEATM_MAX_SENSOR_TYPES])
{
    int n = 0;
    for (int t = 0; t < neatm_sensor_type_count(); t++)
        in_use[t] = 0;
    for (int s = 0; s < m->n_sensors; s++)
        in_use[m->sensors[s].type] = 1;
    for (int t = 0; t < neatm_sensor_type_count(); t++)
        n += in_use[t];
    return n;
}

static const char *type_color(int type)
{
    return neatm_sensor_types(type)->colour;
}

/* The caption on top: what is drawn, one line per sensor type in its colour, the scale. */
typedef struct caption {
    int n;
    char text[2 + NEATM_MAX_SENSOR_TYPES][160];
    const char *color[2 + NEATM_MAX_SENSOR_TYPES];
} caption;

static caption body_caption(const neatm_morphology *m, const int in_use[NEATM_MAX_SENSOR_TYPES],
                           double bar)
{
    caption c = {0, {{0}}, {0}};
    snprintf(c.text[c.n], sizeof c.text[0], "%d sensor%s; heading up; body not to scale",
             m->n_sensors, m->n_sensors == 1 ? "" : "s");
    c.color[c.n++] = "#222";
    for (int t = 0; t < neatm_sensor_type_count(); t++)
        if (in_use[t]) {
            snprintf(c.text[c.n], sizeof c.text[0], "%s: FOV %.1f\u00b0 (%.3g rad), range %.3g",
                     type_name(t), m->fov[t] * 180 / M_PI, m->fov[t], m->range[t]);
            c.color[c.n++] = type_color(t);
        }
    if (bar > 0) {
        snprintf(c.text[c.n], sizeof c.text[0], "scale: the bar is %g of the arena's side", bar);
        c.color[c.n++] = "#222";
    }
    return c;
}

/* Where each sensor's number goes, relative to the body's centre: just inside the rim at its
 * bearing, or, where an earlier number or the heading bar is already there (sensors at
 * nearly one bearing, or straight ahead), the nearest free point of a grid over the body's
 * face, so numbers never overlap and each stays as near its sensor as it can. Numbers are
 * 7 px wide (one digit) to 13 px (two) and 11 px high: LABEL_GAP apart they do not touch.
 * The order is fixed, so the picture is the same every time. */
#define LABEL_GAP 14.0
#define LABEL_GRID 4.0
static int label_free(const double *x, const double *y, int placed, double px, double py)
{
    /* The heading bar: 3 px wide from the centre up to the rim. */
    if (fabs(px) < 9.0 && py < 6.0)
        return 0;
    for (int k = 0; k < placed; k++)
        if (hypot(px - x[k], py - y[k]) < LABEL_GAP)
            return 0;
    return 1;
}

static void place_labels(const neatm_morphology *m, double *x, double *y)
{
    const double face = 0.85 * BODY_RADIUS; /* inside the rim line */
    const int cells = (int)(face / LABEL_GRID);
    for (int s = 0; s < m->n_sensors; s++) {
        double want_x = 0.8 * BODY_RADIUS * page_x(m->sensors[s].bearing);
        double want_y = 0.8 * BODY_RADIUS * page_y(m->sensors[s].bearing);
        x[s] = want_x;
        y[s] = want_y;
        if (label_free(x, y, s, want_x, want_y))
            continue;
        double best = INFINITY;
        for (int i = -cells; i <= cells; i++)
            for (int j = -cells; j <= cells; j++) {
                double px = i * LABEL_GRID, py = j * LABEL_GRID;
                double d = hypot(px - want_x, py - want_y);
                if (hypot(px, py) <= face && d < best && label_free(x, y, s, px, py)) {
                    best = d;
                    x[s] = px;
                    y[s] = py;
                }
            }
    }
}

int neatm_morphology_svg(const neatm_morphology *m, FILE *out)
{
    if (!m || !out || neatm_morphology_check(m, NULL))
        return -1;
    int in_use[NEATM_MAX_SENSOR_TYPES];
    types_in_use(m, in_use);
    double longest = 0;
    for (int t = 0; t < neatm_sensor_type_count(); t++)
        if (in_use[t])
            longest = fmax(longest, m->range[t]);
    double px_per_unit = longest > 0 ? LONGEST_CONE / longest : 1;
    double bar = longest > 0 ? scale_bar_value(px_per_unit) : 0; /* no cones, no scale */
    caption cap = body_caption(m, in_use, bar);
    double text_width = 0; /* estimated at 0.6 em a character */
    for (int i = 0; i < cap.n; i++)
        text_width = fmax(text_width, 0.6 * FONT * (double)strlen(cap.text[i]));
    /* Cropped: the caption, the bar under it, the drawing's own box under that. */
    double bar_y = MARGIN + cap.n * LINE + 4, top = bar_y + 10;
    svg_box b = drawing_box(m, px_per_unit);
    double width = ceil(fmax(b.x1 - b.x0, fmax(text_width, bar * px_per_unit)) + 2 * MARGIN);
    double height = ceil(top + (b.y1 - b.y0) + MARGIN);
    double cx = MARGIN - b.x0, cy = top - b.y0; /* the body's centre on the page */
    neatm_fprintf(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                       "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"%g\">\n"
                       "<rect width=\"%.0f\" height=\"%.0f\" fill=\"#fbfbf8\"/>\n",
                  width, height, width, height, FONT, width, height);
    for (int i = 0; i < cap.n; i++)
        neatm_fprintf(out, "<text x=\"%.0f\" y=\"%.0f\" fill=\"%s\">%s</text>\n", MARGIN,
                      MARGIN + (i + 1) * LINE - 4, cap.color[i], cap.text[i]);
    if (bar > 0)
        neatm_fprintf(out,
                      "<line class=\"scale-bar\" x1=\"%.2f\" y1=\"%.1f\" x2=\"%.2f\" y2=\"%.1f\" "
                           "stroke=\"#333\" stroke-width=\"3\"/>\n",
                      MARGIN, bar_y, MARGIN + bar * px_per_unit, bar_y);
    for (int s = 0; s < m->n_sensors; s++) {
        const neatm_sensor *ss = &m->sensors[s];
        double half = m->fov[ss->type] / 2, facing = ss->bearing + ss->orientation;
        double len = m->range[ss->type] * px_per_unit, ax, ay;
        cone_apex(ss, &ax, &ay);
        ax += cx;
        ay += cy;
        neatm_fprintf(out, "<path class=\"cone\" "
                           "d=\"M%.2f %.2f L%.2f %.2f A%.2f %.2f 0 0 0 %.2f %.2f Z\" "
                           "fill=\"%s\" fill-opacity=\"0.25\" stroke=\"%s\"/>\n",
                      ax, ay, ax + len * page_x(facing - half), ay + len * page_y(facing - half),
                      len,
                      len, ax + len * page_x(facing + half), ay + len * page_y(facing + half),
                      type_color(ss->type), type_color(ss->type));
    }
    neatm_fprintf(out,
                  "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.0f\" fill=\"#ddd\" stroke=\"#333\"/>\n",
                  cx, cy, BODY_RADIUS);
    neatm_fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#333\" "
                       "stroke-width=\"3\"/>\n", cx, cy, cx, cy - BODY_RADIUS);
    /* The sensors' numbers (as `inspect` lists them) over the body, each near its sensor. */
    double label_x[NEATM_MAX_SENSORS], label_y[NEATM_MAX_SENSORS];
    place_labels(m, label_x, label_y);
    for (int s = 0; s < m->n_sensors; s++)
        neatm_fprintf(out, "<text class=\"sensor-number\" x=\"%.1f\" y=\"%.1f\" font-size=\"11\" "
                           "text-anchor=\"middle\" dominant-baseline=\"middle\">%d</text>\n",
                      cx + label_x[s], cy + label_y[s], s + 1);
    neatm_fprintf(out, "</svg>\n");
    return ferror(out) ? -1 : 0;
}
