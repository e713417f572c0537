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
# Solved: one genome a generation, as NEAT's code picks it (neat.solution_candidate), is tried
# on 100,000 steps from the start state and then on Gruau's 625 starts of 1000 steps, of which
# it must hold 200.
stop_when_solved: true
# Where a value is not the NEAT paper's, it is NEAT's own for this task: its parameter file
# p2nv.ne and its code (NEAT 1.2.1; docs/results/pole/README.md says what each changed).

neat:
  population: 1000          # NEAT paper 4.1, for this task (150 elsewhere)
  initial_density: 1.0      # start fully connected, no hidden nodes (NEAT)
  weight_init: uniform(-1, 1)     # as NEAT's own code draws the start weights
  weight_min: -8            # NEAT's own code caps weights at +-8
  weight_max: 8
  bias: evolvable           # NEAT's bias input, with evolving links
  bias_value: 0.5           # NEAT's code: the bias input is 0.5 (CartPole::evalNet)
  c1: 1.0                   # NEAT paper 4.1
  c2: 1.0
  c3: 3.0                   # NEAT paper 4.1, for this task: finer species by weight
  compat_threshold: 4.0
  normalize: neat           # N = 1 under 20 genes
  stagnation: 15            # NEAT paper 4.1
  elitism_min_size: 5       # champion of each species over 5 members copied unchanged
  survival_threshold: 0.4   # p2nv.ne (survival_thresh)
  elitism_by_offspring: true      # NEAT's code: a species given over 5 offspring keeps its champion
  representative_champion: true   # NEAT's code: children are compared with each species' champion
  weight_mutation: 0.8      # NEAT paper 4.1
  weight_perturb: 0.9       # each weight perturbed with p 0.9, else replaced
  # "Uniformly perturbed" (NEAT 4.1); the width: p2nv.ne's weight_mut_power.
  weight_perturb_dist: uniform(-1.8, 1.8)
  weights_after_failed_structure: false   # NEAT's code: a failed add-link leaves a copy
  disable_inherit: 0.75     # NEAT paper 4.1
  mutation_only: 0.25
  mate_only: 0.2            # NEAT's own code
  crossover_average: 0.4    # p2nv.ne (mate_multipoint_avg_prob): matching weights averaged
  interspecies: 0.001       # NEAT paper 4.1
  add_node: 0.01            # p2nv.ne (the paper gives 0.03)
  add_link: 0.3             # NEAT paper 4.1, its larger population
  remove_link: 0.0
  slope: 4.9                # NEAT's 4.924273, rounded as everywhere in this library
  recurrent: true           # links may close cycles; the network keeps its state
  solution_candidate: species     # NEAT's code: the champion of the best species not yet tried
