/* A shared object that is not a neatm plugin: it defines no neatm_plugin_init (it misspells
 * it), so that `neatm --plugin` must refuse it by name. */
int neatm_plugin_inits(void);

int neatm_plugin_inits(void)
{
    return 0;
}
