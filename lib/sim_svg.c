/* A picture of a world state, like the paper's Figure 1 (right): a title and the step's
 * state above the arena, a legend of every colour beside it. */
#include "sim_internal.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define ARENA_PX 800.0 /* the arena's longer side */
#define HEADER 46.0    /* the title and the state line above the arena */
#define LEGEND_X 16.0  /* the legend's gap to the arena */
#define ROW 22.0
#define SWATCH 14.0
#define ZONE_COLOUR "#cfe8cf"
#define GATHERED_COLOUR "#2e7d32"
#define ROBOT_COLOUR "#222"
#define HOLDING_COLOUR "#555"

/* Text as SVG character data: a title may name any path. */
static void put_escaped(FILE *out, const char *text)
{
    for (const char *c = text; *c; c++)
        if (*c == '<')
            fputs("&lt;", out);
        else if (*c == '>')
            fputs("&gt;", out);
        else if (*c == '&')
            fputs("&amp;", out);
        else
            fputc(*c, out);
}

/* The legend's rows: a swatch (fill, and an outline colour or NULL) and its text; a row
 * without fill is a note. Built first so that the picture is sized to hold them all. */
typedef struct legend_row {
    const char *fill, *stroke;
    char text[200];
} legend_row;
#define MAX_LEGEND_ROWS (NEATM_BLOCK_TYPES + NEATM_MAX_SENSOR_TYPES * NEATM_MAX_BODIES + 8)

static legend_row *add_row(legend_row *rows, int *n, const char *fill, const char *stroke)
{
    legend_row *r = &rows[(*n)++];
    r->fill = fill;
    r->stroke = stroke;
    return r;
}

/* A robot of the paper's scale is 3 px across at 800 px an arena: drawn at least
 * MIN_ROBOT_PX in radius to be seen, and the legend says so. */
#define MIN_ROBOT_PX 4.0
static double robot_drawn_px(const neatm_world *w, double px)
{
    return fmax(w->radius * px, MIN_ROBOT_PX);
}

/* One row a block type on the floor, one a sensor type some body carries (per body for a
 * team of several), and the zone, gathered blocks and robots: what the picture shows. */
static int legend_rows(const neatm_world *w, double px, legend_row *rows)
{
    const neatm_sim_def *d = &w->def;
    int n = 0;
    snprintf(add_row(rows, &n, ZONE_COLOUR, NULL)->text, sizeof rows->text, "gathering zone");
    for (int t = 0; t < NEATM_BLOCK_TYPES; t++)
        if (d->blocks[t] > 0)
            snprintf(add_row(rows, &n, neatm_block_types(t)->colour, NULL)->text,
                     sizeof rows->text, "%d %s block%s, each needs %d robot%s", d->blocks[t],
                     neatm_block_types(t)->name, d->blocks[t] == 1 ? "" : "s",
                     d->block_needed[t], d->block_needed[t] == 1 ? "" : "s");
    snprintf(add_row(rows, &n, "#fbfbf8", GATHERED_COLOUR)->text, sizeof rows->text,
             "outline: block gathered");
    snprintf(add_row(rows, &n, ROBOT_COLOUR, NULL)->text, sizeof rows->text,
             "%d robot%s, white line the heading", d->robots, d->robots == 1 ? "" : "s");
    if (robot_drawn_px(w, px) > w->radius * px)
        snprintf(add_row(rows, &n, NULL, NULL)->text, sizeof rows->text,
                 "robots drawn %.1fx their size", robot_drawn_px(w, px) / (w->radius * px));
    if (w->n_bodies > 1)
        snprintf(add_row(rows, &n, NULL, NULL)->text, sizeof rows->text,
                 "robot r has body r mod %d", w->n_bodies);
    snprintf(add_row(rows, &n, HOLDING_COLOUR, NULL)->text, sizeof rows->text,
             "robot attached to a block");
    for (int t = 0; t < neatm_sensor_type_count(); t++)
        for (int b = 0; b < w->n_bodies; b++) {
            const neatm_morphology *m = &w->bodies[b].morphology;
            int count = 0;
            for (int s = 0; s < m->n_sensors; s++)
                count += (int)m->sensors[s].type == t;
            if (count == 0)
                continue;
            legend_row *r = add_row(rows, &n, neatm_sensor_types(t)->colour, NULL);
            int at = w->n_bodies > 1 ? snprintf(r->text, sizeof r->text, "body %d: ", b) : 0;
            snprintf(r->text + at, sizeof r->text - (size_t)at,
                     "%d %s cone%s a robot: FOV %.1f\u00b0, range %.3g", count,
                     neatm_sensor_types(t)->label, count == 1 ? "" : "s",
                     m->fov[t] * 180 / M_PI, m->range[t]);
        }
    /* Ranges are in the world's unit, which the arena's size gives. */
    snprintf(add_row(rows, &n, NULL, NULL)->text, sizeof rows->text,
             "lengths in the arena's unit: it is %g x %g", d->width, d->height);
    return n;
}

static void draw_legend(FILE *out, const legend_row *rows, int n, double x, double y)
{
    for (int i = 0; i < n; i++, y += ROW) {
        if (rows[i].fill)
            neatm_fprintf(out, "<rect class=\"swatch\" x=\"%.1f\" y=\"%.1f\" width=\"%g\" "
                               "height=\"%g\" fill=\"%s\" stroke=\"%s\" stroke-width=\"%s\"/>\n",
                          x, y, SWATCH, SWATCH, rows[i].fill,
                          rows[i].stroke ? rows[i].stroke : "#888",
                          rows[i].stroke ? "2" : "1");
        neatm_fprintf(out, "<text class=\"legend\" x=\"%.1f\" y=\"%.1f\"%s>", x + SWATCH + 8,
                      y + SWATCH - 2, rows[i].fill ? "" : " fill=\"#555\"");
        put_escaped(out, rows[i].text);
        fputs("</text>\n", out);
    }
}

/* The legend's width: its longest row at about 0.6 em a character (13 px text). */
static double legend_width(const legend_row *rows, int n)
{
    double w = 0;
    for (int i = 0; i < n; i++)
        w = fmax(w, SWATCH + 8 + 0.6 * 13 * (double)strlen(rows[i].text));
    return w;
}

/* Cones under the blocks and robots, outlined and cut at the arena's walls: filled, cones of
 * long range would hide the floor (and run over the legend). */
static void cones(const neatm_world *w, FILE *out, double px, double top, double H)
{
    fputs("<g clip-path=\"url(#arena)\">\n", out);
    for (int i = 0; i < w->n_robots; i++) {
        const sim_robot *rb = &w->robots[i];
        const sim_body *body = sim_body_of(w, i);
        for (int s = 0; s < body->morphology.n_sensors; s++) {
            const sim_sensor *ss = &body->sensors[s];
            cone c = sim_robot_cone(rb, ss, w->radius);
            double R = ss->range * px, ax = c.ax * px, ay = top + H - c.ay * px;
            neatm_fprintf(out, "<path class=\"cone\" d=\"M%.2f %.2f L%.2f %.2f A%.2f %.2f 0 0 0 "
                               "%.2f %.2f Z\" fill=\"none\" stroke=\"%s\" stroke-opacity=\"0.6\" "
                               "stroke-width=\"0.8\"/>\n",
                          ax, ay, ax + c.e1x * R, ay - c.e1y * R, R, R, ax + c.e2x * R,
                          ay - c.e2y * R, neatm_sensor_types(ss->type)->colour);
        }
    }
    fputs("</g>\n", out);
}

int neatm_world_svg_titled(const neatm_world *w, const char *title, FILE *out)
{
    if (!w || !out)
        return -1;
    const neatm_sim_def *d = &w->def;
    double px = ARENA_PX / (d->width > d->height ? d->width : d->height); /* pixels per unit */
    double W = d->width * px, H = d->height * px, top = HEADER;
    legend_row *rows = malloc(MAX_LEGEND_ROWS * sizeof *rows);
    if (!rows)
        return -1;
    int n_rows = legend_rows(w, px, rows);
    double total_w = ceil(W + LEGEND_X + legend_width(rows, n_rows));
    double total_h = top + fmax(H, n_rows * ROW) + 1;
    /* SVG's y axis points down; the world's points up. */
#define SX(x) ((x) * px)
#define SY(y) (top + H - (y) * px)
    neatm_fprintf(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                       "viewBox=\"0 0 %.1f %.1f\" font-family=\"sans-serif\" font-size=\"13\">\n"
                       "<defs><clipPath id=\"arena\"><rect x=\"0\" y=\"%.1f\" width=\"%.1f\" "
                       "height=\"%.1f\"/></clipPath></defs>\n"
                       "<rect width=\"%.1f\" height=\"%.1f\" fill=\"#fff\"/>\n",
                  total_w, total_h, total_w, total_h, top, W, H, total_w, total_h);
    if (title) {
        fputs("<text class=\"title\" x=\"0\" y=\"17\" font-size=\"16\" font-weight=\"bold\">",
              out);
        put_escaped(out, title);
        fputs("</text>\n", out);
    }
    neatm_fprintf(out, "<text class=\"state\" x=\"0\" y=\"38\">step %d of %d, %d of %d blocks "
                       "gathered</text>\n",
                  w->step, d->steps, w->n_gathered, w->n_blocks);
    neatm_fprintf(out, "<rect class=\"arena\" x=\"0\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
                       "fill=\"#fbfbf8\" stroke=\"#333\"/>\n", top, W, H);
    neatm_fprintf(out, "<rect class=\"zone\" x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
                       "fill=\"%s\"/>\n",
                  SX(d->zone_x0), SY(d->zone_y1), (d->zone_x1 - d->zone_x0) * px,
                  (d->zone_y1 - d->zone_y0) * px, ZONE_COLOUR);
    cones(w, out, px, top, H);
    for (int k = 0; k < w->n_blocks; k++) {
        const sim_block *b = &w->blocks[k];
        neatm_fprintf(out,
                      "<rect class=\"block\" x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
                           "fill=\"%s\" stroke=\"%s\" stroke-width=\"%.1f\"/>\n",
                      SX(b->x - b->half), SY(b->y + b->half), 2 * b->half * px, 2 * b->half * px,
                      neatm_block_types(b->type)->colour, b->gathered ? GATHERED_COLOUR : "#444",
                      b->gathered ? 2.0 : 0.7);
    }
    double drawn = robot_drawn_px(w, px);
    for (int i = 0; i < w->n_robots; i++) {
        const sim_robot *rb = &w->robots[i];
        neatm_fprintf(out,
                      "<circle class=\"robot\" cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"%s\"/>\n",
                      SX(rb->x), SY(rb->y), drawn,
                      w->grips[i].block >= 0 ? HOLDING_COLOUR : ROBOT_COLOUR);
        neatm_fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#fff\" "
                           "stroke-width=\"%.2f\"/>\n",
                      SX(rb->x), SY(rb->y), SX(rb->x) + rb->hx * drawn, SY(rb->y) - rb->hy * drawn,
                      drawn / 3);
    }
    draw_legend(out, rows, n_rows, W + LEGEND_X, top);
    free(rows);
    fputs("</svg>\n", out);
#undef SX
#undef SY
    return ferror(out) ? -1 : 0;
}

int neatm_world_svg(const neatm_world *w, FILE *out)
{
    return neatm_world_svg_titled(w, NULL, out);
}
