/* The sensor types' table (lib/sensor_types.c), inside the library: the types beyond the
 * paper's two, one line each, so that the table, their spec keys (task_gathering.c) and their
 * indices all follow from that line. */
#ifndef NEATM_SENSOR_TYPES_H
#define NEATM_SENSOR_TYPES_H

#include "neatm/body.h"

/* X(NAME): a type whose file (lib/sensor_NAME.c) defines its row, sensor_NAME. Its index is
 * its place here, after the paper's IR and ultrasonic. */
#define SENSOR_TYPES_BEYOND_PAPER(X) X(light)

#define SENSOR_ROW_DECLARE(name) extern const neatm_sensor_type_info sensor_##name;
extern const neatm_sensor_type_info sensor_ir;
extern const neatm_sensor_type_info sensor_ultrasonic;
SENSOR_TYPES_BEYOND_PAPER(SENSOR_ROW_DECLARE)

#define SENSOR_INDEX(name) SENSOR_INDEX_##name,
enum sensor_index {
    SENSOR_INDEX_ir = NEATM_SENSOR_IR,
    SENSOR_INDEX_ultrasonic = NEATM_SENSOR_ULTRASONIC,
    SENSOR_TYPES_BEYOND_PAPER(SENSOR_INDEX)
    SENSOR_TYPE_COUNT
};

/* The rows by index (neatm_sensor_types without its bounds check, for the sensing loop). */
extern const neatm_sensor_type_info *const sensor_rows[SENSOR_TYPE_COUNT];

#endif
