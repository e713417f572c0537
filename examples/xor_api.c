/* Evolve XOR through the public C API alone: declare inputs and outputs, give an evaluate
 * callback, step generations, read the champion. Build: cc xor_api.c $(pkg-config --cflags
 * --libs neatm). */
#include <neatm/neatm.h>

#include <math.h>
#include <stdio.h>

static neatm_eval evaluate_xor(void *ctx, neatm_network *net, const neatm_genome *g,
                               neatm_trial *trial)
{
    static const double in[4][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
    static const double want[4] = {0, 1, 1, 0};
    double error = 0.0;
    int right = 0;
    (void)ctx;
    (void)g;
    (void)trial;
    for (int i = 0; i < 4; i++) {
        double out = 0.5;
        neatm_network_activate(net, in[i], 2, &out, 1);
        error += fabs(out - want[i]);
        right += (out > 0.5) == (want[i] > 0.5);
    }
    neatm_eval e = {(4.0 - error) * (4.0 - error), 25.0 * right, right == 4};
    return e;
}

int main(void)
{
    neatm_neat_def def = neatm_default_neat_def();
    def.n_inputs = 2;
    def.n_outputs = 1;
    def.population = 150;
    neatm_population *pop = neatm_population_create(&def, 42);
    if (!pop)
        return 1; /* neatm_neat_def_check would say why */
    for (int gen = 0; gen < 200; gen++) {
        neatm_population_evaluate(pop, evaluate_xor, NULL);
        const neatm_genome *best = neatm_population_genome(pop, neatm_population_best_index(pop));
        if (neatm_genome_solved(best)) {
            printf("solved in generation %d: %d hidden nodes, fitness %.3f\n", gen,
                   neatm_genome_count_nodes(best, NEATM_NODE_HIDDEN),
                   neatm_genome_fitness(best));
            break;
        }
        neatm_population_reproduce(pop);
    }
    const neatm_genome *champion = neatm_population_champion(pop);
    neatm_genome_write(champion, stdout);
    neatm_population_destroy(pop);
    return 0;
}
