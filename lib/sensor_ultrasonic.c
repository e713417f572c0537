/* The ultrasonic sensor (docs/model.md 3): it reads the nearest object in its cone, linearly
 * in its distance. */
#include "sensor_types.h"
#include "neatm/sim.h"

#include <math.h>

static double ultrasonic_read(const neatm_sim_def *def, double d, double range)
{
    (void)def;
    return 1.0 - d / range;
}

const neatm_sensor_type_info sensor_ultrasonic = {
    .name = "ultrasonic", .label = "ultrasonic", .colour = "#1f77b4", .colour_name = "blue",
    .response = "1 - d / range: 1 at contact, 0 at the range",
    .fov_max = M_PI + 1e-9, .range_max = 1.0, .cone_fill = 0.07, .cone_edge = 0.3,
    .read = ultrasonic_read,
    .start = 1, .add = 0.4, .weight_sigma = 0.2,
    .source = "Table I, IV-C",
};
