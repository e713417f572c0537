# The paper's Table II, environment 3: 10 small, 5 medium, 0 large blocks.
#   neatm run specs/table2_env3.spec     NEAT-M and NEAT, 20 runs of 250 generations each
include: table1.spec
sim:
  small_blocks: 10
  medium_blocks: 5
  large_blocks: 0
