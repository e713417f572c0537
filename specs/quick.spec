# A small version of the paper's experiment that still shows learning: environment 3's blocks
# (mostly small: one robot can push them), shorter lifetimes, a smaller population for more
# generations (20 x 80: the evaluations of 40 x 40, but the best of a start population of 20
# is lower and 80 generations improve on it further: the best team grew 1.64x for NEAT and
# 1.68x for NEAT-M, means of 3 runs, against 1.42x and 1.31x with 40 x 40).
#   neatm run specs/quick.spec      about three minutes on 2 cores (measured, README)
include: table1.spec
runs: 3
generations: 80
epochs: 3
sim:
  steps: 2000
  small_blocks: 10
  medium_blocks: 5
  large_blocks: 0
neat:
  population: 20
