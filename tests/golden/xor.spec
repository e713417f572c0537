# Golden results (tests/test_golden.c): XOR as the NEAT benchmark spec runs it, two runs.
include: ../../specs/xor.spec
runs: 2
seed: 7
