# Double pole balancing without velocities, the NEAT paper's hardest benchmark (Stanley &
# Miikkulainen 2002, section 5: NEAT 33,184 evaluations on average, with Gruau et al.'s
# damping fitness). The network sees the cart's position and the two angles only, so it needs
# recurrent links to estimate the velocities. Task and tests: lib/task_pole.c; what this
# follows and where it does not: docs/results/pole/README.md. scripts/pole_study.sh runs it
# 50 times beside pole_markov.spec.
task: pole_nonmarkov
methods: [neat]
runs: 10
generations: 100         # 100,000 evaluations, three times NEAT's mean: a failed run ends here
seed: 1
# Solved: each generation's best genome (by damping fitness) is tried on 100,000 steps from
# the start state and then on Gruau's 625 starts of 1000 steps, of which it must hold 200.
stop_when_solved: true

neat:
  population: 1000          # NEAT paper 4.1, for this task (150 elsewhere)
  initial_density: 1.0      # start fully connected, no hidden nodes (NEAT)
  weight_init: uniform(-1, 1)     # as NEAT's own code draws the start weights
  weight_min: -8            # NEAT's own code caps weights at +-8
  weight_max: 8
  bias: evolvable           # NEAT's bias input (0.5 there, 1 here) with evolving links
  c1: 1.0                   # NEAT paper 4.1
  c2: 1.0
  c3: 3.0                   # NEAT paper 4.1, for this task: finer species by weight
  compat_threshold: 4.0
  normalize: neat           # N = 1 under 20 genes
  stagnation: 15            # NEAT paper 4.1
  elitism_min_size: 5       # champion of each species over 5 members copied unchanged
  survival_threshold: 0.2   # NEAT's own code
  weight_mutation: 0.8      # NEAT paper 4.1
  weight_perturb: 0.9       # each weight perturbed with p 0.9, else replaced
  # "Uniformly perturbed" (NEAT 4.1); the paper gives no width: pole_markov.spec's.
  weight_perturb_dist: uniform(-2.5, 2.5)
  disable_inherit: 0.75     # NEAT paper 4.1
  mutation_only: 0.25
  mate_only: 0.2            # NEAT's own code
  interspecies: 0.001       # NEAT paper 4.1
  add_node: 0.03            # NEAT paper 4.1
  add_link: 0.3             # NEAT paper 4.1, its larger population
  remove_link: 0.0
  slope: 4.9                # NEAT's 4.924273, rounded as everywhere in this library
  recurrent: true           # links may close cycles; the network keeps its state
