/* A plugin built against another neatm's task.h, as the registry sees it: a task struct whose
 * size and version are not this neatm's, which its neatm_plugin_init tries to register. */
#include <neatm/neatm.h>

static neatm_eval evaluate_nothing(void *ctx, neatm_network *net, const neatm_genome *g,
                                   neatm_trial *trial)
{
    neatm_eval e = {0.0, 0.0, 0};
    (void)ctx, (void)net, (void)g, (void)trial;
    return e;
}

static const neatm_task old_task = {
    .name = "old_task",
    .struct_size = sizeof(neatm_task) - sizeof(void *), /* one field fewer */
    .version = NEATM_TASK_VERSION - 1,
    .n_inputs = 1,
    .n_outputs = 1,
    .evaluate = evaluate_nothing,
};

NEATM_API int neatm_plugin_init(neatm_status *status)
{
    return neatm_task_register(&old_task, status);
}
