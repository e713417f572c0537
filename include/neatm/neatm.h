/* libneatm: NEAT and NEAT-M for evolving the controllers and sensor morphologies of robot
 * teams. Include this one header; link with `pkg-config --cflags --libs neatm`. */
#ifndef NEATM_H
#define NEATM_H

#include "neatm/version.h" /* NEATM_VERSION, from meson.build */
#include "neatm/memory.h"
#include "neatm/status.h"
#include "neatm/rng.h"
#include "neatm/genome.h"
#include "neatm/network.h"
#include "neatm/neat.h"
#include "neatm/spec.h"
#include "neatm/task.h"
#include "neatm/gathering.h"
#include "neatm/experiment.h"
#include "neatm/mpi.h"
#include "neatm/sim.h"

#endif
