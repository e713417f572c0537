# A small version of the paper's experiment that still shows learning: environment 3's blocks
# (mostly small: one robot can push them), shorter lifetimes, a smaller population.
#   neatm run specs/quick.spec      two and a half minutes on 2 cores (measured, README)
include: table1.spec
runs: 3
generations: 40
epochs: 3
sim:
  steps: 2000
  small_blocks: 10
  medium_blocks: 5
  large_blocks: 0
neat:
  population: 40
