#include "sim_grid.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void init_layer(grid_layer *l, int cells)
{
    memset(l, 0, sizeof *l);
    l->cells = neatm_xcalloc((size_t)cells, sizeof *l->cells);
}

void grid_init(grid *g, int enabled, double width, double height, double cell)
{
    memset(g, 0, sizeof *g);
    g->nx = g->ny = 1;
    g->cell = cell;
    if (enabled && cell > 0.0) {
        double nx = ceil(width / cell), ny = ceil(height / cell);
        if (nx >= 4 && ny >= 4 && nx * ny <= 4e6) {
            g->enabled = 1;
            g->nx = (int)nx;
            g->ny = (int)ny;
            g->inv_cell = 1.0 / cell;
        }
    }
    init_layer(&g->robots, g->nx * g->ny);
    init_layer(&g->blocks, g->nx * g->ny);
}

static void free_layer(grid_layer *l, int cells)
{
    for (int c = 0; c < cells; c++)
        free(l->cells[c].items);
    free(l->cells);
    free(l->cell_of);
    free(l->slot_of);
    memset(l, 0, sizeof *l);
}

void grid_free(grid *g)
{
    free_layer(&g->robots, g->nx * g->ny);
    free_layer(&g->blocks, g->nx * g->ny);
}

static int clamp_index(int i, int n)
{
    return i < 0 ? 0 : i >= n ? n - 1 : i;
}

/* Truncation is floor here: negative coordinates clamp to cell 0 either way. */
static int cell_index(const grid *g, double v, int n)
{
    return g->enabled ? clamp_index((int)(v * g->inv_cell), n) : 0;
}

static void reserve_objects(grid_layer *l, int index)
{
    if (index < l->cap)
        return;
    int cap = l->cap ? l->cap : 16;
    while (cap <= index)
        cap *= 2;
    l->cell_of = neatm_xrealloc(l->cell_of, (size_t)cap * sizeof *l->cell_of);
    l->slot_of = neatm_xrealloc(l->slot_of, (size_t)cap * sizeof *l->slot_of);
    for (int i = l->cap; i < cap; i++)
        l->cell_of[i] = -1;
    l->cap = cap;
}

static void bucket_remove(grid_layer *l, int cell, int slot)
{
    grid_bucket *b = &l->cells[cell];
    b->items[slot] = b->items[--b->n]; /* the last entry fills the hole */
    if (slot < b->n)
        l->slot_of[b->items[slot].index] = slot;
}

static void bucket_add(grid_layer *l, int cell, const grid_entry *e)
{
    grid_bucket *b = &l->cells[cell];
    if (b->n == b->cap) {
        b->cap = b->cap ? 2 * b->cap : 4;
        b->items = neatm_xrealloc(b->items, (size_t)b->cap * sizeof *b->items);
    }
    l->cell_of[e->index] = cell;
    l->slot_of[e->index] = b->n;
    b->items[b->n++] = *e;
}

void grid_place(grid *g, grid_layer *l, int index, double x, double y, double half)
{
    reserve_objects(l, index);
    int c = cell_index(g, y, g->ny) * g->nx + cell_index(g, x, g->nx);
    int old = l->cell_of[index];
    if (old == c) {
        grid_entry *e = &l->cells[c].items[l->slot_of[index]];
        e->x = x;
        e->y = y;
        return;
    }
    if (old >= 0)
        bucket_remove(l, old, l->slot_of[index]);
    grid_entry e = {x, y, half, index};
    bucket_add(l, c, &e);
}

static int collect(const grid *g, const grid_layer *l, int x0, int x1, int y0, int y1,
                   grid_entry *out)
{
    int n = 0;
    for (int cy = y0; cy <= y1; cy++) {
        const grid_bucket *b = &l->cells[cy * g->nx + x0];
        /* Buckets hold a few entries: a plain loop beats a call to memcpy per bucket. */
        for (int cx = x0; cx <= x1; cx++, b++)
            for (int k = 0; k < b->n; k++)
                out[n++] = b->items[k];
    }
    return n;
}

void grid_query(const grid *g, double x, double y, double radius, grid_entry *robots,
                int *n_robots, grid_entry *blocks, int *n_blocks)
{
    int x0 = cell_index(g, x - radius, g->nx), x1 = cell_index(g, x + radius, g->nx);
    int y0 = cell_index(g, y - radius, g->ny), y1 = cell_index(g, y + radius, g->ny);
    *n_robots = collect(g, &g->robots, x0, x1, y0, y1, robots);
    *n_blocks = collect(g, &g->blocks, x0, x1, y0, y1, blocks);
}
