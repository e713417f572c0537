/* The sensor and block types: one row each, read by everything that lists, names, draws or
 * checks them. A new type is a row here (and its response in lib/sim_sensors.c). */
#include "neatm/sim.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

static const neatm_sensor_type_info sensor_types[NEATM_SENSOR_TYPES] = {
    [NEATM_SENSOR_IR] = {
        .name = "ir", .label = "IR", .colour = "#d62728", .colour_name = "red",
        .response = "1 within d0 = 0.05 x range, then (d0 / d)^2, 0 past the range",
        .fov_max = M_PI + 1e-9, /* pi, with room for pi written in decimal */
        .range_max = 1.0, .cone_fill = 0.35, .cone_edge = 0.9},
    [NEATM_SENSOR_ULTRASONIC] = {
        .name = "ultrasonic", .label = "ultrasonic", .colour = "#1f77b4", .colour_name = "blue",
        .response = "1 - d / range: 1 at contact, 0 at the range",
        .fov_max = M_PI + 1e-9, .range_max = 1.0, .cone_fill = 0.07, .cone_edge = 0.3},
};

static const neatm_block_type_info block_types[NEATM_BLOCK_TYPES] = {
    {"small", "#f2c14e", "yellow"},
    {"medium", "#f78154", "orange"},
    {"large", "#b33f62", "red"},
};

const neatm_sensor_type_info *neatm_sensor_types(int type)
{
    return type >= 0 && type < NEATM_SENSOR_TYPES ? &sensor_types[type] : NULL;
}

int neatm_sensor_type_named(const char *name)
{
    for (int t = 0; name && t < NEATM_SENSOR_TYPES; t++)
        if (strcmp(sensor_types[t].name, name) == 0)
            return t;
    return -1;
}

const neatm_block_type_info *neatm_block_types(int type)
{
    return type >= 0 && type < NEATM_BLOCK_TYPES ? &block_types[type] : NULL;
}
