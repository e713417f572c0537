# The paper's Table II, environment 2: 5 small, 5 medium, 5 large blocks.
#   neatm run specs/table2_env2.spec     NEAT-M and NEAT, 20 runs of 250 generations each
include: table1.spec
sim:
  small_blocks: 5
  medium_blocks: 5
  large_blocks: 5
