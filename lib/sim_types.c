/* The block types: one row each, read by everything that lists, names, draws or checks them.
 * (The sensor types have their own table: lib/sensor_types.c.) */
#include "neatm/sim.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

static const neatm_block_type_info block_types[NEATM_BLOCK_TYPES] = {
    {"small", "#f2c14e", "yellow"},
    {"medium", "#f78154", "orange"},
    {"large", "#b33f62", "red"},
};

const neatm_block_type_info *neatm_block_types(int type)
{
    return type >= 0 && type < NEATM_BLOCK_TYPES ? &block_types[type] : NULL;
}
