/* Shared by the harnesses: turn fuzzer bytes into a file whose checksums hold, so that the
 * fuzzer gets past them into the parsers and checks behind them. An input whose first byte is
 * odd is a body: the rest, with each "neatm-genome 1 ... end" block's own checksum rewritten
 * in place (where its 16 digits are there) and, for a whole file, a checksum line appended
 * over everything. Other inputs go in as they are. */
#ifndef NEATM_FUZZ_RESEAL_H
#define NEATM_FUZZ_RESEAL_H

#include "util.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GENOME_START "neatm-genome 1\n"
#define GENOME_SUM "\nend\nchecksum "

/* Inner genomes: each block's checksum over its lines up to "end\n", as the writer makes it. */
static void reseal_genomes(char *text, size_t len)
{
    for (char *g = strstr(text, GENOME_START); g; g = strstr(g + 1, GENOME_START)) {
        char *sum = strstr(g, GENOME_SUM);
        if (!sum)
            return;
        sum += strlen("\nend\n");
        char *digits = sum + strlen("checksum ");
        if ((size_t)(digits - text) + 16 > len)
            return;
        char hex[17];
        snprintf(hex, sizeof hex, "%016llx",
                 (unsigned long long)neatm_fnv1a(NEATM_FNV_OFFSET, g, (size_t)(sum - g)));
        memcpy(digits, hex, 16);
    }
}

/* The file the harness reads, NUL-terminated; *len its length. Caller frees. */
static char *resealed(const uint8_t *data, size_t size, int whole_file_sum, size_t *len)
{
    if (size == 0 || !(data[0] & 1)) {
        char *text = malloc(size + 1);
        memcpy(text, data, size);
        text[size] = '\0';
        *len = size;
        return text;
    }
    size_t n = size - 1;
    char *text = malloc(n + 32);
    memcpy(text, data + 1, n);
    text[n] = '\0';
    /* strstr stops at a NUL byte: what lies past one is left as the fuzzer made it. */
    reseal_genomes(text, n);
    if (whole_file_sum)
        n += (size_t)snprintf(text + n, 32, "checksum %016llx\n",
                              (unsigned long long)neatm_fnv1a(NEATM_FNV_OFFSET, text, n));
    *len = n;
    return text;
}

#endif
