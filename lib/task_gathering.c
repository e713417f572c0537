/* The collective gathering task (paper sections III-V): a genome becomes one controller and
 * one body, copied to every robot of the team, and is scored over `epochs` lifetimes. */
#include "genome_internal.h"
#include "task_gathering.h"
#include "neatm/experiment.h"
#include "neatm/sim.h"
#include "sensor_types.h"
#include "sim_check.h"
#include "util.h"

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>


/* The simulator lists the cone sensors then the ground sensor; the network's inputs are in
 * node order, where the ground sensor (node 1) comes first. */
void gathering_controller(void *ctx, int robot, const double *sensors, int n, double *out)
{
    gathering_team *t = ctx;
    (void)robot;
    t->inputs[0] = sensors[n - 1];
    memcpy(t->inputs + 1, sensors, (size_t)(n - 1) * sizeof *sensors);
    /* A network of another shape is refused: the robot keeps its neutral outputs. */
    neatm_network_activate(t->net, t->inputs, n, out, 2);
}

uint64_t gathering_layout_seed(uint64_t run_seed, int generation, int epoch)
{
    /* Common random numbers: the k-th lifetime of every genome in a generation shares it. */
    return neatm_seed_derive(run_seed, 0x67617468ull /* "gath" */, (uint64_t)generation,
                             (uint64_t)epoch);
}

gathering_seeds gathering_lifetime_seeds(const neatm_gathering_params *params,
                                         uint64_t run_seed, int generation, int epoch)
{
    gathering_seeds s;
    s.layout = params->layouts == NEATM_LAYOUTS_PER_RUN
                   ? neatm_seed_derive(run_seed, 0x72756E6C61796F75ull /* "runlayou" */, 0, 0)
                   : gathering_layout_seed(run_seed, generation, epoch);
    /* per_run: generation 0's streams serve every generation. */
    int order_generation = params->orders == NEATM_ORDERS_PER_RUN ? 0 : generation;
    s.order = neatm_seed_derive(run_seed, 0x6F72646572ull /* "order" */,
                                (uint64_t)order_generation, (uint64_t)epoch);
    return s;
}

neatm_fitness gathering_lifetime(const neatm_sim_def *sim, const neatm_genome *g,
                                 neatm_network *net, gathering_seeds seeds, neatm_world **keep,
                                 double *energy_left)
{
    /* A homogeneous team is a team of one role: the same world and controller, bit for bit. */
    return gathering_team_lifetime(sim, &g, &net, 1, seeds, keep, energy_left);
}

/* A robot's memory: its inputs (at most the sensors and the ground sensor), then its two
 * outputs. */
#define MEMO_STRIDE (NEATM_MAX_SENSORS + 3)

void gathering_roles_begin(gathering_roles *t, neatm_network *const *nets, int n_roles,
                           int n_robots)
{
    t->nets = nets;
    t->n_roles = n_roles;
    t->states = NULL;
    t->state_slots = 0;
    int recurrent = 0;
    for (int k = 0; k < n_roles; k++) {
        recurrent |= nets[k]->recurrent;
        if (nets[k]->n_slots > t->state_slots)
            t->state_slots = nets[k]->n_slots;
    }
    if (recurrent && n_robots > 0)
        t->states = neatm_xcalloc((size_t)n_robots * (size_t)t->state_slots, sizeof *t->states);
    t->memo = NULL;
    t->memo_inputs = NULL;
    if (n_robots > 0) {
        t->memo = neatm_xcalloc((size_t)n_robots * MEMO_STRIDE, sizeof *t->memo);
        t->memo_inputs = neatm_xcalloc((size_t)n_robots, sizeof *t->memo_inputs);
    }
}

void gathering_roles_end(gathering_roles *t)
{
    free(t->states);
    free(t->memo);
    free(t->memo_inputs);
    t->states = t->memo = NULL;
    t->memo_inputs = NULL;
}

void gathering_roles_controller(void *ctx, int robot, const double *sensors, int n, double *out)
{
    gathering_roles *t = ctx;
    t->inputs[0] = sensors[n - 1];
    memcpy(t->inputs + 1, sensors, (size_t)(n - 1) * sizeof *sensors);
    neatm_network *net = t->nets[robot % t->n_roles];
    if (!t->states || !net->recurrent) {
        /* A feed-forward network is a function of its inputs alone: a robot whose inputs
         * are bit for bit those of its last step (held against a wall or a block that does
         * not move, or again seeing nothing) gets the same answer without the network, which
         * changes no result. In the paper's experiment a quarter to a half of the steps. */
        double *memo = t->memo + (size_t)robot * MEMO_STRIDE;
        size_t bytes = (size_t)n * sizeof *memo;
        if (t->memo_inputs[robot] == n && memcmp(memo, t->inputs, bytes) == 0) {
            out[0] = memo[n];
            out[1] = memo[n + 1];
            return;
        }
        neatm_network_activate(net, t->inputs, n, out, 2);
        memcpy(memo, t->inputs, bytes);
        memo[n] = out[0];
        memo[n + 1] = out[1];
        t->memo_inputs[robot] = n;
        return;
    }
    /* The robot's own past in place of the network's, for this one step. */
    double *shared = net->value;
    net->value = t->states + (size_t)robot * (size_t)t->state_slots;
    neatm_network_activate(net, t->inputs, n, out, 2);
    net->value = shared;
}

neatm_fitness gathering_team_lifetime(const neatm_sim_def *sim, const neatm_genome *const *genomes,
                                      neatm_network *const *nets, int n_roles,
                                      gathering_seeds seeds, neatm_world **keep,
                                      double *energy_left)
{
    neatm_fitness f;
    memset(&f, 0, sizeof f);
    if (n_roles < 1 || n_roles > NEATM_MAX_BODIES)
        return f;
    neatm_morphology bodies[NEATM_MAX_BODIES];
    for (int k = 0; k < n_roles; k++) {
        bodies[k] = neatm_genome_morphology(genomes[k]);
        /* Every lifetime starts without a past, as evaluation's fresh networks do: a replay
         * drives one recurrent network through several lifetimes. */
        neatm_network_reset(nets[k]);
    }
    neatm_world *w = neatm_world_create_team(sim, bodies, n_roles, seeds.layout, NULL);
    if (!w)
        return f;
    neatm_world_seed_order(w, seeds.order);
    gathering_roles t;
    gathering_roles_begin(&t, nets, n_roles, neatm_world_robot_count(w));
    neatm_world_run(w, gathering_roles_controller, &t);
    gathering_roles_end(&t);
    f = neatm_world_fitness(w);
    if (energy_left)
        *energy_left = neatm_world_mean_energy(w);
    if (keep)
        *keep = w;
    else
        neatm_world_destroy(w);
    return f;
}

static const char *const motion_names[] = {"differential", "vector", NULL}; /* neatm_motion */
static const char *const sensing_names[] = {"snapshot", "sequential", NULL}; /* neatm_sensing */
static const char *const ir_response_names[] = {"inverse_square", "gamma", NULL};
static const char *const grip_names[] = {"any", "ahead", NULL};              /* neatm_grip */
static const char *const layouts_names[] = {"per_generation", "per_run", NULL}; /* neatm_layouts */
static const char *const orders_names[] = {"per_generation", "per_run", NULL};  /* neatm_orders */
static const char *const remove_sensor_names[] = {"operator", "unlinked", NULL};

#define AT(field) offsetof(neatm_gathering_params, field)
/* Lifetimes per genome per generation, each a slot of the generation's results: with the
 * spec's largest population at most 10^7 slots (240 MB). The paper: 5. */
#define MAX_EPOCHS 100

/* Its keys: epochs, the simulator (sim.*) and NEAT-M's operators (neatm.*). */
/* A later sensor type's keys: its start count, its add probability and its links' sigma
 * (defaults in its row, lib/sensor_NAME.c). */
#define SENSOR_TYPE_KEYS(name)                                                                 \
    {"neatm.start_" #name, NEATM_PARAM_INT, AT(neatm.start_sensors[SENSOR_INDEX_##name]), 0,    \
     NEATM_MAX_SENSOR_GENES, 0, 0, NULL,                                                        \
     #name " sensors of a start body; a spec uses the type when this or neatm.add_" #name      \
     " is above 0. Source: its row (lib/sensor_" #name ".c)"},                                 \
    {"neatm.add_" #name, NEATM_PARAM_DOUBLE, AT(neatm.add_type[SENSOR_INDEX_##name]), 0, 1, 0,  \
     0, NULL,                                                                                   \
     "probability that a new sensor is " #name " (ultrasonic has what neatm.add_ir and the "    \
     "later types leave). Source: its row (lib/sensor_" #name ".c)"},                          \
    {"neatm." #name "_weight_sigma", NEATM_PARAM_DOUBLE,                                       \
     AT(neatm.weight_sigma[SENSOR_INDEX_##name]), 0, 1e6, 0, 0, NULL,                           \
     "a new " #name " sensor's links ~ N(0, sigma). Source: its row (lib/sensor_" #name ".c)"},

static const neatm_param params[] = {
    {"epochs", NEATM_PARAM_INT, AT(epochs), 1, MAX_EPOCHS, 0, 0, NULL,
     "team lifetimes per genome per generation; its fitness is their mean. Source: Table I "
     "(epochs 5)"},
    {"layouts", NEATM_PARAM_ENUM, AT(layouts), 0, 0, 0, 0, layouts_names,
     "per_generation: the k-th lifetime of every genome of a generation shares a layout, new "
     "ones each generation; per_run: one layout, from the run's seed, for every lifetime of "
     "the run (lifetimes then differ in their move orders alone). Source: V (\"different "
     "starting positions\"); per_run: the authors' code (Simulation.java:69, "
     "ScoreCalculator.java:60-66)"},
    {"orders", NEATM_PARAM_ENUM, AT(orders), 0, 0, 0, 0, orders_names,
     "per_generation: the k-th lifetime of every genome of a generation shares its move order "
     "stream, new ones each generation; per_run: the same stream for the k-th lifetime of "
     "every generation, so that with layouts per_run a genome's evaluation depends on the "
     "genome alone (an elite scores what it scored before: docs/model.md 8.4). Source: ours; "
     "per_run: the authors' code (every genome's Simulation starts from the config's seed: "
     "Simulation.java:49-50, ScoreCalculator.java:59-64)"},
    {"fixed_body.ir_at_180", NEATM_PARAM_BOOL, AT(fixed_body.ir_at_180), 0, 0, 0, 0, NULL,
     "NEAT's fixed body gets a third IR sensor at 180 degrees (7 inputs, a reading of IV-A's "
     "\"three infrared\"); false: IR at +-40 only, 6 inputs with the ground sensor. Source: the "
     "authors' code (KheperaIIIMorphology.java:27-30), IV-D (six sensory inputs)"},
    {"fixed_body.ir_fov", NEATM_PARAM_DOUBLE, AT(fixed_body.fov[NEATM_SENSOR_IR]), SIM_LIMIT_FOV,
     NULL, "FOV of the fixed body's IR sensors, in radians. Source: Table I (0.2)"},
    {"fixed_body.ir_range", NEATM_PARAM_DOUBLE, AT(fixed_body.range[NEATM_SENSOR_IR]),
     SIM_LIMIT_RANGE, NULL,
     "range of the fixed body's IR sensors, in arena units. Source: the authors' code (0.2 m "
     "of a 40 m arena, ProximitySensor.java:18; Table I's 0.05 is ten times that)"},
    {"fixed_body.ultrasonic_fov", NEATM_PARAM_DOUBLE,
     AT(fixed_body.fov[NEATM_SENSOR_ULTRASONIC]), SIM_LIMIT_FOV, NULL,
     "FOV of the fixed body's ultrasonic sensors, in radians. Source: Table I (1.22)"},
    {"fixed_body.ultrasonic_range", NEATM_PARAM_DOUBLE,
     AT(fixed_body.range[NEATM_SENSOR_ULTRASONIC]), SIM_LIMIT_RANGE, NULL,
     "range of the fixed body's ultrasonic sensors, in arena units. Source: Table I (0.1; the "
     "code's 4 m of 40)"},

    /* The simulator's limits come from its own table (sim_check.h): a spec that loads runs. */
    {"sim.width", NEATM_PARAM_DOUBLE, AT(sim.width), SIM_LIMIT_ARENA, NULL,
     "arena width, in arena units (robot sizes and sensor ranges are in the same unit). Source: "
     "Table I (unit square)"},
    {"sim.height", NEATM_PARAM_DOUBLE, AT(sim.height), SIM_LIMIT_ARENA, NULL,
     "arena height, in arena units. Source: Table I (unit square)"},
    {"sim.zone_x0", NEATM_PARAM_DOUBLE, AT(sim.zone_x0), SIM_LIMIT_FINITE, NULL,
     "gathering zone, west edge, in arena units. Source: Table I (0.25)"},
    {"sim.zone_y0", NEATM_PARAM_DOUBLE, AT(sim.zone_y0), SIM_LIMIT_FINITE, NULL,
     "gathering zone, south edge, in arena units. Source: Table I (0)"},
    {"sim.zone_x1", NEATM_PARAM_DOUBLE, AT(sim.zone_x1), SIM_LIMIT_FINITE, NULL,
     "gathering zone, east edge, in arena units. Source: Table I (0.75)"},
    {"sim.zone_y1", NEATM_PARAM_DOUBLE, AT(sim.zone_y1), SIM_LIMIT_FINITE, NULL,
     "gathering zone, north edge, in arena units. Source: Table I (0.1)"},
    {"sim.robots", NEATM_PARAM_INT, AT(sim.robots), SIM_LIMIT_COUNT, NULL,
     "robots in the team, every one with the genome's controller and body. Source: Table I "
     "(robot team size 20)"},
    {"sim.small_blocks", NEATM_PARAM_INT, AT(sim.blocks[0]), SIM_LIMIT_COUNT, NULL,
     "small blocks (one robot moves one). Source: Table II (environment's block mix)"},
    {"sim.medium_blocks", NEATM_PARAM_INT, AT(sim.blocks[1]), SIM_LIMIT_COUNT, NULL,
     "medium blocks (two robots move one). Source: Table II (environment's block mix)"},
    {"sim.large_blocks", NEATM_PARAM_INT, AT(sim.blocks[2]), SIM_LIMIT_COUNT, NULL,
     "large blocks (three robots move one). Source: Table II (environment's block mix)"},
    {"sim.steps", NEATM_PARAM_INT, AT(sim.steps), SIM_LIMIT_STEPS, NULL,
     "simulation steps per lifetime. Source: Table I (iterations per epoch 10000)"},
    {"sim.max_step", NEATM_PARAM_DOUBLE, AT(sim.max_step), SIM_LIMIT_MAX_STEP, NULL,
     "d_max, the farthest a robot moves in one step, in arena units. Source: the authors' code "
     "(top speed 0.5 m/s, RobotObject.java:48-49, and 0.1 s a step, Simulation.java:39-41, in a "
     "40 m arena: 0.00125; Table I's 0.013 is about ten times that)"},
    {"sim.motion", NEATM_PARAM_ENUM, AT(sim.motion), 0, 0, 0, 0, motion_names,
     "differential: two wheel motors (docs/model.md 2); vector: the earlier model, for "
     "comparison. Source: IV-C"},
    {"sim.wheel_base", NEATM_PARAM_DOUBLE, AT(sim.wheel_base), SIM_LIMIT_WHEEL_BASE, NULL,
     "distance between the two wheels, in arena units (differential motion). Source: the "
     "authors' code (0.75 of the radius each side)"},
    {"sim.sensing", NEATM_PARAM_ENUM, AT(sim.sensing), 0, 0, 0, 0, sensing_names,
     "snapshot: every robot senses and decides on the world as it was at the step's start, "
     "then they move one at a time in an order shuffled every step; sequential: each robot in "
     "index order senses, decides and moves, seeing the moves before it. Source: the authors' "
     "code (Simulation.java:84-94, RobotObject.java:143-162; the paper does not say)"},
    {"sim.ir_response", NEATM_PARAM_ENUM, AT(sim.ir_response), 0, 0, 0, 0, ir_response_names,
     "what IR reads at distance d: inverse_square, 1 up to 5% of the range then (0.05 range / "
     "d)^2; gamma, the authors' min(1, 6.64 Gamma(2.5, 2) density of 200 d / range). Source: "
     "IV-B (squared norm); gamma: the authors' code (ProximitySensor.java:65)"},
    {"sim.grip", NEATM_PARAM_ENUM, AT(sim.grip), 0, 0, 0, 0, grip_names,
     "which blocks a robot grips: any, within sim.grip_distance of its rim; ahead, only one "
     "meeting the box in front of it, sim.grip_distance deep and sim.grip_width wide. Source: "
     "IV-C (any); ahead: the authors' code (HeuristicPhenotype.java:31-32, PickupSensor.java)"},
    {"sim.grip_width", NEATM_PARAM_DOUBLE, AT(sim.grip_width), SIM_LIMIT_GRIP_WIDTH, NULL,
     "width of the box ahead that sim.grip: ahead grips in, in arena units. Source: the "
     "authors' code (0.2 m of 40 m)"},
    {"sim.robot_diameter", NEATM_PARAM_DOUBLE, AT(sim.robot_diameter), SIM_LIMIT_ROBOT_DIAMETER, NULL,
     "robot diameter, in arena units. Source: Table I (robot size)"},
    {"sim.grip_distance", NEATM_PARAM_DOUBLE, AT(sim.grip_distance), SIM_LIMIT_GRIP_DISTANCE, NULL,
     "a robot attaches to a block this close, in arena units. Source: Table I (gripping "
     "distance)"},
    {"sim.wait_for_help", NEATM_PARAM_INT, AT(sim.wait_for_help), SIM_LIMIT_WAIT_FOR_HELP, NULL,
     "steps an attached robot waits for help before letting go; -1: until help comes. Source: "
     "Table I (remaining lifetime)"},
    {"sim.robots_in_zone", NEATM_PARAM_BOOL, AT(sim.robots_in_zone), 0, 0, 0, 0, NULL,
     "start robots inside the zone (true) or at random outside it (false). Source: Table I "
     "(random outside the zone)"},
    {"sim.spatial_hash", NEATM_PARAM_BOOL, AT(sim.spatial_hash), 0, 0, 0, 0, NULL,
     "find neighbours with a grid: faster, the same results. Source: ours"},

    /* The cost of a body (paper VI, docs/model.md 11): off unless capacity > 0. */
    {"energy.capacity", NEATM_PARAM_DOUBLE, AT(sim.energy_capacity), SIM_LIMIT_ENERGY_CAPACITY,
     NULL,
     "battery per robot, in steps of idle drain (1 a step); 0: no battery (the paper). Source: "
     "ours (paper VI)"},
    {"energy.per_sensor", NEATM_PARAM_DOUBLE, AT(sim.energy_per_sensor), SIM_LIMIT_ENERGY_COST,
     NULL,
     "drain per cone sensor per step, in idle steps. Source: ours (paper VI)"},
    {"energy.per_range", NEATM_PARAM_DOUBLE, AT(sim.energy_per_range), SIM_LIMIT_ENERGY_COST,
     NULL,
     "drain per sensor per arena unit of its range per step, in idle steps. Source: ours (paper "
     "VI)"},
    {"energy.per_fov", NEATM_PARAM_DOUBLE, AT(sim.energy_per_fov), SIM_LIMIT_ENERGY_COST, NULL,
     "drain per sensor per radian of its FOV per step, in idle steps. Source: ours (paper VI)"},

    /* Heterogeneous teams (paper VI, docs/model.md 11): cooperative coevolution. */
    {"team.roles", NEATM_PARAM_INT, AT(roles), 1, NEATM_MAX_BODIES, 0, 0, NULL,
     "roles in the team (1 to sim.robots; 1: the paper's homogeneous team): robot i plays role "
     "i % roles, each role its own controller and body, evolved by cooperative coevolution "
     "(Potter and De Jong 2000): one population per role, a member's credit is the fitness of "
     "its team with the other roles' best of the previous generation (generation 0: their "
     "first genome). Source: ours (paper VI; docs/model.md 11.1)"},

    {"neatm.initial_density", NEATM_PARAM_DOUBLE, AT(neatm_initial_density), 0, 1, 0, 0, NULL,
     "NEAT-M's neat.initial_density: probability of each input -> output link at start. Source: "
     "Table I (initial connection density 0.5)"},
    {"neatm.position_mutation", NEATM_PARAM_DOUBLE, AT(neatm.position_mutation), 0, 1, 0, 0, NULL,
     "probability per offspring of moving one sensor's bearing or orientation. Source: Table I "
     "(sensor position mutation probability)"},
    {"neatm.fov_range_mutation", NEATM_PARAM_DOUBLE, AT(neatm.fov_range_mutation), 0, 1, 0, 0, NULL,
     "probability per offspring of changing one sensor type's FOV or range. Source: ours (the "
     "paper gives no separate rate)"},
    {"neatm.number_mutation", NEATM_PARAM_DOUBLE, AT(neatm.number_mutation), 0, 1, 0, 0, NULL,
     "probability per offspring of adding or removing a sensor. Source: Table I (sensor number "
     "mutation probability)"},
    {"neatm.position_dist", NEATM_PARAM_DIST, AT(neatm.position_dist), 0, 0, 0, 0, NULL,
     "distribution added to a mutated bearing or orientation, in radians. Source: Table I "
     "(Cauchy, x0 0, gamma 5)"},
    {"neatm.fov_range_dist", NEATM_PARAM_DIST, AT(neatm.fov_range_dist), 0, 0, 0, 0, NULL,
     "distribution added to a mutated FOV (radians) or range (arena units). Source: Table I "
     "(Cauchy, x0 0, gamma 5)"},
    {"neatm.add_ir", NEATM_PARAM_DOUBLE, AT(neatm.add_ir), 0, 1, 0, 0, NULL,
     "probability that a new sensor is IR, else ultrasonic. Source: Table I (add IR / ultrasonic "
     "0.6 / 0.4)"},
    {"neatm.new_link_density", NEATM_PARAM_DOUBLE, AT(neatm.new_link_density), 0, 1, 0, 0, NULL,
     "probability of a link from a new sensor to each output and hidden node. Source: Table I "
     "(new node connection density)"},
    {"neatm.ir_weight_sigma", NEATM_PARAM_DOUBLE, AT(neatm.weight_sigma[0]), 0, 1e6, 0, 0, NULL,
     "a new IR sensor's links ~ N(0, sigma). Source: Table I (sensor connection weights N(0, "
     "[0.04, 0.2]))"},
    {"neatm.ultrasonic_weight_sigma", NEATM_PARAM_DOUBLE, AT(neatm.weight_sigma[1]), 0, 1e6, 0, 0, NULL,
     "a new ultrasonic sensor's links ~ N(0, sigma). Source: Table I"},
    {"neatm.start_ir", NEATM_PARAM_INT, AT(neatm.start_sensors[0]), 0, NEATM_MAX_SENSOR_GENES, 0, 0,
     NULL,
     "IR sensors of a start body. Source: IV-C (one IR and one ultrasonic)"},
    {"neatm.start_ultrasonic", NEATM_PARAM_INT, AT(neatm.start_sensors[1]), 0, NEATM_MAX_SENSOR_GENES,
     0, 0, NULL,
     "ultrasonic sensors of a start body. Source: IV-C"},
    /* The keys of each sensor type beyond the paper's two, from its line of the table. */
    SENSOR_TYPES_BEYOND_PAPER(SENSOR_TYPE_KEYS)
    {"neatm.max_sensors", NEATM_PARAM_INT, AT(neatm.max_sensors), 1, NEATM_MAX_SENSOR_GENES, 0, 0, NULL,
     "most cone sensors a body may have. Source: Table I (maximum sensory input nodes 10)"},
    {"neatm.min_spacing", NEATM_PARAM_DOUBLE, AT(neatm.min_spacing), 0, M_PI, 0, 0, NULL,
     "least rim between a new sensor and the others, in radians. Source: II-C (value ours)"},
    {"neatm.fov_min", NEATM_PARAM_DOUBLE, AT(neatm.fov_min), SIM_LIMIT_FOV, NULL,
     "narrowest FOV, in radians. Source: Table I (FOV in (0, pi]; the open end ours)"},
    {"neatm.fov_max", NEATM_PARAM_DOUBLE, AT(neatm.fov_max), SIM_LIMIT_FOV, NULL,
     "widest FOV, in radians. Source: Table I (pi)"},
    {"neatm.range_min", NEATM_PARAM_DOUBLE, AT(neatm.range_min), SIM_LIMIT_RANGE, NULL,
     "shortest sensor range, in arena units. Source: Table I (range in (0, 1]; the open end "
     "ours)"},
    {"neatm.range_max", NEATM_PARAM_DOUBLE, AT(neatm.range_max), SIM_LIMIT_RANGE, NULL,
     "longest sensor range, in arena units. Source: Table I (1)"},
    {"neatm.remove_sensor", NEATM_PARAM_ENUM, AT(neatm.remove_sensor), 0, 0, 0, 0,
     remove_sensor_names,
     "operator: the number mutation removes a sensor half the time; unlinked: it only adds, and "
     "a sensor goes when link removal leaves its input with no link (one always stays). Source: "
     "operator: ours (II-D); unlinked: the authors' code (NEATMMutateRemoveLink.java:23-58)"},
    {"neatm.new_sensor_linked", NEATM_PARAM_BOOL, AT(neatm.new_sensor_linked), 0, 0, 0, 0, NULL,
     "a new sensor whose new_link_density draws made no link gets one to a random hidden or "
     "output node. Source: the authors' code (NEATMMutateAddSensor.java:120-128)"},
    {"neatm.rate_crossover", NEATM_PARAM_DOUBLE, AT(neatm_rate_crossover), 0, 1, 0, 0, NULL,
     "neat.rate_crossover for method neatm (neat.variation: one_operator). Source: the authors' "
     "code (NEATMUtil.java:98, 0.32)"},
    {"neatm.rate_weights", NEATM_PARAM_DOUBLE, AT(neatm_rate_weights), 0, 1, 0, 0, NULL,
     "neat.rate_weights for method neatm. Source: the authors' code (NEATMUtil.java:99, 0.375)"},
    {"neatm.rate_add_node", NEATM_PARAM_DOUBLE, AT(neatm_rate_add_node), 0, 1, 0, 0, NULL,
     "neat.rate_add_node for method neatm. Source: the authors' code (NEATMUtil.java:100, 0.05)"},
    {"neatm.rate_add_link", NEATM_PARAM_DOUBLE, AT(neatm_rate_add_link), 0, 1, 0, 0, NULL,
     "neat.rate_add_link for method neatm. Source: the authors' code (NEATMUtil.java:101, 0.05)"},
    {"neatm.rate_remove_link", NEATM_PARAM_DOUBLE, AT(neatm_rate_remove_link), 0, 1, 0, 0, NULL,
     "neat.rate_remove_link for method neatm. Source: the authors' code (NEATMUtil.java:102, "
     "0.005)"},
    {"neatm.weight_proportion", NEATM_PARAM_DOUBLE, AT(neatm_weight_proportion), 0, 1, 0, 0,
     NULL,
     "neat.weight_proportion for method neatm. Source: the authors' code (NEATMUtil.java:73, "
     "0.004)"},
    {"neatm.rate_position", NEATM_PARAM_DOUBLE, AT(neatm.rate_position), 0, 1, 0, 0, NULL,
     "one_operator: rate of the position operator (1 or 2 sensors' bearings or orientations, "
     "each by a draw of neatm.position_dist). Source: the authors' code (NEATMUtil.java:105-117, "
     "0.1)"},
    {"neatm.rate_fov_range", NEATM_PARAM_DOUBLE, AT(neatm.rate_fov_range), 0, 1, 0, 0, NULL,
     "one_operator: rate of the FOV/range operator (one type's FOV or range, one draw of "
     "neatm.fov_range_dist). Source: the authors' code (NEATMUtil.java:120-134, 0.05)"},
    {"neatm.rate_number", NEATM_PARAM_DOUBLE, AT(neatm.rate_number), 0, 1, 0, 0, NULL,
     "one_operator: rate of the number operator (add a sensor; with neatm.remove_sensor: "
     "operator, add or remove 50/50). Source: the authors' code (NEATMUtil.java:137-146, 0.05, "
     "add only)"},
    {"neatm.c4", NEATM_PARAM_DOUBLE, AT(neatm.c4), 0, 1e6, 0, 0, NULL,
     "compatibility coefficient of the sensors' bearing differences (equation 1). Source: Table "
     "I"},
    {"neatm.c5", NEATM_PARAM_DOUBLE, AT(neatm.c5), 0, 1e6, 0, 0, NULL,
     "compatibility coefficient of the sensors' orientation differences. Source: Table I"},
    {"neatm.c6", NEATM_PARAM_DOUBLE, AT(neatm.c6), 0, 1e6, 0, 0, NULL,
     "compatibility coefficient of the range differences. Source: the authors' code (0.25)"},
    {"neatm.c7", NEATM_PARAM_DOUBLE, AT(neatm.c7), 0, 1e6, 0, 0, NULL,
     "compatibility coefficient of the FOV differences. Source: the authors' code (0.25)"},
};

static void gathering_defaults(void *params_)
{
    neatm_gathering_params *p = params_;
    p->epochs = 5;
    p->layouts = NEATM_LAYOUTS_PER_GENERATION;
    p->orders = NEATM_ORDERS_PER_GENERATION;
    /* The authors' fixed body (docs/model.md 3.8): Table I's FOVs, and its ranges in the
     * arena's unit as the code has them (0.2 m and 4 m of 40 m; Table I's IR 0.05 is 10x). */
    p->fixed_body.ir_at_180 = 0;
    p->fixed_body.fov[NEATM_SENSOR_IR] = 0.2;
    p->fixed_body.range[NEATM_SENSOR_IR] = 0.005;
    p->fixed_body.fov[NEATM_SENSOR_ULTRASONIC] = 1.22;
    p->fixed_body.range[NEATM_SENSOR_ULTRASONIC] = 0.1;
    p->sim = neatm_default_sim_def();
    p->neatm = neatm_default_morph_def();
    p->neatm_initial_density = 0.5;
    p->roles = 1;
    /* The authors' NEAT-M table (NEATMUtil.java:73, 98-102). */
    p->neatm_rate_crossover = 0.32;
    p->neatm_rate_weights = 0.375;
    p->neatm_rate_add_node = 0.05;
    p->neatm_rate_add_link = 0.05;
    p->neatm_rate_remove_link = 0.005;
    p->neatm_weight_proportion = 0.004;
}

static void report(neatm_spec_problem_fn problem, void *ctx, const char *const *keys,
                   const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    problem(ctx, keys, msg);
}

static void gathering_check(const void *params_, neatm_spec_problem_fn problem, void *ctx)
{
    static const char *const sensor_keys[] = {"neatm.start_ir", "neatm.start_ultrasonic",
                                              "neatm.max_sensors", NULL};
    static const char *const add_keys[] = {"neatm.add_ir", NULL};
    static const char *const limit_keys[] = {"neatm.fov_min", "neatm.fov_max",
                                             "neatm.range_min", "neatm.range_max", NULL};
    static const char *const sim_keys[] = {"sim.robot_diameter", "sim.robots", NULL};
    static const char *const arena_keys[] = {"sim.zone_x0", "sim.zone_y0", "sim.zone_x1",
                                             "sim.zone_y1", "sim.width", "sim.height", NULL};
    static const char *const role_keys[] = {"team.roles", "sim.robots", NULL};
    const neatm_gathering_params *p = params_;
    const neatm_morph_def *n = &p->neatm;
    if (p->roles > p->sim.robots)
        report(problem, ctx, role_keys, "team.roles (%d) must be 1 to sim.robots (%d)", p->roles,
               p->sim.robots);
    int start = 0;
    double add = n->add_ir;
    for (int t = 0; t < neatm_sensor_type_count(); t++) {
        start += n->start_sensors[t];
        add += t >= NEATM_PAPER_SENSOR_TYPES ? n->add_type[t] : 0.0;
    }
    if (start < 1 || start > n->max_sensors)
        report(problem, ctx, sensor_keys,
               "neatm.start_ir + neatm.start_ultrasonic%s must be 1 to neatm.max_sensors (%d)",
               neatm_sensor_type_count() > NEATM_PAPER_SENSOR_TYPES ? " + the later types' starts"
                                                                    : "",
               n->max_sensors);
    if (add > 1.0)
        report(problem, ctx, add_keys,
               "neatm.add_ir and the later types' neatm.add_* sum to %g: at most 1 (ultrasonic "
               "has what they leave)", add);
    if (n->fov_min > n->fov_max || n->range_min > n->range_max)
        report(problem, ctx, limit_keys, "neatm FOV and range limits: min must not exceed max");
    /* The rules between sim fields (each key alone is in range by now). */
    neatm_status why;
    if (neatm_sim_def_check(&p->sim, &why)) {
        const char *reason = why.message;
        /* Point at the arena's keys when the reason is about the zone or the arena. */
        int arena = !strncmp(reason, "zone_", 5) || !strncmp(reason, "width", 5) ||
                    !strncmp(reason, "height", 6);
        report(problem, ctx, arena ? arena_keys : sim_keys, "sim: %s", reason);
    }
}

void neatm_morph_fix_body(neatm_morph_def *m, const neatm_morphology *body)
{
    m->mode = NEATM_MORPH_FIXED;
    m->fixed = *body;
}

neatm_morphology neatm_fixed_morphology(const neatm_fixed_body *body)
{
    /* The authors' Khepera III (KheperaIIIMorphology.java:27-30): ultrasonic at 0 and +-90
     * degrees, IR at +-40, all facing outward; IR at 180 too in the 7-input reading. */
    neatm_morphology m = neatm_khepera_morphology();
    m.n_sensors = body->ir_at_180 ? 6 : 5;
    for (int t = 0; t < neatm_sensor_type_count(); t++) {
        m.fov[t] = body->fov[t];
        m.range[t] = body->range[t];
    }
    return m;
}

/* The epochs and the body: evolved for neatm, the fixed Khepera III-like one for neat (fully
 * connected, as NEAT runs on those robots). */
static void gathering_configure(const void *params_, neatm_method method, neatm_neat_def *def)
{
    const neatm_gathering_params *p = params_;
    def->trials = p->epochs;
    def->morph = p->neatm;
    if (method == NEATM_METHOD_NEATM) {
        def->morph.mode = NEATM_MORPH_EVOLVE;
        def->initial_density = p->neatm_initial_density;
        /* NEAT-M's own rates of the network's operators (one-operator variation). */
        def->rate_crossover = p->neatm_rate_crossover;
        def->rate_weights = p->neatm_rate_weights;
        def->rate_add_node = p->neatm_rate_add_node;
        def->rate_add_link = p->neatm_rate_add_link;
        def->rate_remove_link = p->neatm_rate_remove_link;
        def->weight_proportion = p->neatm_weight_proportion;
        return;
    }
    neatm_morphology body = neatm_fixed_morphology(&p->fixed_body);
    neatm_morph_fix_body(&def->morph, &body);
}

static neatm_eval evaluate_gathering(void *ctx, neatm_network *net, const neatm_genome *g,
                                     neatm_trial *trial)
{
    const neatm_gathering_params *p = ctx;
    gathering_seeds seeds =
        gathering_lifetime_seeds(p, trial->run_seed, trial->generation, trial->trial);
    neatm_fitness f =
        gathering_lifetime(&p->sim, g, net, seeds, NULL, &trial->values[GATHERING_ENERGY_LEFT]);
    neatm_eval e;
    e.fitness = f.normalized;
    e.score = f.task_performance;
    e.solved = f.all_gathered;
    return e;
}

/* One trial of a member of role c->role, in a team with the other roles' collaborators. */
static neatm_eval evaluate_gathering_team(void *ctx, neatm_network *net, const neatm_genome *g,
                                          neatm_trial *trial)
{
    const neatm_team_ctx *c = ctx;
    const neatm_gathering_params *p = c->params;
    const neatm_genome *genomes[NEATM_MAX_BODIES];
    neatm_network *nets[NEATM_MAX_BODIES];
    int ok = 1;
    for (int k = 0; k < c->n_roles; k++) {
        genomes[k] = k == c->role ? g : c->members[k];
        /* The collaborators' networks are this trial's own: trials run on several threads. */
        nets[k] = k == c->role ? net : neatm_network_compile_for(c->def, genomes[k]);
        ok &= nets[k] != NULL;
    }
    neatm_eval e;
    memset(&e, 0, sizeof e);
    if (ok) {
        gathering_seeds seeds =
            gathering_lifetime_seeds(p, c->run_seed, trial->generation, trial->trial);
        neatm_fitness f = gathering_team_lifetime(&p->sim, genomes, nets, c->n_roles, seeds, NULL,
                                                  &trial->values[GATHERING_ENERGY_LEFT]);
        e.fitness = f.normalized;
        e.score = f.task_performance;
        e.solved = f.all_gathered;
    }
    for (int k = 0; k < c->n_roles; k++)
        if (k != c->role && nets[k])
            neatm_network_destroy(nets[k]);
    return e;
}

static int gathering_roles_of(const void *params)
{
    return ((const neatm_gathering_params *)params)->roles;
}

/* Its columns of generations.csv: the cost of a body (docs/model.md 11). */
static const neatm_column gathering_columns[] = {
    {"mean_energy_left", 0}, /* the team's mean share of battery left at a lifetime's end,
                              * mean over the generation's lifetimes (1: no battery) */
    {"best_body_cost", 0},   /* the generation's best genome's body cost per step */
};

static void gathering_generation_values(const void *params_, const neatm_population *pop,
                                        double *values)
{
    const neatm_gathering_params *p = params_;
    int n = neatm_population_size(pop);
    double left = 0.0;
    for (int i = 0; i < n; i++)
        left += neatm_population_genome(pop, i)->values[GATHERING_ENERGY_LEFT];
    values[0] = n > 0 ? left / n : 1.0;
    neatm_morphology best =
        neatm_genome_morphology(neatm_population_genome(pop, neatm_population_best_index(pop)));
    values[1] = neatm_body_cost(&p->sim, &best);
}

static void gathering_summary(const void *params_, const neatm_spec *spec, FILE *out)
{
    const neatm_gathering_params *p = params_;
    neatm_fprintf(out, "  \"blocks\": {");
    for (int t = 0; t < NEATM_BLOCK_TYPES; t++)
        neatm_fprintf(out, "%s\"%s\": %d", t ? ", " : "", neatm_block_types(t)->name,
                      p->sim.blocks[t]);
    neatm_fprintf(out, "},\n  \"generations\": %d,\n  \"epochs\": %d,\n  \"steps\": %d,\n",
                  spec->generations, p->epochs, p->sim.steps);
}

static double gathering_replay(const void *params_, const neatm_spec *spec,
                               const neatm_genome *g, uint64_t run_seed, int generation,
                               FILE *out, neatm_status *status)
{
    (void)params_;
    neatm_replay_result r;
    if (neatm_replay(spec, g, run_seed, generation, &r, NULL, status))
        return -1.0;
    neatm_fprintf(out,
                  "fitness %.17g (raw %.6g of 120), task performance %.4g%%, over %d lifetimes\n",
                  r.fitness, r.raw, r.task_performance, r.epochs);
    return r.fitness;
}

static double gathering_replay_team(const void *params_, const neatm_spec *spec,
                                    const neatm_genome *const *team, int n_roles,
                                    uint64_t run_seed, int generation, FILE *out,
                                    neatm_status *status)
{
    neatm_replay_result r;
    if (neatm_replay_team(spec, team, n_roles, run_seed, generation, &r, NULL, status))
        return -1.0;
    (void)params_;
    neatm_fprintf(out,
                  "team of %d roles: fitness %.17g (raw %.6g of 120), task performance %.4g%%, "
                  "over %d lifetimes\n", n_roles, r.fitness, r.raw, r.task_performance, r.epochs);
    return r.fitness;
}

const neatm_task *task_gathering(void)
{
    static const neatm_task task = {
        NEATM_TASK_INIT,
        .name = "gathering",
        .help = "the paper's collective gathering task: a team of robots gathers blocks",
        .params_size = sizeof(neatm_gathering_params),
        .params = params,
        .n_params = (int)(sizeof params / sizeof params[0]),
        .defaults = gathering_defaults,
        .check = gathering_check,
        .n_inputs = 0, /* the body decides: the ground sensor and the cone sensors */
        .n_outputs = 2,
        .has_body = 1,
        .configure = gathering_configure,
        .evaluate = evaluate_gathering,
        .columns = gathering_columns,
        .n_columns = (int)(sizeof gathering_columns / sizeof gathering_columns[0]),
        .generation_values = gathering_generation_values,
        .summary_fields = gathering_summary,
        .replay = gathering_replay,
        .roles = gathering_roles_of,
        .evaluate_team = evaluate_gathering_team,
        .replay_team = gathering_replay_team,
    };
    return &task;
}

const neatm_gathering_params *neatm_gathering_of(const neatm_spec *spec)
{
    return spec->task == task_gathering() ? neatm_spec_params_const(spec) : NULL;
}

neatm_gathering_params *neatm_gathering_edit(neatm_spec *spec)
{
    return spec->task == task_gathering() ? neatm_spec_params(spec) : NULL;
}

neatm_spec neatm_gathering_spec(void)
{
    neatm_spec spec = neatm_default_spec();
    neatm_spec_set_task(&spec, "gathering");
    return spec;
}
