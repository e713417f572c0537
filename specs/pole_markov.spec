# Double pole balancing with velocities, the NEAT paper's section 5 benchmark (Stanley &
# Miikkulainen 2002, Table 1: NEAT 3,600 evaluations on average). The task, its physics and
# where this follows NEAT's own code: lib/task_pole.c and docs/results/pole/README.md.
# scripts/pole_study.sh runs it 50 times beside pole_nonmarkov.spec.
task: pole_markov
methods: [neat]
runs: 10
generations: 1000        # a run ends at its first solution; this only caps a failed one
seed: 1
stop_when_solved: true   # solved: both poles up for 100,000 steps from the start state

neat:
  population: 150           # NEAT paper 4.1
  initial_density: 1.0      # start fully connected, no hidden nodes (NEAT)
  weight_init: uniform(-1, 1)     # as NEAT's own code draws the start weights
  weight_min: -8            # NEAT's own code caps weights at +-8
  weight_max: 8
  bias: evolvable           # NEAT's bias input (0.5 there, 1 here) with evolving links
  c1: 1.0                   # NEAT paper 4.1
  c2: 1.0
  c3: 0.4
  compat_threshold: 3.0
  normalize: neat           # N = 1 under 20 genes
  stagnation: 15            # NEAT paper 4.1
  elitism_min_size: 5       # champion of each species over 5 members copied unchanged
  survival_threshold: 0.2   # NEAT's own code
  weight_mutation: 0.8      # NEAT paper 4.1
  weight_perturb: 0.9       # each weight perturbed with p 0.9, else replaced
  # "Uniformly perturbed" (NEAT 4.1); the paper gives no width. Ours: over 20 runs, +-2.5
  # took 3,701 evaluations where xor.spec's +-6 took 7,412 (docs/results/pole/README.md).
  weight_perturb_dist: uniform(-2.5, 2.5)
  disable_inherit: 0.75     # NEAT paper 4.1
  mutation_only: 0.25
  mate_only: 0.2            # NEAT's own code
  interspecies: 0.001       # NEAT paper 4.1
  add_node: 0.03            # NEAT paper 4.1 (its smaller populations)
  add_link: 0.05
  remove_link: 0.0
  slope: 4.9                # NEAT's 4.924273, rounded as everywhere in this library
  recurrent: false          # the velocities are inputs: feed-forward networks suffice
