/* Robot bodies (docs/model.md section 3, Sensors): the fixed Khepera III-like body, and what
 * a body costs to run (section 11). */
#include "sensor_types.h"
#include "neatm/sim.h"

#include <math.h>

neatm_morphology neatm_khepera_morphology(void)
{
    static const struct {
        neatm_sensor_type type;
        double bearing_deg;
    } layout[6] = {
        {NEATM_SENSOR_ULTRASONIC, 0},  {NEATM_SENSOR_ULTRASONIC, 90},
        {NEATM_SENSOR_ULTRASONIC, -90}, {NEATM_SENSOR_IR, 40},
        {NEATM_SENSOR_IR, -40},        {NEATM_SENSOR_IR, 180},
    };
    neatm_morphology m = {0};
    m.n_sensors = 6;
    for (int i = 0; i < 6; i++) {
        m.sensors[i].type = layout[i].type;
        m.sensors[i].bearing = layout[i].bearing_deg * M_PI / 180.0;
        m.sensors[i].orientation = 0.0;
    }
    m.fov[NEATM_SENSOR_IR] = 0.2;
    m.range[NEATM_SENSOR_IR] = 0.05;
    m.fov[NEATM_SENSOR_ULTRASONIC] = 1.22;
    m.range[NEATM_SENSOR_ULTRASONIC] = 0.1;
    return m;
}

double neatm_body_cost(const neatm_sim_def *def, const neatm_morphology *m)
{
    if (!def || !m)
        return 0.0;
    double cost = 0.0;
    for (int s = 0; s < m->n_sensors && s < NEATM_MAX_SENSORS; s++) {
        int t = (int)m->sensors[s].type;
        if (t < 0 || t >= SENSOR_TYPE_COUNT)
            continue; /* a body that fails its check costs nothing it cannot name */
        cost += def->energy_per_sensor + def->energy_per_range * m->range[t] +
                def->energy_per_fov * m->fov[t];
    }
    return cost;
}

int neatm_morphology_inputs(const neatm_morphology *m)
{
    return m ? m->n_sensors + 1 : 0;
}
