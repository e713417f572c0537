/* libFuzzer harness: the checkpoint reader on arbitrary bytes (a population of 6, XOR). Inputs
 * whose first byte is odd are taken as a checkpoint's body and given correct checksums, its
 * own and its genomes' (reseal.h), so that the fuzzer also gets past them into the parsers;
 * the others go in as they are. */
#include "neatm/neatm.h"
#include "reseal.h"
#include "run_results.h"
#include "util.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    neatm_status err = {0};
    snprintf(path, sizeof path, "/tmp/neatm-fuzz-%ld.checkpoint", (long)getpid());
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    size_t len;
    char *text = resealed(data, size, 1, &len);
    fwrite(text, 1, len, f);
    free(text);
    fclose(f);
    neatm_neat_def def = neatm_default_neat_def();
    def.population = 6;
    run_state st;
    memset(&st, 0, sizeof st);
    st.rows = neatm_xmalloc(50 * sizeof *st.rows);
    st.generation_ms = neatm_xmalloc(50 * sizeof *st.generation_ms);
    st.champion = neatm_genome_create();
    run_record rec;
    memset(&rec, 0, sizeof rec);
    rec.seed = 42;
    long long evaluations;
    neatm_population *pop = NULL;
    run_columns cols = run_columns_of(neatm_task_find("xor"), &def);
    if (checkpoint_load(path, &def, &cols, 50, &st, &rec, &evaluations, &pop, &err) == 0)
        neatm_population_destroy(pop);
    free(st.rows);
    free(st.generation_ms);
    free(st.species);
    free(st.species_generation);
    neatm_genome_destroy(st.champion);
    remove(path);
    return 0;
}
