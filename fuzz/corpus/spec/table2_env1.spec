# The paper's Table II, environment 1: 0 small, 5 medium, 10 large blocks.
#   neatm run specs/table2_env1.spec     NEAT-M and NEAT, 20 runs of 250 generations each
include: table1.spec
sim:
  small_blocks: 0
  medium_blocks: 5
  large_blocks: 10
