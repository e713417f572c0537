/* Double pole balancing, the NEAT paper's section 5 benchmark (Stanley & Miikkulainen 2002),
 * in the setup it takes from Wieland (1991) and Gruau et al. (1996): a 1 kg cart on a 4.8 m
 * track with two poles hinged side by side, 1 m and 0.1 m long (half-lengths 0.5 and 0.05),
 * of 0.1 and 0.01 kg; a force of up to 10 N either way; a failure when the cart leaves the
 * track or a pole leans past 36 degrees. Physics, inputs, start state, fitness and tests
 * follow NEAT's released C++ code (experiments.cpp, CartPole, written by Faustino Gomez from
 * Wieland's equations): two fourth-order Runge-Kutta steps of 0.01 s per action, the force
 * (output - 0.5) * 20 N, inputs x / 4.8, x' / 2, theta / 0.52, theta' / 2.
 *   pole_markov     the network sees the velocities (6 inputs); fitness is the steps
 *                   balanced, solved at 100,000 steps (33 minutes of simulated time).
 *   pole_nonmarkov  it sees x, theta1 and theta2 only (3 inputs) and needs recurrent links;
 *                   Gruau's damping fitness over 1000 steps, and solved when it also balances
 *                   100,000 steps and then 200 of the 625 starts of the generalisation test.
 * See docs/results/pole/README.md for where this follows NEAT and where it does not. */
#include "task_pole.h"
#include "tasks.h"

#include <math.h>
#include <string.h>

#define GRAVITY (-9.8)         /* NEAT's sign convention: the equations take it negative */
#define MASS_CART 1.0
#define MASS_POLE_1 0.1
#define MASS_POLE_2 0.01
#define HALF_LENGTH_1 0.5
#define HALF_LENGTH_2 0.05
#define MU_P 0.000002          /* friction at the poles' hinges */
#define TRACK_HALF 2.4
#define FAILURE_ANGLE (36.0 * M_PI / 180.0)
#define START_THETA1 0.07      /* NEAT's code (4 degrees) */
#define MIN_JIGGLE 1e-6        /* keeps the damping term finite: a real run never gets near */

enum {
    MARKOV_STEPS = 100000,     /* balanced this long: solved */
    DAMPING_STEPS = 1000,      /* one non-Markov evaluation */
    JIGGLE_STEPS = 100,        /* the damping term looks at the last this many */
    LONG_STEPS = 100000,       /* the non-Markov solution's first test */
    GENERALISATION_STARTS = 625,
    GENERALISATION_STEPS = 1000,
    GENERALISATION_NEEDED = 200
};

/* One pole's share of the cart's equation: its effective force and mass (Wieland). */
static void pole_terms(double theta, double theta_dot, double mass, double half_length,
                       double *force, double *eff_mass, double *friction, double *g_sin)
{
    double ml = half_length * mass, c = cos(theta), s = sin(theta);
    *g_sin = GRAVITY * s;
    *friction = MU_P * theta_dot / ml;
    *force = ml * theta_dot * theta_dot * s + 0.75 * mass * c * (*friction + *g_sin);
    *eff_mass = mass * (1.0 - 0.75 * c * c);
}

void pole_derivatives(const double *s, double force, double *ds)
{
    double f1, m1, fr1, gs1, f2, m2, fr2, gs2;
    pole_terms(s[POLE_THETA1], s[POLE_THETA1_DOT], MASS_POLE_1, HALF_LENGTH_1, &f1, &m1, &fr1,
               &gs1);
    pole_terms(s[POLE_THETA2], s[POLE_THETA2_DOT], MASS_POLE_2, HALF_LENGTH_2, &f2, &m2, &fr2,
               &gs2);
    double x_acc = (force + f1 + f2) / (m1 + m2 + MASS_CART);
    ds[POLE_X] = s[POLE_X_DOT];
    ds[POLE_X_DOT] = x_acc;
    ds[POLE_THETA1] = s[POLE_THETA1_DOT];
    ds[POLE_THETA1_DOT] = -0.75 * (x_acc * cos(s[POLE_THETA1]) + gs1 + fr1) / HALF_LENGTH_1;
    ds[POLE_THETA2] = s[POLE_THETA2_DOT];
    ds[POLE_THETA2_DOT] = -0.75 * (x_acc * cos(s[POLE_THETA2]) + gs2 + fr2) / HALF_LENGTH_2;
}

void pole_rk4(double *s, double force)
{
    double k1[POLE_STATE], k2[POLE_STATE], k3[POLE_STATE], k4[POLE_STATE], y[POLE_STATE];
    const double h = POLE_TAU;
    pole_derivatives(s, force, k1);
    for (int i = 0; i < POLE_STATE; i++)
        y[i] = s[i] + 0.5 * h * k1[i];
    pole_derivatives(y, force, k2);
    for (int i = 0; i < POLE_STATE; i++)
        y[i] = s[i] + 0.5 * h * k2[i];
    pole_derivatives(y, force, k3);
    for (int i = 0; i < POLE_STATE; i++)
        y[i] = s[i] + h * k3[i];
    pole_derivatives(y, force, k4);
    for (int i = 0; i < POLE_STATE; i++)
        s[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

int pole_failed(const double *s)
{
    return fabs(s[POLE_X]) > TRACK_HALF || fabs(s[POLE_THETA1]) > FAILURE_ANGLE ||
           fabs(s[POLE_THETA2]) > FAILURE_ANGLE;
}

void pole_start_state(double *s)
{
    memset(s, 0, POLE_STATE * sizeof *s);
    s[POLE_THETA1] = START_THETA1;
}

void pole_generalisation_state(int k, double *s)
{
    /* Gruau et al.'s grid as NEAT's code has it: each of x, x', theta1, theta1' at 5, 25, 50,
     * 75 and 95% of its range (+-2.16 m, +-1.35 m/s, +-3.6 degrees, +-8.6 degrees/s). */
    static const double at[5] = {0.05, 0.25, 0.5, 0.75, 0.95};
    memset(s, 0, POLE_STATE * sizeof *s);
    s[POLE_X] = at[k / 125 % 5] * 4.32 - 2.16;
    s[POLE_X_DOT] = at[k / 25 % 5] * 2.70 - 1.35;
    s[POLE_THETA1] = at[k / 5 % 5] * 0.12566304 - 0.06283152;
    s[POLE_THETA1_DOT] = at[k % 5] * 0.30019504 - 0.15009752;
}

/* What the network sees: NEAT's scaling, the velocities left out without them. */
static int pole_inputs(const double *s, int velocities, double *in)
{
    if (!velocities) {
        in[0] = s[POLE_X] / 4.8;
        in[1] = s[POLE_THETA1] / 0.52;
        in[2] = s[POLE_THETA2] / 0.52;
        return 3;
    }
    in[0] = s[POLE_X] / 4.8;
    in[1] = s[POLE_X_DOT] / 2.0;
    in[2] = s[POLE_THETA1] / 0.52;
    in[3] = s[POLE_THETA1_DOT] / 2.0;
    in[4] = s[POLE_THETA2] / 0.52;
    in[5] = s[POLE_THETA2_DOT] / 2.0;
    return 6;
}

int pole_balance(neatm_network *net, int velocities, double *s, int max_steps, double *jiggle)
{
    double last[JIGGLE_STEPS];
    int steps = 0;
    for (; steps < max_steps; steps++) {
        double in[6], out;
        int n = pole_inputs(s, velocities, in);
        if (neatm_network_activate(net, in, n, &out, 1))
            break;
        double force = (out - 0.5) * 2.0 * POLE_FORCE_MAG;
        pole_rk4(s, force);
        pole_rk4(s, force);
        if (pole_failed(s))
            break;
        last[steps % JIGGLE_STEPS] = fabs(s[POLE_X]) + fabs(s[POLE_X_DOT]) +
                                     fabs(s[POLE_THETA1]) + fabs(s[POLE_THETA1_DOT]);
    }
    if (jiggle) {
        int n = steps < JIGGLE_STEPS ? steps : JIGGLE_STEPS;
        *jiggle = 0.0;
        for (int i = 0; i < n; i++)
            *jiggle += last[i];
    }
    return steps;
}

static neatm_eval evaluate_markov(void *ctx, neatm_network *net, const neatm_genome *g,
                                  neatm_trial *trial)
{
    (void)ctx;
    (void)g;
    (void)trial;
    double s[POLE_STATE];
    pole_start_state(s);
    neatm_network_reset(net);
    int steps = pole_balance(net, 1, s, MARKOV_STEPS, NULL);
    neatm_eval e;
    e.fitness = steps;
    e.score = steps;
    e.solved = steps == MARKOV_STEPS;
    return e;
}

/* How many of the 625 generalisation starts the network balances 1000 steps from, each from a
 * reset network. */
static int generalisation_score(neatm_network *net)
{
    int passed = 0;
    for (int k = 0; k < GENERALISATION_STARTS; k++) {
        double s[POLE_STATE];
        pole_generalisation_state(k, s);
        neatm_network_reset(net);
        passed += pole_balance(net, 0, s, GENERALISATION_STEPS, NULL) == GENERALISATION_STEPS;
    }
    return passed;
}

/* The solution test: 100,000 steps from the start state, then 200 of the 625 generalisation
 * starts; it returns how many starts it held (0: failed), which analysis/pole_solutions.py
 * reports. The runner tries one genome a generation on it, by neat.solution_candidate
 * (docs/model.md 6.23; NEAT's: the champion of the best species not yet tried). Any genome
 * that balances the 1000 steps would pass far sooner: docs/results/pole/README.md. */
static int nonmarkov_solution_test(const void *params, neatm_network *net,
                                   const neatm_genome *g)
{
    (void)params;
    (void)g;
    double s[POLE_STATE];
    pole_start_state(s);
    neatm_network_reset(net);
    if (pole_balance(net, 0, s, LONG_STEPS, NULL) < LONG_STEPS)
        return 0;
    int held = generalisation_score(net);
    return held >= GENERALISATION_NEEDED ? held : 0;
}

double pole_damping_fitness(int steps, double jiggle)
{
    /* Gruau et al.'s damping fitness: 0.1 f1 + 0.9 f2, f1 the fraction of the 1000 steps
     * balanced, f2 = 0.75 / (the jiggle of the last 100 steps), 0 up to 100 steps: it pays
     * for holding the cart and the long pole still, which a network can only do by
     * estimating the velocities it is not shown. */
    double f = 0.1 * steps / DAMPING_STEPS;
    if (steps > JIGGLE_STEPS)
        f += 0.9 * 0.75 / (jiggle > MIN_JIGGLE ? jiggle : MIN_JIGGLE);
    return f;
}

static neatm_eval evaluate_nonmarkov(void *ctx, neatm_network *net, const neatm_genome *g,
                                     neatm_trial *trial)
{
    (void)ctx;
    (void)g;
    (void)trial;
    double s[POLE_STATE], jiggle;
    pole_start_state(s);
    neatm_network_reset(net);
    int steps = pole_balance(net, 0, s, DAMPING_STEPS, &jiggle);
    neatm_eval e;
    e.fitness = pole_damping_fitness(steps, jiggle);
    e.score = steps;
    e.solved = 0; /* the runner's solution test decides */
    return e;
}

/* Neither task has parameters of its own: the NEAT paper fixes the cart, the poles and the
 * tests, so there is no pole section in a spec. */
const neatm_task *task_pole_markov(void)
{
    static const neatm_task task = {
        NEATM_TASK_INIT,
        .name = "pole_markov",
        .help = "double pole balancing with velocities (NEAT paper 5): 6 inputs, one output",
        .n_inputs = 6,
        .n_outputs = 1,
        .evaluate = evaluate_markov,
    };
    return &task;
}

const neatm_task *task_pole_nonmarkov(void)
{
    static const neatm_task task = {
        NEATM_TASK_INIT,
        .name = "pole_nonmarkov",
        .help = "double pole balancing without velocities (NEAT paper 5), damping fitness: "
                "3 inputs, one output; needs neat.recurrent",
        .n_inputs = 3,
        .n_outputs = 1,
        .evaluate = evaluate_nonmarkov,
        .solution_test = nonmarkov_solution_test,
    };
    return &task;
}
