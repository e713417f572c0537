/* neatm bench: simulator and network throughput. */
#include "bench.h"
#include "cli.h"

static const char usage_bench[] =
    "usage: neatm bench [--steps N] [--threads N] [--seconds S] [--case NAME]\n"
    "\n"
    "Prints JSON with robot_steps_per_second for teams stepping through whole lifetimes of\n"
    "N steps (default 10000), driven by one random network (the same for all cases):\n"
    "  env1_fixed    the paper's environment 1 (5 medium, 10 large blocks), 20 robots on the\n"
    "                fixed Khepera III-like morphology\n"
    "  env1_largest  the same with the largest NEAT-M body (10 sensors, range 1, FOV pi)\n"
    "  swarm_2000    2000 robots, 1500 blocks of environment 1's mix in a 10 x 10 arena\n"
    "  env1_start_bodies  environment 1 with NEAT-M's generation-0 bodies (a fixed set of\n"
    "                20, one per lifetime in turn)\n"
    "  env1_evolved  environment 1 with an evolved NEAT-M champion's body (long range, wide\n"
    "                FOV)\n"
    "each on one thread (lifetimes repeated for at least S seconds, default 1; 0 for one;\n"
    "robot_steps_per_cpu_second counts that thread's CPU time, leaving out the time it\n"
    "waited for a core on a busy machine; simulated_robot_steps_per_second and _per_cpu_second\n"
    "count only the robot-steps simulated, in which a robot acted: not those of a robot\n"
    "holding a block or with an empty battery) and with every thread (--threads, default all\n"
    "cores) running the same lifetimes at once;\n"
    "and network_activations_per_second for the fixed morphology's start network.\n"
    "--case NAME runs that case alone.\n";

static int run_bench(int argc, char **argv)
{
    long long steps = 10000, threads = 0, seconds = 1;
    const char *only_case = NULL;
    cli_args a = {0};
    const cli_option options[] = {
        {"--steps", CLI_COUNT, "a value", &steps, NULL, 1, 100000000},
        {"--threads", CLI_COUNT, "a value", &threads, NULL, 0, 4096},
        {"--seconds", CLI_COUNT, "a value", &seconds, NULL, 0, 4096},
        {"--case", CLI_TEXT, "a value", &only_case, NULL, 0, 0},
    };
    int rc = cli_parse("bench", usage_bench, options, 4, "", 0, 0, argc, argv, &a);
    cli_free(&a);
    if (rc >= 0)
        return rc;
    return bench_main((int)steps, (int)threads, (double)seconds, only_case, stdout);
}

const cli_command cmd_bench = {"bench", usage_bench, run_bench};
