/* A genome's controller as one dependency-free C99 file, for a real robot's firmware: the
 * network flattened into straight-line code, the body's sensor layout as constants. The code
 * computes what neatm_network_activate computes, in the same order of the same operations,
 * so it gives the library's outputs bit for bit (weights written as hexadecimal floats). */
#include "genome_internal.h"
#include "neatm/neatm.h"
#include "util.h"

#include <math.h>
#include <stdio.h>

/* The gathering task's input order: the ground sensor is the network's first input (node 1),
 * then the cone sensors in body order (docs/model.md 3.1); the simulator hands a controller
 * the cone sensors first and the ground sensor last, as the exported function takes them. */
static void write_body(const neatm_genome *g, FILE *out)
{
    neatm_morphology m = neatm_genome_morphology(g);
    neatm_fprintf(out, "/* The body: %d cone sensor%s, then the ground sensor (1 inside the "
                       "gathering zone,\n"
                       " * else 0). Angles in radians from the heading, counter-clockwise; ranges in the\n"
                       " * arena's side (the unit square). What each reads (docs/model.md 3):\n"
                       " * ultrasonic 1 - d / range, IR the spec's ir_response, 0 with nothing in range.",
                  m.n_sensors, m.n_sensors == 1 ? "" : "s");
    /* A later type says what it reads from its row (lib/sensor_*.c). */
    int listed[NEATM_MAX_SENSOR_TYPES] = {0};
    for (int s = 0; s < m.n_sensors; s++) {
        int t = (int)m.sensors[s].type;
        if (t >= NEATM_PAPER_SENSOR_TYPES && !listed[t]++)
            neatm_fprintf(out, "\n * %s: %s.", neatm_sensor_types(t)->name,
                          neatm_sensor_types(t)->response);
    }
    neatm_fprintf(out, " */\n");
    neatm_fprintf(out, "#define NEATM_CONTROLLER_SENSORS %d\n", m.n_sensors);
    neatm_fprintf(out, "#define NEATM_CONTROLLER_READINGS %d /* the sensors, then the ground "
                       "sensor */\n\n",
                  m.n_sensors + 1);
    /* Not static: firmware that reads the layout links to it, and no compiler warns of it. */
    neatm_fprintf(out, "struct neatm_controller_sensor {\n    const char *type;\n"
                       "    double bearing, orientation, fov, range;\n};\n"
                       "const struct neatm_controller_sensor neatm_controller_body[%d] = {\n",
                  m.n_sensors > 0 ? m.n_sensors : 1);
    for (int s = 0; s < m.n_sensors; s++) {
        const neatm_sensor *in = &m.sensors[s];
        neatm_fprintf(out, "    {\"%s\", %.17g, %.17g, %.17g, %.17g}, /* reading %d */\n",
                      neatm_sensor_types(in->type)->name, in->bearing, in->orientation,
                      m.fov[in->type], m.range[in->type], s);
    }
    if (m.n_sensors == 0)
        neatm_fprintf(out, "    {\"none\", 0, 0, 0, 0},\n");
    neatm_fprintf(out, "};\n\n");
}

int neatm_export_c(const neatm_genome *g, double slope, const char *source, FILE *out,
                   neatm_status *status)
{
    if (!g || !out)
        return neatm_error(status, "no genome or no file to export to");
    if (g->body.n_sensors == 0)
        return neatm_error(status, "it has no body: export is for gathering genomes");
    if (neatm_genome_check(g, 0, 2, status))
        return -1;
    neatm_network *net = neatm_network_compile(g, slope);
    neatm_fprintf(out, "/* A neatm controller (neatm %s)%s%s.\n"
                       " * The network of a genome evolved for the gathering task, as one C99 function\n"
                       " * with no dependency but <math.h>'s exp.\n"
                       " * It gives the outputs libneatm's neatm_network_activate gives, bit for bit,\n"
                       " * when compiled without fused multiply-add (ISO C modes: gcc -std=c99 is so).\n"
                       " * Call neatm_controller once a control step with the sensor readings; drive the\n"
                       " * left and right wheels at max_speed * (2 * outputs[k] - 1) (docs/model.md 2.3). */\n",
                  NEATM_VERSION, source ? ", from " : "", source ? source : "");
    neatm_fprintf(out, "#include <math.h>\n\n");
    write_body(g, out);
    neatm_fprintf(out, "/* readings[0 .. NEATM_CONTROLLER_SENSORS - 1]: the cone sensors in the "
                       "order above;\n"
                       " * readings[NEATM_CONTROLLER_SENSORS]: the ground sensor. outputs[0], outputs[1]:\n"
                       " * the left and right wheel commands, in (0, 1). */\n");
    neatm_fprintf(out, "void neatm_controller(const double readings[NEATM_CONTROLLER_READINGS],\n"
                       "                      double outputs[2])\n{\n");
    /* Value slots as the compiled network has them: 0 the bias, 1 .. n_inputs the inputs,
     * then every computed node in evaluation order. */
    neatm_fprintf(out, "    double v[%d];\n", net->n_slots);
    neatm_fprintf(out, "    v[0] = 1.0; /* the bias */\n");
    neatm_fprintf(out, "    v[1] = readings[NEATM_CONTROLLER_SENSORS]; /* the ground sensor */\n");
    for (int i = 1; i < net->n_inputs; i++)
        neatm_fprintf(out, "    v[%d] = readings[%d];\n", 1 + i, i - 1);
    int base = 1 + net->n_inputs;
    for (int k = 0; k < net->n_computed; k++) {
        neatm_fprintf(out, "    {\n        double sum = 0.0;\n");
        for (int j = net->first_in[k]; j < net->first_in[k + 1]; j++)
            neatm_fprintf(out, "        sum += v[%d] * %a;\n", net->in_slot[j], net->in_weight[j]);
        neatm_fprintf(out, "        v[%d] = 1.0 / (1.0 + exp(-%a * sum));\n    }\n", base + k,
                      net->slope);
    }
    for (int o = 0; o < net->n_outputs; o++) {
        if (net->output_slot[o] >= 0)
            neatm_fprintf(out, "    outputs[%d] = v[%d];\n", o, net->output_slot[o]);
        else
            neatm_fprintf(out, "    outputs[%d] = 0.5;\n", o);
    }
    neatm_fprintf(out, "}\n");
    neatm_network_destroy(net);
    return ferror(out) ? neatm_error(status, "a write error") : 0;
}
