/* neatm bench: simulator and network throughput, printed as JSON. Uses only the public API. */
#include "bench.h"
#include "exit_status.h"

#include <neatm/neatm.h>

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double clock_seconds(clockid_t clock)
{
    struct timespec ts;
    clock_gettime(clock, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double now(void)
{
    return clock_seconds(CLOCK_MONOTONIC);
}

/* The calling thread's CPU time: its work's time without its waits for a core. */
static double cpu_now(void)
{
    return clock_seconds(CLOCK_THREAD_CPUTIME_ID);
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
    neatm_network_activate(ctx, sensors, n, out, 2);
}

#define NETWORK_SEED 7
#define FIRST_LAYOUT 1000

#define MAX_BODIES 20

typedef struct bench_case {
    const char *name;
    neatm_sim_def def;
    int n_bodies;                 /* lifetime k uses body k % n_bodies */
    neatm_morphology bodies[MAX_BODIES];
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

/* The bodies of NEAT-M's generation 0, drawn as a run draws them (the Table I defaults, a
 * fixed seed): random sensor positions, FOV and range anywhere in their limits. */
static int start_bodies(neatm_morphology *bodies, int n)
{
    neatm_spec spec = neatm_gathering_spec();
    spec.neat.population = n;
    neatm_neat_def def = neatm_experiment_def(&spec, NEATM_METHOD_NEATM);
    neatm_population *pop = neatm_population_create(&def, 20151207);
    if (!pop)
        return -1;
    for (int i = 0; i < n; i++)
        bodies[i] = neatm_genome_morphology(neatm_population_genome(pop, i));
    neatm_population_destroy(pop);
    return 0;
}

/* An evolved NEAT-M body, copied here so that the case never changes: the champion of
 * `neatm run specs/quick.spec --only neatm:0 --generations 25` at commit 0c6424d (task
 * performance 63%): four IR sensors of range 1 and FOV 56 degrees, two ultrasonic of range
 * 0.88. Evolution drives NEAT-M's bodies toward such long ranges. */
static neatm_morphology evolved_morphology(void)
{
    static const neatm_sensor sensors[] = {
        {NEATM_SENSOR_IR, 0x1.ca5c5798b0458p+0, -0x1.91c7dd274e0dp-4},
        {NEATM_SENSOR_ULTRASONIC, -0x1.52abeac173065p+1, -0x1.15603750ca246p+0},
        {NEATM_SENSOR_IR, -0x1.dc089a069ad81p+0, -0x1.c39f71030eabep-1},
        {NEATM_SENSOR_ULTRASONIC, 0x1.4b301ab2b14d2p+1, 0x1.488d34b14fe58p+0},
        {NEATM_SENSOR_IR, -0x1.89c2e0da1929p+1, -0x1.fca55eb1edb18p-2},
        {NEATM_SENSOR_IR, 0x1.3888bbaf1883ap+1, -0x1.23bd0815f6accp-1},
    };
    neatm_morphology m;
    memset(&m, 0, sizeof m);
    m.n_sensors = (int)(sizeof sensors / sizeof sensors[0]);
    memcpy(m.sensors, sensors, sizeof sensors);
    m.fov[NEATM_SENSOR_IR] = 0x1.f59be13f89f86p-1;
    m.range[NEATM_SENSOR_IR] = 0x1p+0;
    m.fov[NEATM_SENSOR_ULTRASONIC] = 0x1.47ae147ae147bp-7;
    m.range[NEATM_SENSOR_ULTRASONIC] = 0x1.c19f7b34025b5p-1;
    return m;
}

static void one_body(bench_case *c, const char *name, neatm_sim_def def, neatm_morphology m)
{
    c->name = name;
    c->def = def;
    c->n_bodies = 1;
    c->bodies[0] = m;
}

static int make_cases(bench_case *cases, int steps)
{
    neatm_sim_def env1 = neatm_default_sim_def();
    env1.steps = steps;
    one_body(&cases[0], "env1_fixed", env1, neatm_khepera_morphology());
    one_body(&cases[1], "env1_largest", env1, largest_morphology());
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
    one_body(&cases[2], "swarm_2000", swarm, neatm_khepera_morphology());
    cases[3].name = "env1_start_bodies";
    cases[3].def = env1;
    cases[3].n_bodies = MAX_BODIES;
    if (start_bodies(cases[3].bodies, MAX_BODIES))
        return -1;
    one_body(&cases[4], "env1_evolved", env1, evolved_morphology());
    return 5;
}

/* Robot-steps of some lifetimes: all of them (every robot every step), and those simulated
 * (a robot acted: free, with energy left). A robot holding a block costs almost nothing, so
 * the second is the simulator's real work. */
typedef struct work {
    double all, simulated;
} work;

/* One whole lifetime; returns its work, all -1 if the world could not be made. */
static work lifetime(const bench_case *c, int k)
{
    neatm_status status = {0};
    work done = {-1.0, -1.0};
    const neatm_morphology *body = &c->bodies[k % c->n_bodies];
    neatm_world *w = neatm_world_create(&c->def, body, FIRST_LAYOUT + (uint64_t)k, &status);
    if (!w) {
        fprintf(stderr, "neatm bench: %s: %s\n", c->name, status.message);
        return done;
    }
    /* One random network for every case and lifetime, so that cases differ only in their
     * world: the same controller behaves alike, and costs compare. */
    neatm_network *net = random_network(neatm_morphology_inputs(body), NETWORK_SEED);
    int steps = neatm_world_run(w, network_controller, net);
    done.all = (double)steps * neatm_world_robot_count(w);
    done.simulated = (double)neatm_world_robot_steps_acted(w);
    neatm_network_destroy(net);
    neatm_world_destroy(w);
    return done;
}

/* Lifetimes until at least min_seconds have passed (at least one): robot-steps per second of
 * wall time, and in *per_cpu_second per second of this thread's CPU time (without the time it
 * waited for a core on a busy machine); *simulated the share of them simulated. */
static double single_thread_rate(const bench_case *c, double min_seconds, int *lifetimes,
                                 double *per_cpu_second, double *simulated)
{
    double t0 = now(), cpu0 = cpu_now();
    work sum = {0.0, 0.0};
    int n = 0;
    do {
        work r = lifetime(c, n);
        if (r.all < 0)
            return -1.0;
        sum.all += r.all;
        sum.simulated += r.simulated;
        n++;
    } while (now() - t0 < min_seconds);
    double cpu = cpu_now() - cpu0, wall = now() - t0;
    *lifetimes = n;
    *per_cpu_second = sum.all / (cpu > 0.0 ? cpu : wall);
    *simulated = sum.all > 0.0 ? sum.simulated / sum.all : 0.0;
    return sum.all / wall;
}

/* The single-threaded run's lifetimes once per thread, all threads at once: the same work
 * mix, so the two rates compare. */
static double all_threads_rate(const bench_case *c, int threads, int lifetimes)
{
    int total = threads * lifetimes, failed = 0;
    double work = 0.0, t0 = now();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) reduction(+ : work, failed)
    for (int k = 0; k < total; k++) {
        double r = lifetime(c, k % lifetimes).all;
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
            neatm_network_activate(net, in, n, out, 2);
            sink += out[0];
        }
        count += 100000;
    } while (now() - t0 < min_seconds);
    double rate = count / (now() - t0);
    neatm_network_destroy(net);
    return sink == -1.0 ? 0.0 : rate; /* sink keeps the loop from being optimised away */
}

int bench_main(int steps, int threads, double min_seconds, const char *only_case, FILE *out)
{
    static bench_case cases[5];
    int n = make_cases(cases, steps);
    if (n < 0) {
        fprintf(stderr, "neatm bench: cannot draw NEAT-M's start bodies\n");
        return EXIT_INTERNAL;
    }
    int found = 0;
    for (int i = 0; i < n; i++)
        found |= !only_case || !strcmp(only_case, cases[i].name);
    if (!found) {
        fprintf(stderr, "neatm bench: no case named '%s'\n", only_case);
        return EXIT_USAGE;
    }
    if (threads <= 0)
        threads = omp_get_num_procs();
    fprintf(out, "{\n  \"steps_per_lifetime\": %d,\n", steps);
    for (int i = 0; i < n; i++) {
        if (only_case && strcmp(only_case, cases[i].name))
            continue;
        int lifetimes = 1;
        double one_cpu = 0.0, simulated = 0.0;
        fprintf(stderr, "bench: %s...\n", cases[i].name);
        double one = single_thread_rate(&cases[i], min_seconds, &lifetimes, &one_cpu, &simulated);
        double all = one < 0 ? -1 : all_threads_rate(&cases[i], threads, lifetimes);
        if (one < 0 || all < 0)
            return EXIT_INTERNAL; /* a case's world was refused: said above */
        fprintf(out, "  \"%s\": {\"robot_steps_per_second\": %.0f, "
                     "\"robot_steps_per_cpu_second\": %.0f, "
                     "\"simulated_robot_steps_per_second\": %.0f, "
                     "\"simulated_robot_steps_per_cpu_second\": %.0f, "
                     "\"robot_steps_per_second_all_threads\": %.0f, \"threads\": %d, "
                     "\"robots\": %d, \"lifetimes_per_thread\": %d},\n",
                cases[i].name, one, one_cpu, simulated * one, simulated * one_cpu, all, threads, cases[i].def.robots, lifetimes);
    }
    fprintf(out, "  \"network_activations_per_second\": %.0f\n}\n", network_rate(min_seconds));
    return 0;
}
