# XOR, the NEAT paper's section 4.1 benchmark (Stanley & Miikkulainen 2002).
# neatm run specs/xor.spec --runs 100
task: xor
methods: [neat]
runs: 10
generations: 300          # a run ends at its first solution; this only caps a failed one
seed: 1
stop_when_solved: true

neat:
  population: 150           # NEAT paper 4.1
  initial_density: 1.0      # start fully connected, no hidden nodes (NEAT)
  weight_init: uniform(-1, 1)     # as NEAT's own code draws the start weights
  weight_min: -8            # NEAT's own code caps weights at +-8
  weight_max: 8
  bias: evolvable           # the bias is an ordinary input here
  c1: 1.0                   # NEAT paper 4.1
  c2: 1.0
  c3: 0.4
  compat_threshold: 3.0
  normalize: neat           # N = 1 under 20 genes, so it does not matter for XOR
  stagnation: 15            # NEAT paper 4.1
  elitism_min_size: 5       # champion of each species over 5 members copied unchanged
  survival_threshold: 0.2   # NEAT's own code
  # NEAT's code's reproduction (docs/model.md 6.9, 6.12, 6.14, 6.15): its test.ne averages 40%
  # of crossovers; it keeps the champion of a species given over 5 offspring, compares children
  # with each species' champion, and leaves a child whose add-link found nothing a copy.
  crossover_average: 0.4
  elitism_by_offspring: true
  representative_champion: true
  weights_after_failed_structure: false
  # Ours: the threshold steps towards 10 species (NEAT's code has this, commented out). With
  # seed 1 it takes the solutions from 2.62 to 2.42 hidden nodes; over seeds 1-3 they have 2.29
  # after 4,492 evaluations (the NEAT paper: 2.35 and 4,755); docs/results/pole/README.md, "XOR".
  species_target: 10
  weight_mutation: 0.8      # NEAT paper 4.1
  weight_perturb: 0.9       # each weight perturbed with p 0.9, else replaced
  weight_perturb_dist: uniform(-6, 6)  # "uniformly perturbed" (NEAT 4.1); width our tuning
  disable_inherit: 0.75     # NEAT paper 4.1
  mutation_only: 0.25
  mate_only: 0.2            # NEAT's own code
  interspecies: 0.001
  add_node: 0.03
  add_link: 0.05
  remove_link: 0.0
  slope: 4.9
