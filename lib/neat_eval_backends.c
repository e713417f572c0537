/* The evaluation backends: MPI once started (its ranks' shares on the backends below), else
 * one thread runs serially, more with OpenMP. */
#include "neat_eval.h"

#include <stddef.h>

const eval_backend *const eval_backends[] = {
    &eval_mpi,
    &eval_serial,
    &eval_openmp,
};
const int eval_n_backends = (int)(sizeof eval_backends / sizeof eval_backends[0]);

const eval_backend *eval_backend_after(const eval_backend *b, int threads)
{
    int k = 0;
    if (b)
        while (k < eval_n_backends && eval_backends[k++] != b)
            ;
    for (; k < eval_n_backends; k++)
        if (eval_backends[k]->accepts(threads))
            return eval_backends[k];
    return &eval_serial;
}

const eval_backend *eval_backend_for(int threads)
{
    return eval_backend_after(NULL, threads);
}
