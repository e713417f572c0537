/* neatm summarize: a results folder's summary.json rebuilt from its run folders. */
#include "cli.h"

static const char usage_summarize[] =
    "usage: neatm summarize DIR\n"
    "\n"
    "Rebuilds DIR/summary.json from DIR/spec.resolved.yaml and every finished run folder\n"
    "DIR/METHOD/run-NN (for runs made with --only on several machines). A run folder of\n"
    "another spec, or whose files do not match their checksums, is left out with a warning.\n";

static int run_summarize(int argc, char **argv)
{
    cli_args a = {0};
    int rc = cli_parse("summarize", usage_summarize, NULL, 0, "DIR", 1, 1, argc, argv, &a);
    const char *dir = a.positional[0];
    cli_free(&a);
    if (rc >= 0)
        return rc;
    neatm_spec spec;
    neatm_diag diag = {0};
    if (neatm_experiment_spec(dir, &spec, &diag)) {
        neatm_diag_print(&diag, stderr);
        neatm_diag_free(&diag);
        return EXIT_USAGE;
    }
    neatm_status status = {0};
    if (neatm_experiment_summarize(&spec, dir, neatm_spec_threads(&spec), stderr, &status))
        return cli_complain("summarize", &status); /* EXIT_WRITE_FAILED */
    printf("%s/summary.json\n", dir);
    return 0;
}

const cli_command cmd_summarize = {"summarize", usage_summarize, run_summarize};
