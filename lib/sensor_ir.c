/* The IR proximity sensor (docs/model.md 3.5): it reads the nearest object in its cone, a
 * bounded inverse square of its distance, or the authors' Gamma curve (sim.ir_response). */
#include "sensor_types.h"
#include "neatm/sim.h"

#include <math.h>

/* The authors' IR curve (docs/model.md 3.5): the Khepera's 0.2 m sensor read as
 * min(1, 6.64 f(x)), f the Gamma(shape 2.5, scale 2) density and x the distance in
 * millimetres scaled to that sensor's range: x = 200 d / range. */
static double ir_gamma(double d, double range)
{
    /* f(x) = x^1.5 e^(-x/2) / (Gamma(2.5) 2^2.5), Gamma(2.5) = 0.75 sqrt(pi). */
    const double norm = 0.75 * 1.7724538509055160273 * 5.6568542494923801952;
    double x = 200.0 * d / range;
    double v = 6.64 * x * sqrt(x) * exp(-0.5 * x) / norm;
    return v < 1.0 ? v : 1.0;
}

static double ir_read(const neatm_sim_def *def, double d, double range)
{
    if (def->ir_response == NEATM_IR_GAMMA)
        return ir_gamma(d, range);
    double d0 = 0.05 * range;
    if (d <= d0)
        return 1.0;
    double q = d0 / d;
    return q * q;
}

const neatm_sensor_type_info sensor_ir = {
    .name = "ir", .label = "IR", .colour = "#d62728", .colour_name = "red",
    .response = "1 within d0 = 0.05 x range, then (d0 / d)^2, 0 past the range",
    .fov_max = M_PI + 1e-9, /* pi, with room for pi written in decimal */
    .range_max = 1.0, .cone_fill = 0.35, .cone_edge = 0.9,
    .read = ir_read,
    .start = 1, .add = 0.6, .weight_sigma = 0.04,
    .source = "Table I, IV-C",
};
