# The gathering task at swarm scale, the paper's third item of future work (section VI:
# "testing NEAT-M's scalability on swarms"): environment 1 grown 5 times in each direction, so
# 25 times its area, robots and blocks (500 robots, 125 medium and 250 large blocks) at the
# paper's density, the zone a 2.5 x 0.5 strip on the south wall (5% of the arena, as in the
# paper). Robot size, d_max and the sensor limits keep their units: a sensor of range 1 sees a
# fifth of the arena's width. Everything else is Table I's (table1.spec).
#
#   neatm run specs/swarm.spec                  # the paper's budget: hours a generation
#   scripts/swarm_study.sh                      # the learning curve of docs/results/swarm/
# (measured in docs/results/swarm/: a NEAT-M generation at the paper's budget would take about
# 3 hours on this 2-core machine under load, NEAT's about 13 minutes).
include: table2_env1.spec
sim:
  robots: 500
  width: 5
  height: 5
  zone_x0: 1.25
  zone_y0: 0
  zone_x1: 3.75
  zone_y1: 0.5
  small_blocks: 0
  medium_blocks: 125
  large_blocks: 250
