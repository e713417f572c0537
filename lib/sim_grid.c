#include "sim_grid.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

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
    size_t heads = 2 * (size_t)g->nx * (size_t)g->ny;
    g->heads = neatm_xmalloc(heads * sizeof *g->heads);
    for (size_t c = 0; c < heads; c++)
        g->heads[c] = -1;
    g->robots.slot = 0;
    g->blocks.slot = 1;
}

static void free_list(grid_list *l)
{
    free(l->next);
    free(l->prev);
    free(l->cell);
    l->next = l->prev = l->cell = NULL;
    l->cap = 0;
}

void grid_free(grid *g)
{
    free(g->heads);
    g->heads = NULL;
    free_list(&g->robots);
    free_list(&g->blocks);
}

void grid_reserve(grid_list *l, int n)
{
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

/* Truncation is floor here: negative coordinates clamp to cell 0 either way. */
static int cell_index(const grid *g, double v, int n)
{
    return clamp_index((int)(v * g->inv_cell), n);
}

void grid_place(grid *g, grid_list *l, int i, double x, double y)
{
    int c = g->enabled ? cell_index(g, y, g->ny) * g->nx + cell_index(g, x, g->nx) : 0;
    if (l->cell[i] == c)
        return;
    if (l->cell[i] >= 0) { /* unlink from the old cell */
        if (l->prev[i] >= 0)
            l->next[l->prev[i]] = l->next[i];
        else
            g->heads[2 * l->cell[i] + l->slot] = l->next[i];
        if (l->next[i] >= 0)
            l->prev[l->next[i]] = l->prev[i];
    }
    int *head = &g->heads[2 * c + l->slot];
    l->cell[i] = c;
    l->prev[i] = -1;
    l->next[i] = *head;
    if (*head >= 0)
        l->prev[*head] = i;
    *head = i;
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
    int x0 = cell_index(g, x - radius, g->nx), x1 = cell_index(g, x + radius, g->nx);
    int y0 = cell_index(g, y - radius, g->ny), y1 = cell_index(g, y + radius, g->ny);
    int nr = 0, nb = 0;
    for (int cy = y0; cy <= y1; cy++) {
        const int *cell = &g->heads[2 * (cy * g->nx + x0)];
        for (int cx = x0; cx <= x1; cx++, cell += 2) {
            for (int i = cell[0]; i >= 0; i = g->robots.next[i])
                robots[nr++] = i;
            for (int k = cell[1]; k >= 0; k = g->blocks.next[k])
                blocks[nb++] = k;
        }
    }
    *n_robots = nr;
    *n_blocks = nb;
}
