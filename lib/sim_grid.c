#include "sim_grid.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void grid_init(grid *g, int enabled, double width, double height, double cell)
{
    memset(g, 0, sizeof *g);
    g->cell = cell;
    if (enabled && cell > 0.0) {
        double nx = ceil(width / cell), ny = ceil(height / cell);
        if (nx >= 4 && ny >= 4 && nx * ny <= 4e6) {
            g->enabled = 1;
            g->nx = (int)nx;
            g->ny = (int)ny;
        }
    }
    if (!g->enabled) {
        g->nx = g->ny = 1;
    }
}

static void free_list(grid_list *l)
{
    free(l->head);
    free(l->next);
    free(l->prev);
    free(l->cell);
    memset(l, 0, sizeof *l);
}

void grid_free(grid *g)
{
    free_list(&g->robots);
    free_list(&g->blocks);
}

void grid_reserve(grid_list *l, int n_cells, int n)
{
    if (!l->head) {
        l->head = neatm_xmalloc((size_t)n_cells * sizeof *l->head);
        for (int c = 0; c < n_cells; c++)
            l->head[c] = -1;
    }
    if (n <= l->cap)
        return;
    int cap = l->cap ? l->cap : 16;
    while (cap < n)
        cap *= 2;
    l->next = neatm_xrealloc(l->next, (size_t)cap * sizeof *l->next);
    l->prev = neatm_xrealloc(l->prev, (size_t)cap * sizeof *l->prev);
    l->cell = neatm_xrealloc(l->cell, (size_t)cap * sizeof *l->cell);
    for (int i = l->cap; i < cap; i++)
        l->cell[i] = -1;
    l->cap = cap;
}

static int clamp_index(int i, int n)
{
    return i < 0 ? 0 : i >= n ? n - 1 : i;
}

static int cell_of(const grid *g, double x, double y)
{
    if (!g->enabled)
        return 0;
    int cx = clamp_index((int)floor(x / g->cell), g->nx);
    int cy = clamp_index((int)floor(y / g->cell), g->ny);
    return cy * g->nx + cx;
}

void grid_place(const grid *g, grid_list *l, int i, double x, double y)
{
    int c = cell_of(g, x, y);
    if (l->cell[i] == c)
        return;
    if (l->cell[i] >= 0) { /* unlink from the old cell */
        if (l->prev[i] >= 0)
            l->next[l->prev[i]] = l->next[i];
        else
            l->head[l->cell[i]] = l->next[i];
        if (l->next[i] >= 0)
            l->prev[l->next[i]] = l->prev[i];
    }
    l->cell[i] = c;
    l->prev[i] = -1;
    l->next[i] = l->head[c];
    if (l->head[c] >= 0)
        l->prev[l->head[c]] = i;
    l->head[c] = i;
}

/* Cell index range covering [v - radius, v + radius]; truncation is floor here because
 * negative values clamp to cell 0 either way. */
static void cell_span(double v, double radius, double inv, int n, int *lo, int *hi)
{
    *lo = clamp_index((int)((v - radius) * inv), n);
    *hi = clamp_index((int)((v + radius) * inv), n);
}

static int collect(const grid *g, const grid_list *l, int x0, int x1, int y0, int y1, int *out)
{
    int n = 0;
    if (!l->head)
        return 0; /* nothing filed yet */
    for (int cy = y0; cy <= y1; cy++)
        for (int cx = x0; cx <= x1; cx++)
            for (int i = l->head[cy * g->nx + cx]; i >= 0; i = l->next[i])
                out[n++] = i;
    return n;
}

void grid_query(const grid *g, double x, double y, double radius, int total_robots,
                int total_blocks, int *robots, int *n_robots, int *blocks, int *n_blocks)
{
    if (!g->enabled) {
        for (int i = 0; i < total_robots; i++)
            robots[i] = i;
        for (int i = 0; i < total_blocks; i++)
            blocks[i] = i;
        *n_robots = total_robots;
        *n_blocks = total_blocks;
        return;
    }
    int x0, x1, y0, y1;
    double inv = 1.0 / g->cell;
    cell_span(x, radius, inv, g->nx, &x0, &x1);
    cell_span(y, radius, inv, g->ny, &y0, &y1);
    *n_robots = collect(g, &g->robots, x0, x1, y0, y1, robots);
    *n_blocks = collect(g, &g->blocks, x0, x1, y0, y1, blocks);
}
