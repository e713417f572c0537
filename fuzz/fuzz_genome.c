/* libFuzzer harness: the genome reader on arbitrary bytes; what it accepts must compile. */
#include "neatm/neatm.h"

#include <stdint.h>
#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0)
        return 0;
    FILE *in = fmemopen((void *)data, size, "r");
    if (!in)
        return 0;
    char err[256];
    neatm_genome *g = neatm_genome_read(in, err, sizeof err);
    fclose(in);
    if (g) {
        /* An accepted genome may still be cyclic or odd: compiling and running it must not
         * crash (the network ignores what it cannot order). */
        neatm_network *net = neatm_network_compile(g, 4.9);
        double inputs[64] = {0}, outputs[64];
        if (net->n_inputs <= 64 && net->n_outputs <= 64)
            neatm_network_activate(net, inputs, net->n_inputs, outputs, net->n_outputs);
        neatm_network_destroy(net);
        neatm_genome_destroy(g);
    }
    return 0;
}
