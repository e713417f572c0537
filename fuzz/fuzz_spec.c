/* libFuzzer harness: the spec loader on arbitrary bytes (as a file, so includes resolve). */
#include "neatm/neatm.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    snprintf(path, sizeof path, "/tmp/neatm-fuzz-%ld.spec", (long)getpid());
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fwrite(data, 1, size, f);
    fclose(f);
    neatm_spec spec;
    neatm_diag diag = {0};
    if (neatm_spec_load(path, NULL, 0, &spec, &diag) == 0) {
        FILE *out = fopen("/dev/null", "w");
        neatm_spec_write(&spec, out); /* what loads must also print */
        fclose(out);
    }
    neatm_diag_free(&diag);
    remove(path);
    return 0;
}
