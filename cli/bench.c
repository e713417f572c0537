/* neatm bench: simulator and network throughput, printed as JSON. Uses only the public API. */
#include "bench.h"

#include <neatm/neatm.h>

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A controller network fully connected with random weights, as a start genome would be. */
static neatm_network *random_network(int n_inputs, uint64_t seed)
{
    neatm_rng rng = neatm_rng_seeded(seed);
    neatm_genome *g = neatm_genome_create();
    neatm_genome_add_node(g, 0, NEATM_NODE_BIAS);
    for (int i = 1; i <= n_inputs; i++)
        neatm_genome_add_node(g, i, NEATM_NODE_INPUT);
    int64_t innov = 0;
    for (int o = 0; o < 2; o++) {
        int out = n_inputs + 1 + o;
        neatm_genome_add_node(g, out, NEATM_NODE_OUTPUT);
        neatm_genome_add_conn(g, innov++, 0, out, -1.0, 1, 1);
        for (int i = 1; i <= n_inputs; i++)
            neatm_genome_add_conn(g, innov++, i, out, 2.0 * neatm_rng_uniform(&rng) - 1.0, 1, 0);
    }
    neatm_network *net = neatm_network_compile(g, 4.9);
    neatm_genome_destroy(g);
    return net;
}

static void network_controller(void *ctx, int robot, const double *sensors, int n, double *out)
{
    (void)robot;
    (void)n;
    neatm_network_activate(ctx, sensors, out);
}

#define NETWORK_SEED 7
#define FIRST_LAYOUT 1000

typedef struct bench_case {
    const char *name;
    neatm_sim_def def;
    neatm_morphology morphology;
} bench_case;

static neatm_morphology largest_morphology(void)
{
    neatm_morphology m;
    m.n_sensors = 10;
    for (int s = 0; s < 10; s++) {
        m.sensors[s].type = s % 2 ? NEATM_SENSOR_ULTRASONIC : NEATM_SENSOR_IR;
        m.sensors[s].bearing = -M_PI + (s + 0.5) * (2 * M_PI / 10);
        m.sensors[s].orientation = 0.0;
    }
    m.fov[0] = m.fov[1] = M_PI;
    m.range[0] = m.range[1] = 1.0;
    return m;
}

static int make_cases(bench_case *cases, int steps)
{
    neatm_sim_def env1 = neatm_default_sim_def();
    env1.steps = steps;
    cases[0].name = "env1_fixed";
    cases[0].def = env1;
    cases[0].morphology = neatm_khepera_morphology();
    cases[1].name = "env1_largest";
    cases[1].def = env1;
    cases[1].morphology = largest_morphology();
    /* The paper's density a hundred times over: ten times the side, zone and counts scaled. */
    neatm_sim_def swarm = env1;
    swarm.width = swarm.height = 10.0;
    swarm.zone_x0 = 2.5;
    swarm.zone_x1 = 7.5;
    swarm.zone_y1 = 1.0;
    swarm.robots = 2000;
    swarm.blocks[0] = 0;
    swarm.blocks[1] = 500;
    swarm.blocks[2] = 1000;
    cases[2].name = "swarm_2000";
    cases[2].def = swarm;
    cases[2].morphology = neatm_khepera_morphology();
    return 3;
}

/* One whole lifetime; returns robot-steps, or -1 if the world could not be made. */
static double lifetime(const bench_case *c, uint64_t seed)
{
    char err[200];
    neatm_world *w = neatm_world_create(&c->def, &c->morphology, seed, err, sizeof err);
    if (!w) {
        fprintf(stderr, "neatm bench: %s: %s\n", c->name, err);
        return -1.0;
    }
    /* One random network for every case and lifetime, so that cases differ only in their
     * world: the same controller behaves alike, and costs compare. */
    neatm_network *net = random_network(neatm_morphology_inputs(&c->morphology), NETWORK_SEED);
    int steps = neatm_world_run(w, network_controller, net);
    double robot_steps = (double)steps * neatm_world_robot_count(w);
    neatm_network_destroy(net);
    neatm_world_destroy(w);
    return robot_steps;
}

/* Lifetimes until at least min_seconds have passed (at least one). */
static double single_thread_rate(const bench_case *c, double min_seconds, int *lifetimes)
{
    double t0 = now(), work = 0.0;
    int n = 0;
    do {
        double r = lifetime(c, FIRST_LAYOUT + (uint64_t)n);
        if (r < 0)
            return -1.0;
        work += r;
        n++;
    } while (now() - t0 < min_seconds);
    *lifetimes = n;
    return work / (now() - t0);
}

/* The single-threaded run's lifetimes once per thread, all threads at once: the same work
 * mix, so the two rates compare. */
static double all_threads_rate(const bench_case *c, int threads, int lifetimes)
{
    int total = threads * lifetimes, failed = 0;
    double work = 0.0, t0 = now();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) reduction(+ : work, failed)
    for (int k = 0; k < total; k++) {
        double r = lifetime(c, FIRST_LAYOUT + (uint64_t)(k % lifetimes));
        if (r < 0)
            failed++;
        else
            work += r;
    }
    return failed ? -1.0 : work / (now() - t0);
}

static double network_rate(double min_seconds)
{
    neatm_morphology m = neatm_khepera_morphology();
    int n = neatm_morphology_inputs(&m);
    neatm_network *net = random_network(n, 7);
    double in[NEATM_MAX_SENSORS + 1] = {0}, out[2], sink = 0.0;
    long long count = 0;
    double t0 = now();
    do {
        for (int k = 0; k < 100000; k++) {
            in[k % n] = (k & 255) / 255.0;
            neatm_network_activate(net, in, out);
            sink += out[0];
        }
        count += 100000;
    } while (now() - t0 < min_seconds);
    double rate = count / (now() - t0);
    neatm_network_destroy(net);
    return sink == -1.0 ? 0.0 : rate; /* sink keeps the loop from being optimised away */
}

int bench_main(int steps, int threads, double min_seconds, FILE *out)
{
    bench_case cases[3];
    int n = make_cases(cases, steps);
    if (threads <= 0)
        threads = omp_get_num_procs();
    fprintf(out, "{\n  \"steps_per_lifetime\": %d,\n", steps);
    for (int i = 0; i < n; i++) {
        int lifetimes = 1;
        fprintf(stderr, "bench: %s...\n", cases[i].name);
        double one = single_thread_rate(&cases[i], min_seconds, &lifetimes);
        double all = one < 0 ? -1 : all_threads_rate(&cases[i], threads, lifetimes);
        if (one < 0 || all < 0)
            return 1;
        fprintf(out, "  \"%s\": {\"robot_steps_per_second\": %.0f, "
                     "\"robot_steps_per_second_all_threads\": %.0f, \"threads\": %d, "
                     "\"robots\": %d, \"lifetimes_per_thread\": %d},\n",
                cases[i].name, one, all, threads, cases[i].def.robots, lifetimes);
    }
    fprintf(out, "  \"network_activations_per_second\": %.0f\n}\n", network_rate(min_seconds));
    return 0;
}
