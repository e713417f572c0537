# The paper's Table II, environment 3, under the authors' code's reading (table1.spec here).
#   neatm run specs/original/table2_env3.spec     NEAT-M and NEAT, 20 runs of 250 generations
include: table1.spec
sim:
  small_blocks: 10
  medium_blocks: 5
  large_blocks: 0
