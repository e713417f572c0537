/* XOR, the NEAT paper's section 4.1 benchmark: two inputs plus bias, one output. */
#include "tasks.h"

#include <math.h>

static neatm_eval evaluate_xor(void *ctx, neatm_network *net, const neatm_genome *g,
                               neatm_trial *trial)
{
    static const double in[4][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
    static const double want[4] = {0, 1, 1, 0};
    double distance = 0.0;
    int right = 0;
    (void)ctx;
    (void)g;
    (void)trial;
    for (int i = 0; i < 4; i++) {
        double out = 0.5; /* undecided, should the network not fit the task */
        neatm_network_activate(net, in[i], 2, &out, 1);
        distance += fabs(out - want[i]);
        right += (out > 0.5) == (want[i] > 0.5);
    }
    /* The NEAT paper's fitness: (4 - total distance)^2; solved when every output is on the
     * right side of 0.5. */
    neatm_eval e;
    e.fitness = (4.0 - distance) * (4.0 - distance);
    e.score = 25.0 * right;
    e.solved = right == 4;
    return e;
}

const neatm_task *task_xor(void)
{
    static const neatm_task task = {
        NEATM_TASK_INIT,
        .name = "xor",
        .help = "the NEAT paper's XOR benchmark: two inputs, one output",
        .n_inputs = 2,
        .n_outputs = 1,
        .evaluate = evaluate_xor,
    };
    return &task;
}
