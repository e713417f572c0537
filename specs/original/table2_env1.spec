# The paper's Table II, environment 1, under the authors' code's reading (table1.spec here).
#   neatm run specs/original/table2_env1.spec     NEAT-M and NEAT, 20 runs of 250 generations
include: table1.spec
sim:
  small_blocks: 0
  medium_blocks: 5
  large_blocks: 10
