/* A uniform spatial hash of robots and blocks, each filed by its centre in a per-cell linked
 * list kept current as objects move. Queries return a superset of the objects near a point
 * (whole cells); every caller then tests exactly, so results do not depend on the grid (with
 * it disabled, a query returns everything). */
#ifndef NEATM_SIM_GRID_H
#define NEATM_SIM_GRID_H

typedef struct grid_list {
    int slot;             /* which of a cell's two heads: 0 robots, 1 blocks */
    int *next, *prev;     /* per object */
    int *cell;            /* per object, or -1 when not filed */
    int cap;
} grid_list;

typedef struct grid {
    int enabled;
    int nx, ny;
    double cell, inv_cell;
    int *heads;           /* per cell, first robot then first block (or -1): one cache line */
    grid_list robots, blocks;
} grid;

/* cell: the query radius the grid is built for; a grid of fewer than 4 x 4 cells does not pay
 * and is left disabled (one cell holds everything). */
void grid_init(grid *g, int enabled, double width, double height, double cell);
void grid_free(grid *g);
void grid_reserve(grid_list *l, int n);
/* File (or refile after a move) object i of a list at (x, y). */
void grid_place(grid *g, grid_list *l, int i, double x, double y);

/* Indices of the robots and blocks whose centres may lie within radius of (x, y). With the
 * grid disabled, all of them. The counts come back in n_robots and n_blocks. */
void grid_query(const grid *g, double x, double y, double radius, int total_robots,
                int total_blocks, int *robots, int *n_robots, int *blocks, int *n_blocks);

#endif
