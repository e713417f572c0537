# The authors' code's reading of the paper's experiment (../../docs/original.md): the keys
# where the Java code that made Figure 2 (JayH5/hons-simulator java7 9a26e44 and
# hons-experiment f02c616, a copy in ../shared/reference) differs from the paper-text
# specs (../table1.spec), each with its source. Included by table2_env*.spec here.
#   sim/ = hons-simulator/src/main/java/za/redbridge/simulator/
#   exp/ = hons-experiment/src/main/java/za/redbridge/experiment/
include: ../table1.spec
layouts: per_run              # sim/Simulation.java:69 (placement seeded with the config's seed
                              # every lifetime), exp/ScoreCalculator.java:60-66
orders: per_run               # sim/Simulation.java:49-50, exp/ScoreCalculator.java:59-64:
                              # every genome's Simulation starts from the config's seed, so
                              # its move orders (schedule shuffles) repeat for every genome
sim:
  sensing: snapshot           # sim/Simulation.java:84-94, sim/object/RobotObject.java:143-162
  max_step: 0.00125           # 0.5 m/s (sim/object/RobotObject.java:48-49) x 0.1 s
                              # (sim/Simulation.java:39-41) of 40 m
  ir_response: gamma          # sim/khepera/ProximitySensor.java:21,60-66
  grip: ahead                 # sim/phenotype/HeuristicPhenotype.java:31-32,
  grip_distance: 0.0025       # sim/sensor/PickupSensor.java:28-40: 0.1 m deep,
  grip_width: 0.005           # 0.2 m wide, of 40 m
stop_at_fitness: 0.916667      # exp/Main.java:35,103: training stops at a best score of 110/120
neat:
  variation: one_operator     # Encog: each child from one operator, by the rates below
  rate_crossover: 0.5         # NEAT's table, exp/NEAT/NEATUtil.java:77-81: the fixed-body
  rate_weights: 0.493         # baseline barely adds nodes or links
  rate_add_node: 0.001
  rate_add_link: 0.005
  rate_remove_link: 0.001
  bias: evolvable             # exp/NEATM/training/NEATMGenome.java:131-133,163-178
  initial_density: 0.5        # exp/Main.java:80,128: NEAT starts at density 0.5 too
  normalize: none             # exp/NEAT/training/species/NEATSpeciation.java:89-91
  elite_share: 0.3            # Encog ml/ea/train/basic/BasicEA.java:198,573-585: the best
                              # 30% of a species of more than 5 pass on unchanged
  reevaluate_elites: false    # Encog ml/ea/train/basic/EAWorker.java:155: only children are
                              # scored; with layouts and orders per_run this changes no result
neatm:
  rate_crossover: 0.32        # NEAT-M's table, exp/NEATM/NEATMUtil.java:98-146
  rate_weights: 0.375
  rate_add_node: 0.05
  rate_add_link: 0.05
  rate_remove_link: 0.005
  rate_position: 0.1
  rate_fov_range: 0.05
  rate_number: 0.05
  remove_sensor: unlinked     # no remove operator: exp/NEATM/training/opp/NEATMMutateRemoveLink.java:22-59
  new_sensor_linked: true     # at least one link: exp/NEATM/training/opp/NEATMMutateAddSensor.java:120-128
  add_ir: 0.5                 # exp/NEATM/NEATMUtil.java:137-146: IR or ultrasonic 50/50
  new_link_density: 0.1       # exp/NEATM/NEATMUtil.java:136
  max_sensors: 9              # exp/NEATM/training/opp/NEATMMutateAddSensor.java:36,60-63:
                              # fewer than 10 inputs with the ground sensor
  min_spacing: 0              # exp/NEATM/sensor/SensorType.java:36: bearing uniform, no spacing
  fov_min: 0.1                # exp/NEATM/sensor/SensorType.java:39-40
