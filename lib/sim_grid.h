/* A uniform spatial hash of robots and blocks. Each cell keeps a packed array of its objects'
 * positions, updated as they move, so a query copies a few short contiguous runs and the
 * exact tests that follow never chase pointers into the object arrays. A query returns a
 * superset of the objects near a point (whole cells); every caller then tests exactly, so
 * results do not depend on the grid. Disabled, the grid is a single cell holding everything. */
#ifndef NEATM_SIM_GRID_H
#define NEATM_SIM_GRID_H

typedef struct grid_entry {
    double x, y;
    double half;          /* a block's half side; a robot's radius */
    int index;            /* the object's index in the world */
} grid_entry;

typedef struct grid_bucket {
    grid_entry *items;
    int n, cap;
} grid_bucket;

typedef struct grid_layer {
    grid_bucket *cells;   /* nx * ny */
    int *cell_of;         /* per object: its cell, or -1 */
    int *slot_of;         /* per object: its place in that cell */
    int cap;
} grid_layer;

typedef struct grid {
    int enabled;
    int nx, ny;
    double cell, inv_cell;
    grid_layer robots, blocks;
} grid;

/* cell: the query radius the grid is built for; a grid of fewer than 4 x 4 cells does not pay
 * and is left disabled. */
void grid_init(grid *g, int enabled, double width, double height, double cell);
void grid_free(grid *g);
/* File object index at (x, y), or move it there if filed. */
void grid_place(grid *g, grid_layer *l, int index, double x, double y, double half);

/* Copies the entries of every robot and block whose centre may lie within radius of (x, y)
 * into robots and blocks (room for all objects), and their counts into n_robots, n_blocks. */
void grid_query(const grid *g, double x, double y, double radius, grid_entry *robots,
                int *n_robots, grid_entry *blocks, int *n_blocks);

#endif
