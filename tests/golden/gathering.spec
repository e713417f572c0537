# Golden results (tests/test_golden.c): a short gathering run of both methods on the default
# model, environment 3's blocks. Small enough for the sanitizer build, long enough that the
# teams gather blocks, bodies mutate and species split.
include: ../../specs/quick.spec
runs: 2
generations: 3
epochs: 2
sim:
  steps: 600
neat:
  population: 20
