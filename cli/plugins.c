/* Tasks from shared objects (`--plugin FILE`, NEATM_PLUGINS): each is opened once and its
 * neatm_plugin_init registers its tasks, before any command reads a spec, so that every
 * command sees them as it sees the built-in ones. */
#include "plugins.h"
#include "cli.h"

#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

#define MAX_PLUGINS 32

/* The handles initialised so far: a plugin named twice (in NEATM_PLUGINS and by --plugin)
 * registers its tasks once. They stay open: the registry keeps pointers into them. */
static void *opened[MAX_PLUGINS];
static int n_opened;

static int already_initialised(void *handle)
{
    for (int i = 0; i < n_opened; i++)
        if (opened[i] == handle)
            return 1;
    return 0;
}

/* A path without a slash is a file in the current folder, as for any other file argument
 * (dlopen would search the library path for it instead). */
static int load_plugin(const char *path)
{
    char local[4096];
    if (!strchr(path, '/')) {
        snprintf(local, sizeof local, "./%s", path);
        path = local;
    }
    void *handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        fprintf(stderr, "neatm: cannot load plugin %s: %s\n", path, dlerror());
        return -1;
    }
    if (already_initialised(handle))
        return 0;
    if (n_opened == MAX_PLUGINS) {
        fprintf(stderr, "neatm: plugin %s: at most %d plugins can be loaded\n", path,
                MAX_PLUGINS);
        return -1;
    }
    /* POSIX's way from a data pointer to a function pointer (C99 has no cast between them). */
    neatm_plugin_init_fn init;
    void *entry = dlsym(handle, NEATM_PLUGIN_ENTRY);
    memcpy(&init, &entry, sizeof init);
    if (!entry) {
        fprintf(stderr, "neatm: plugin %s has no entry point %s: a plugin defines int "
                        "%s(neatm_status *status), which registers its tasks "
                        "(examples/own_task.c)\n", path, NEATM_PLUGIN_ENTRY, NEATM_PLUGIN_ENTRY);
        return -1;
    }
    neatm_status status = {0};
    if (init(&status)) {
        fprintf(stderr, "neatm: plugin %s refused to load: %s\n", path,
                status.message[0] ? status.message
                                  : "its " NEATM_PLUGIN_ENTRY " failed and said nothing");
        return -1;
    }
    opened[n_opened++] = handle;
    return 0;
}

/* NEATM_PLUGINS: files separated by ':'; empty entries (a trailing ':') are skipped. */
static int load_listed_plugins(const char *list)
{
    char *copy = malloc(strlen(list) + 1);
    if (!copy) {
        fprintf(stderr, "neatm: out of memory\n");
        return -1;
    }
    strcpy(copy, list);
    int rc = 0;
    for (char *p = copy, *end; p && rc == 0; p = end) {
        end = strchr(p, ':');
        if (end)
            *end++ = '\0';
        if (p[0])
            rc = load_plugin(p);
    }
    free(copy);
    return rc;
}

int cli_load_plugins(int *argc, char **argv)
{
    const char *listed = getenv("NEATM_PLUGINS");
    if (listed && load_listed_plugins(listed)) {
        fprintf(stderr, "neatm: (from NEATM_PLUGINS=%s)\n", listed);
        return EXIT_USAGE;
    }
    int kept = 1;
    for (int i = 1; i < *argc; i++) {
        if (strcmp(argv[i], "--plugin") != 0) {
            argv[kept++] = argv[i];
            continue;
        }
        if (i + 1 >= *argc || !argv[i + 1][0]) {
            fprintf(stderr, "neatm: --plugin needs a shared object file (see 'neatm help')\n");
            return EXIT_USAGE;
        }
        if (load_plugin(argv[++i]))
            return EXIT_USAGE;
    }
    argv[kept] = NULL;
    *argc = kept;
    return 0;
}
