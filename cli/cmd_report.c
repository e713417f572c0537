/* neatm report: the analysis scripts on results folders. Its arguments are report.py's, so
 * they go to it as they are (only --help is neatm's). */
#include "cli.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char usage_report[] =
    "usage: neatm report DIR... [--out REPORT]\n"
    "\n"
    "Writes a report on results folders of gathering runs (e.g. one per environment) to\n"
    "REPORT (default: report): the paper's Figure 2 (figure2.png at 300 dpi, .svg, .pdf), the\n"
    "learning curves (curves.png, .svg, .pdf), the task performance (beside the paper's for a\n"
    "folder at its scale) and the tests (table.md), what made each folder (neatm commits,\n"
    "spec fingerprint, seed), every generation of every run in long format (generations.csv), and\n"
    "all of it as report.md and as one self-contained report.html.\n"
    "It runs the analysis scripts (report.py) with a Python that has numpy, scipy and\n"
    "matplotlib: $NEATM_PYTHON, else the .venv that scripts/setup.sh makes in the source\n"
    "tree (the one beside the scripts, else the one neatm was built from), else python3 on\n"
    "PATH. The scripts are those installed with neatm\n"
    "(PREFIX/share/neatm/analysis), else the source tree's.\n"
    "exit status: 0 done, 1 could not write, 2 usage or not a results folder, 3 Python, a\n"
    "package or the scripts missing\n";

/* DIR/NAME if it is a file we can read (or run, for mode X_OK), in buf. */
static int usable_file(char *buf, size_t size, const char *dir, const char *name, int mode)
{
    int n = snprintf(buf, size, "%s/%s", dir, name);
    return n > 0 && (size_t)n < size && access(buf, mode) == 0;
}

/* The folder of the running binary, or "." if it cannot be told. */
static void binary_dir(char *buf, size_t size)
{
    ssize_t n = readlink("/proc/self/exe", buf, size - 1);
    char *slash = NULL;
    if (n > 0) {
        buf[n] = '\0';
        slash = strrchr(buf, '/');
    }
    if (slash)
        *slash = '\0';
    else
        snprintf(buf, size, ".");
}

/* The analysis scripts: installed beside the binary (PREFIX/bin/neatm and
 * PREFIX/share/neatm/analysis), else the source tree's (a binary in the build tree), else
 * where meson install put them. The folder goes to dir; the folders looked in to tried. */
static int find_analysis(char *dir, size_t size, char *tried, size_t tried_size)
{
    char bin[3900], candidates[3][4096], script[4200];
    binary_dir(bin, sizeof bin);
    snprintf(candidates[0], sizeof candidates[0], "%s/../%s/analysis", bin,
             NEATM_DATADIR_FROM_PREFIX);
    snprintf(candidates[1], sizeof candidates[1], "%s/analysis", NEATM_SOURCE_DIR);
    snprintf(candidates[2], sizeof candidates[2], "%s/analysis", NEATM_INSTALLED_DATADIR);
    tried[0] = '\0';
    for (int i = 0; i < 3; i++) {
        size_t length = strlen(candidates[i]);
        if (length < size && usable_file(script, sizeof script, candidates[i], "report.py", R_OK)) {
            memcpy(dir, candidates[i], length + 1);
            return 0;
        }
        size_t used = strlen(tried);
        snprintf(tried + used, tried_size - used, "%s%s", used ? ", " : "", candidates[i]);
    }
    return -1;
}

static int run_report(int argc, char **argv)
{
    if (argc >= 1 && (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h"))) {
        fputs(usage_report, stdout);
        return 0;
    }
    if (argc == 0)
        return usage_error("report", "%s", "expects at least one results folder DIR");
    char analysis[4096], tried[3 * 4096 + 8], script[4200], venv[4200];
    if (find_analysis(analysis, sizeof analysis, tried, sizeof tried)) {
        fprintf(stderr, "neatm report: cannot find the analysis scripts (report.py) in %s: "
                        "install neatm with meson install, or run it from its build tree\n",
                tried);
        return EXIT_NO_PYTHON;
    }
    snprintf(script, sizeof script, "%s/report.py", analysis);
    /* The Python: $NEATM_PYTHON, else scripts/setup.sh's .venv beside the scripts' folder
     * (the source tree's), else the .venv of the source tree neatm was built from (an
     * installed neatm on the machine that built it), else python3 on PATH. */
    const char *python = getenv("NEATM_PYTHON");
    const char *from = python && python[0] ? "NEATM_PYTHON's " : "";
    if (!from[0]) {
        python = "python3";
        if (usable_file(venv, sizeof venv, analysis, "../.venv/bin/python3", X_OK) ||
            usable_file(venv, sizeof venv, NEATM_SOURCE_DIR, ".venv/bin/python3", X_OK))
            python = venv;
    }
    char **args = malloc((size_t)(argc + 3) * sizeof *args);
    if (!args) {
        fprintf(stderr, "neatm report: out of memory\n");
        return EXIT_OUT_OF_MEMORY;
    }
    args[0] = (char *)python;
    args[1] = script;
    for (int i = 0; i < argc; i++)
        args[2 + i] = argv[i];
    args[argc + 2] = NULL;
    fflush(stdout);
    execvp(python, args); /* returns only if Python could not be run */
    fprintf(stderr, "neatm report: cannot run %sPython '%s': %s (install python3 with "
                    "scripts/setup.sh, or set NEATM_PYTHON)\n", from, python, strerror(errno));
    free(args);
    return EXIT_NO_PYTHON;
}

const cli_command cmd_report = {"report", usage_report, run_report};
