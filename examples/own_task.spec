# A task of the program's own (examples/own_task.c): the spec names it and sets its section,
# majority:, beside NEAT's. Run: build/examples/own_task run examples/own_task.spec OUT
task: majority
methods: [neat]
runs: 2
generations: 12
seed: 3
stop_when_solved: false   # every run makes all its generations

majority:
  bits: 3
  margin: 0.1

neat:
  population: 40
