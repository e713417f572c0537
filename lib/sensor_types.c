/* The sensor types, one row each (each row in its own file, lib/sensor_NAME.c), read by
 * everything that lists, names, draws, checks or bills them. */
#include "sensor_types.h"

#include <string.h>

/* The per-type arrays of the public structs have room for every row. */
typedef char sensor_types_fit[SENSOR_TYPE_COUNT <= NEATM_MAX_SENSOR_TYPES ? 1 : -1];

#define SENSOR_ROW(name) &sensor_##name,
const neatm_sensor_type_info *const sensor_rows[SENSOR_TYPE_COUNT] = {
    &sensor_ir, &sensor_ultrasonic, SENSOR_TYPES_BEYOND_PAPER(SENSOR_ROW)};

int neatm_sensor_type_count(void)
{
    return SENSOR_TYPE_COUNT;
}

const neatm_sensor_type_info *neatm_sensor_types(int type)
{
    return type >= 0 && type < SENSOR_TYPE_COUNT ? sensor_rows[type] : NULL;
}

int neatm_sensor_type_named(const char *name)
{
    for (int t = 0; name && t < SENSOR_TYPE_COUNT; t++)
        if (strcmp(sensor_rows[t]->name, name) == 0)
            return t;
    return -1;
}
