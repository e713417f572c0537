/* neatm validate and neatm show: a spec checked, and resolved. */
#include "cli.h"

#include <stdlib.h>

static const char usage_validate[] =
    "usage: neatm validate SPEC [--set KEY=VALUE]...\n"
    "\n"
    "Checks SPEC and everything it includes. Prints every error as FILE:LINE:COL: message\n"
    "and exits 2 if there is any, else prints 'SPEC: ok' and exits 0.\n";

static const char usage_show[] =
    "usage: neatm show SPEC [--set KEY=VALUE]...\n"
    "\n"
    "Prints the resolved spec as YAML: includes merged, overrides applied, every default\n"
    "filled in. Saved to a file, the output validates and shows the same.\n";

/* The spec named on the command line, with its --set overrides: 0, or the exit status. */
static int spec_command(const char *command, const char *usage, int argc, char **argv,
                        neatm_spec *spec, const char **path)
{
    cli_args a = {0};
    const cli_option options[] = {{"--set", CLI_SET, "KEY=VALUE", NULL, NULL, 0, 0}};
    int rc = cli_parse(command, usage, options, 1, "SPEC", 1, 1, argc, argv, &a);
    if (rc < 0) {
        *path = a.positional[0]; /* an argument: it outlives a */
        rc = load_spec(*path, &a, spec) ? EXIT_USAGE : -1;
    }
    cli_free(&a);
    return rc;
}

static int run_validate(int argc, char **argv)
{
    neatm_spec spec;
    const char *path = NULL;
    int rc = spec_command("validate", usage_validate, argc, argv, &spec, &path);
    if (rc >= 0)
        return rc;
    printf("%s: ok\n", path);
    return 0;
}

static int run_show(int argc, char **argv)
{
    neatm_spec spec;
    const char *path = NULL;
    int rc = spec_command("show", usage_show, argc, argv, &spec, &path);
    if (rc >= 0)
        return rc;
    neatm_spec_write(&spec, stdout);
    return 0;
}

const cli_command cmd_validate = {"validate", usage_validate, run_validate};
const cli_command cmd_show = {"show", usage_show, run_show};
