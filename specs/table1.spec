# Table I of the paper "The Benefits of Adaptive Behavior and Morphology for Cooperation in
# Robot Teams" (IEEE SSCI 2015), and docs/model.md's decisions where the paper is silent.
# Included by the table2_env*.spec files, which set the block distribution.
# Sources: (T1) Table I, (II-x)/(IV-x) paper sections, (NEAT) Stanley & Miikkulainen 2002,
# (orig) the authors' implementation as docs/model.md reports it, (ours) our choice.
task: gathering
methods: [neatm, neat]
runs: 20                      # T1: simulation runs
generations: 250              # T1: generations per run
seed: 1                       # ours
stop_when_solved: false       # ours: gathering runs go the whole way
epochs: 5                     # T1: epochs (team lifetimes) per generation
layouts: per_generation       # V: "different robot starting positions, orientations, and block
                              # locations"; common to a generation's genomes: ours (orig: per_run)

fixed_body:                   # NEAT's Khepera III-like robots (IV-A, Fig. 1: six sensory inputs)
  ir_at_180: false            # orig: IR at +-40 only (IV-A lists five bearings for three IR)
  ir_fov: 0.2                 # T1
  ir_range: 0.005             # orig: 0.2 m of the 40 m arena; T1's 0.05 is ten times that
  ultrasonic_fov: 1.22        # T1
  ultrasonic_range: 0.1       # T1 (orig: 4 m of 40)

sim:
  robots: 20                  # T1: robot team size
  steps: 10000                # T1: iterations per epoch
  max_step: 0.0013            # orig: top speed 0.5 m/s, 0.1 s a step, 40 m arena: 0.00125 a
                              # step, which T1's 0.013 gives with its decimal point one place
                              # off (as its robot size and IR range); two digits kept
  motion: differential        # IV-C "two wheel motors"; orig: outputs are the wheel commands
  sensing: snapshot           # orig: every robot senses the step-start world, moves in a
                              # shuffled order (the paper does not say)
  robot_diameter: 0.0075      # orig: radius 0.15 m of 40 m; T1's "diameter 0.004" is the radius
                              # in another unit
  wheel_base: 0.005625        # orig: wheels at 0.75 of the radius each side of the centre
  ir_response: inverse_square # IV-B: "squared Euclidean norm, bounded by a minimum distance"
  grip: any                   # IV-C: within gripping distance (orig: only a block ahead)
  grip_distance: 0.002        # T1: gripping distance
  wait_for_help: -1           # T1: "remaining lifetime" (-1: wait until help comes)
  robots_in_zone: false       # T1: initial positions random outside the zone
  spatial_hash: true          # ours: results are the same without it

neat:
  population: 100             # T1: genotype population size
  survival_threshold: 0.3     # T1: elite portion 30 of 100
  weight_init: uniform(-1, 1) # T1: ANN connection weight range
  weight_min: -1              # T1: weight range [-1, 1]
  weight_max: 1
  bias: fixed                 # IV-C: bias node, constant weight -1, not adapted
  bias_weight: -1
  initial_density: 1.0        # IV-C: NEAT starts fully connected (NEAT-M: neatm.initial_density)
  c1: 1.0                     # T1: speciation constants
  c2: 1.0
  c3: 0.4
  compat_threshold: 3.0       # T1: delta_t
  normalize: neat             # NEAT: N = 1 under 20 genes
  stagnation: 15              # NEAT
  elitism_min_size: 5         # NEAT
  weight_mutation: 0.1        # T1: connection weight mutation probability
  weight_mutation_scope: gene # II-B: "each gene in each genotype with a given probability"
  weight_perturb: 0.9         # NEAT: perturb, else replace
  weight_perturb_dist: gaussian(0, 0.2)  # II-B: Gaussian; sigma ours (weights live in [-1, 1])
  disable_inherit: 0.75       # NEAT
  mutation_only: 0.6          # T1: crossover probability 0.4
  mate_only: 0.2              # NEAT's code
  interspecies: 0.001         # NEAT
  add_node: 0.1               # T1: (add or remove) node connection probability 0.1
  add_link: 0.1               # T1
  remove_link: 0.1            # T1: "add or remove"
  slope: 4.9                  # NEAT

neatm:
  initial_density: 0.5        # T1: initial connection density
  new_link_density: 0.1       # T1: new node connection density
  position_mutation: 0.1      # T1: sensor position / number mutation probability
  number_mutation: 0.1        # T1
  fov_range_mutation: 0.1     # ours: the paper gives no separate rate; the same as its others
  position_dist: cauchy(0, 5) # T1: sensor position mutation (x0, gamma)
  fov_range_dist: cauchy(0, 5) # T1: sensor FOV / range mutation (x0, gamma)
  add_ir: 0.6                 # T1: add IR / ultrasonic probability 0.6 / 0.4
  ir_weight_sigma: 0.04       # T1: sensor connection weights N(0, [0.04, 0.2])
  ultrasonic_weight_sigma: 0.2
  start_ir: 1                 # IV-C: one IR and one ultrasonic sensor at start
  start_ultrasonic: 1
  max_sensors: 10             # T1: maximum sensory input nodes 10 (NEAT-M)
  min_spacing: 0.1            # II-C: minimum distance between sensors; value ours (radians)
  fov_min: 0.01               # T1: FOV in (0, pi]; the open end ours
  fov_max: pi
  range_min: 0.01             # T1: range in (0, 1]; the open end ours
  range_max: 1.0
  c4: 0.4                     # T1: speciation constants
  c5: 0.1
  c6: 0.25                    # orig: the weights it gives range and FOV
  c7: 0.25
