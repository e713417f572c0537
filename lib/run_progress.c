#include "run_progress.h"

#include <math.h>
#include <string.h>

/* The sum of the body's columns of the best genome's count of each sensor type
 * (best_ir_sensors, best_ultrasonic_sensors, ...: lib/run_results.c). */
static int best_sensors(const generation_row *row, const run_columns *cols, int has_body)
{
    if (!has_body || cols->n_body == 0)
        return -1;
    double n = 0;
    for (int k = 0; k < cols->n_body; k++) {
        const char *name = cols->column[k].name;
        size_t len = strlen(name);
        if (!strncmp(name, "best_", 5) && len > 8 && !strcmp(name + len - 8, "_sensors"))
            n += row->extra[k];
    }
    return (int)n;
}

void run_progress_of_row(neatm_progress *p, const generation_row *row, const run_columns *cols,
                         int has_body)
{
    p->mean_fitness = row->mean_fitness;
    p->species = row->species;
    p->best_hidden = row->best_hidden;
    p->mean_hidden = row->mean_hidden;
    p->best_sensors = best_sensors(row, cols, has_body);
    p->generation_seconds = row->generation_seconds;
}

void run_progress_of_species(neatm_progress *p, const generation_row *row,
                             const neatm_species_stats *species, int n)
{
    p->min_fitness = INFINITY;
    p->max_fitness = -INFINITY;
    for (int s = 0; s < n; s++) {
        p->min_fitness = fmin(p->min_fitness, species[s].min_fitness);
        p->max_fitness = fmax(p->max_fitness, species[s].max_fitness);
    }
    p->median_fitness = row->median_fitness;
    p->n_species_stats = n;
    p->species_stats = species;
}
