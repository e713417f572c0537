/* A picture of a world state, like the paper's Figure 1 (right). */
#include "sim_internal.h"

#include <math.h>

int neatm_world_svg(const neatm_world *w, FILE *out)
{
    if (!w || !out)
        return -1;
    const neatm_sim_def *d = &w->def;
    double px = 800.0 / (d->width > d->height ? d->width : d->height); /* pixels per unit */
    double W = d->width * px, H = d->height * px;
    /* SVG's y axis points down; the world's points up. */
#define SX(x) ((x) * px)
#define SY(y) (H - (y) * px)
    fprintf(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                 "viewBox=\"0 0 %.1f %.1f\">\n", W, H, W, H);
    fprintf(out, "<rect width=\"%.1f\" height=\"%.1f\" fill=\"#fbfbf8\" stroke=\"#333\"/>\n", W, H);
    fprintf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"#cfe8cf\"/>\n",
            SX(d->zone_x0), SY(d->zone_y1), (d->zone_x1 - d->zone_x0) * px,
            (d->zone_y1 - d->zone_y0) * px);
    for (int k = 0; k < w->n_blocks; k++) {
        const sim_block *b = &w->blocks[k];
        fprintf(out, "<rect class=\"block\" x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
                     "fill=\"%s\" stroke=\"%s\" stroke-width=\"%.1f\"/>\n",
                SX(b->x - b->half), SY(b->y + b->half), 2 * b->half * px, 2 * b->half * px,
                neatm_block_types(b->type)->colour, b->gathered ? "#2e7d32" : "#444",
                b->gathered ? 2.0 : 0.7);
    }
    double r = w->radius;
    for (int i = 0; i < w->n_robots; i++) {
        const sim_robot *rb = &w->robots[i];
        const sim_body *body = sim_body_of(w, i);
        for (int s = 0; s < body->morphology.n_sensors; s++) {
            const sim_sensor *ss = &body->sensors[s];
            cone c = sim_robot_cone(rb, ss, r);
            double R = ss->range * px;
            fprintf(out, "<path class=\"cone\" d=\"M%.2f %.2f L%.2f %.2f A%.2f %.2f 0 0 0 "
                         "%.2f %.2f "
                         "Z\" fill=\"%s\" fill-opacity=\"0.15\" stroke=\"none\"/>\n",
                    SX(c.ax), SY(c.ay), SX(c.ax) + c.e1x * R, SY(c.ay) - c.e1y * R, R, R,
                    SX(c.ax) + c.e2x * R, SY(c.ay) - c.e2y * R,
                    neatm_sensor_types(ss->type)->colour);
        }
        fprintf(out, "<circle class=\"robot\" cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"%s\"/>\n",
                SX(rb->x), SY(rb->y), r * px, w->grips[i].block >= 0 ? "#555" : "#222");
        fprintf(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#fff\" "
                     "stroke-width=\"%.2f\"/>\n",
                SX(rb->x), SY(rb->y), SX(rb->x + rb->hx * r), SY(rb->y + rb->hy * r), r * px / 3);
    }
    fprintf(out, "<text x=\"6\" y=\"16\" font-family=\"sans-serif\" font-size=\"13\">step %d, "
                 "%d of %d blocks gathered</text>\n</svg>\n",
            w->step, w->n_gathered, w->n_blocks);
#undef SX
#undef SY
    return ferror(out) ? -1 : 0;
}
