/* Deterministic, splittable random numbers: xoshiro256** seeded through splitmix64. */
#ifndef NEATM_RNG_H
#define NEATM_RNG_H

#include "neatm/export.h"

#include <stdint.h>

typedef struct neatm_rng {
    uint64_t s[4];
} neatm_rng;

/* A stream seeded from one 64-bit seed. */
NEATM_API neatm_rng neatm_rng_seeded(uint64_t seed);
/* An independent stream for the item (a, b, c) of a parent seed: same inputs, same stream. */
NEATM_API neatm_rng neatm_rng_derive(uint64_t seed, uint64_t a, uint64_t b, uint64_t c);
/* A 64-bit seed mixed from a parent seed and three indices (for handing seeds down). */
NEATM_API uint64_t neatm_seed_derive(uint64_t seed, uint64_t a, uint64_t b, uint64_t c);

NEATM_API uint64_t neatm_rng_next(neatm_rng *rng);
/* Uniform in [0, 1). */
NEATM_API double neatm_rng_uniform(neatm_rng *rng);
/* Uniform integer in [0, n), n > 0, without modulo bias. */
NEATM_API uint32_t neatm_rng_below(neatm_rng *rng, uint32_t n);
/* True with probability p. */
NEATM_API int neatm_rng_chance(neatm_rng *rng, double p);
NEATM_API double neatm_rng_gaussian(neatm_rng *rng, double mean, double sigma);
NEATM_API double neatm_rng_cauchy(neatm_rng *rng, double x0, double gamma);

/* A distribution as a spec writes it: gaussian(mean, sigma), cauchy(x0, gamma), uniform(a, b). */
typedef enum neatm_dist_kind {
    NEATM_DIST_GAUSSIAN,
    NEATM_DIST_CAUCHY,
    NEATM_DIST_UNIFORM
} neatm_dist_kind;

typedef struct neatm_dist {
    neatm_dist_kind kind;
    double a, b;
} neatm_dist;

NEATM_API neatm_dist neatm_dist_make(neatm_dist_kind kind, double a, double b);
NEATM_API double neatm_dist_sample(const neatm_dist *dist, neatm_rng *rng);

#endif
