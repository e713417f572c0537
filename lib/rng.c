#include "neatm/rng.h"

#include <math.h>

static uint64_t splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

neatm_rng neatm_rng_seeded(uint64_t seed)
{
    neatm_rng rng;
    for (int i = 0; i < 4; i++)
        rng.s[i] = splitmix64(&seed);
    return rng;
}

uint64_t neatm_seed_derive(uint64_t seed, uint64_t a, uint64_t b, uint64_t c)
{
    /* Each index goes through a full splitmix round so that neighbouring indices give
     * unrelated seeds. */
    uint64_t h = seed;
    uint64_t out = splitmix64(&h);
    uint64_t parts[3] = {a, b, c};
    for (int i = 0; i < 3; i++) {
        h = out ^ (parts[i] + 0x632BE59BD9B4E019ull * (uint64_t)(i + 1));
        out = splitmix64(&h);
    }
    return out;
}

neatm_rng neatm_rng_derive(uint64_t seed, uint64_t a, uint64_t b, uint64_t c)
{
    return neatm_rng_seeded(neatm_seed_derive(seed, a, b, c));
}

uint64_t neatm_rng_next(neatm_rng *rng)
{
    uint64_t *s = rng->s;
    uint64_t result = rotl(s[1] * 5, 7) * 9;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double neatm_rng_uniform(neatm_rng *rng)
{
    return (double)(neatm_rng_next(rng) >> 11) * 0x1.0p-53;
}

uint32_t neatm_rng_below(neatm_rng *rng, uint32_t n)
{
    /* Lemire's multiply-and-reject: unbiased and usually one draw. */
    uint64_t m = (uint64_t)(uint32_t)(neatm_rng_next(rng) >> 32) * n;
    uint32_t low = (uint32_t)m;
    if (low < n) {
        uint32_t threshold = (uint32_t)(-n) % n;
        while (low < threshold) {
            m = (uint64_t)(uint32_t)(neatm_rng_next(rng) >> 32) * n;
            low = (uint32_t)m;
        }
    }
    return (uint32_t)(m >> 32);
}

int neatm_rng_chance(neatm_rng *rng, double p)
{
    return neatm_rng_uniform(rng) < p;
}

double neatm_rng_gaussian(neatm_rng *rng, double mean, double sigma)
{
    /* Box-Muller without caching the second value, so a stream's state is just s[4]. */
    double u1 = 1.0 - neatm_rng_uniform(rng); /* (0, 1]: log is finite */
    double u2 = neatm_rng_uniform(rng);
    return mean + sigma * sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

double neatm_rng_cauchy(neatm_rng *rng, double x0, double gamma)
{
    double u = neatm_rng_uniform(rng);
    return x0 + gamma * tan(M_PI * (u - 0.5));
}

neatm_dist neatm_dist_make(neatm_dist_kind kind, double a, double b)
{
    neatm_dist d;
    d.kind = kind;
    d.a = a;
    d.b = b;
    return d;
}

double neatm_dist_sample(const neatm_dist *dist, neatm_rng *rng)
{
    switch (dist->kind) {
    case NEATM_DIST_GAUSSIAN:
        return neatm_rng_gaussian(rng, dist->a, dist->b);
    case NEATM_DIST_CAUCHY:
        return neatm_rng_cauchy(rng, dist->a, dist->b);
    case NEATM_DIST_UNIFORM:
    default:
        return dist->a + (dist->b - dist->a) * neatm_rng_uniform(rng);
    }
}
