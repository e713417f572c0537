# neatm 0.1.0: the resolved spec 'table2_env1', every default filled in
task: gathering
methods: [neatm, neat]
runs: 20
generations: 250
seed: 1
threads: 1
stop_when_solved: false
stop_at_fitness: 0.916667
checkpoint_generations: 1
checkpoint_seconds: 0
neat:
  population: 100
  initial_density: 0.5
  weight_init: uniform(-1, 1)
  weight_min: -1
  weight_max: 1
  bias: evolvable
  bias_weight: -1
  c1: 1
  c2: 1
  c3: 0.4
  compat_threshold: 3
  normalize: none
  normalize_min_genes: 20
  stagnation: 15
  elitism_min_size: 5
  survival_threshold: 0.3
  weight_mutation: 0.1
  weight_perturb: 0.9
  weight_perturb_dist: gaussian(0, 0.2)
  disable_inherit: 0.75
  mutation_only: 0.6
  mate_only: 0.2
  interspecies: 0.001
  add_node: 0.1
  add_link: 0.1
  remove_link: 0.1
  weight_mutation_scope: gene
  variation: one_operator
  rate_crossover: 0.5
  rate_weights: 0.493
  rate_add_node: 0.001
  rate_add_link: 0.005
  rate_remove_link: 0.001
  weight_proportion: 0.02
  slope: 4.9
  recurrent: false
epochs: 5
layouts: per_run
fixed_body:
  ir_at_180: false
  ir_fov: 0.2
  ir_range: 0.005
  ultrasonic_fov: 1.22
  ultrasonic_range: 0.1
sim:
  width: 1
  height: 1
  zone_x0: 0.25
  zone_y0: 0
  zone_x1: 0.75
  zone_y1: 0.1
  robots: 20
  small_blocks: 0
  medium_blocks: 5
  large_blocks: 10
  steps: 10000
  max_step: 0.00125
  motion: differential
  wheel_base: 0.005625
  sensing: snapshot
  ir_response: gamma
  grip: ahead
  grip_width: 0.005
  robot_diameter: 0.0075
  grip_distance: 0.0025
  wait_for_help: -1
  robots_in_zone: false
  spatial_hash: true
energy:
  capacity: 0
  per_sensor: 0
  per_range: 0
  per_fov: 0
team:
  roles: 1
neatm:
  initial_density: 0.5
  position_mutation: 0.1
  fov_range_mutation: 0.1
  number_mutation: 0.1
  position_dist: cauchy(0, 5)
  fov_range_dist: cauchy(0, 5)
  add_ir: 0.5
  new_link_density: 0.1
  ir_weight_sigma: 0.04
  ultrasonic_weight_sigma: 0.2
  start_ir: 1
  start_ultrasonic: 1
  max_sensors: 9
  min_spacing: 0
  fov_min: 0.1
  fov_max: 3.141592653589793
  range_min: 0.01
  range_max: 1
  remove_sensor: unlinked
  new_sensor_linked: true
  rate_crossover: 0.32
  rate_weights: 0.375
  rate_add_node: 0.05
  rate_add_link: 0.05
  rate_remove_link: 0.005
  weight_proportion: 0.004
  rate_position: 0.1
  rate_fov_range: 0.05
  rate_number: 0.05
  c4: 0.4
  c5: 0.1
  c6: 0.25
  c7: 0.25
