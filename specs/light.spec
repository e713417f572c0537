# NEAT-M with a third sensor type, the light sensor (docs/model.md 3.13), which sees only the
# gathering zone: every start body has one beside its IR and ultrasonic sensor, and a quarter
# of new sensors are light sensors. A small run of quick.spec's world, to see the type evolve:
#   neatm run specs/light.spec --out results/light     (one run: about a minute on 2 cores)
include: quick.spec
methods: [neatm]
runs: 1
generations: 30
neatm:
  start_light: 1
  add_ir: 0.45
  add_light: 0.25
