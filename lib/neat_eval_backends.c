/* The evaluation backends: one thread runs serially, more with OpenMP. */
#include "neat_eval.h"

#include <stddef.h>

const eval_backend *const eval_backends[] = {
    &eval_serial,
    &eval_openmp,
};
const int eval_n_backends = (int)(sizeof eval_backends / sizeof eval_backends[0]);

const eval_backend *eval_backend_for(int threads)
{
    for (int k = 0; k < eval_n_backends; k++)
        if (eval_backends[k]->accepts(threads))
            return eval_backends[k];
    return &eval_serial;
}
