/* The neatm command: the subcommands' table (each in cli/cmd_*.c, parsed by cli_parse). */
#include "cli.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage_main[] =
    "usage: neatm COMMAND [ARGS]\n"
    "\n"
    "Evolve robot team controllers and sensor morphologies (NEAT, NEAT-M).\n"
    "\n"
    "commands:\n"
    "  run SPEC        run an experiment spec and write its results folder\n"
    "  validate SPEC   check a spec; errors as FILE:LINE:COL: message (exit 2)\n"
    "  show SPEC       print the resolved spec as YAML, every default filled in\n"
    "  bench           simulator and network throughput, as JSON\n"
    "  inspect GENOME  a genome's body and network in words (--dot, --svg FILE)\n"
    "  replay GENOME --spec SPEC   re-evaluate a gathering genome (--svg FILE)\n"
    "  summarize DIR   rebuild DIR/summary.json from its run folders\n"
    "  report DIR...   Figure 2, learning curves, tables and an HTML report (--out REPORT)\n"
    "  help [COMMAND]  this text, or a command's options\n"
    "\n"
    "options: --help, --version\n"
    "Every command reading a spec also takes --set KEY=VALUE (repeatable).\n";

/* argv with every "--option=value" made two arguments, "--option" and "value" (at the first
 * '=', so that "--set=KEY=VALUE" works too): each command's parser then sees one form. The
 * array lives as long as the process (held here, so it is never a leak). */
static char **split_argv;

static char **split_equals(int argc, char **argv, int *new_argc)
{
    char **out = split_argv = malloc((size_t)(2 * argc + 1) * sizeof *out);
    if (!out)
        return argv;
    int n = 0;
    for (int i = 0; i < argc; i++) {
        char *eq = strchr(argv[i], '=');
        if (i > 0 && strncmp(argv[i], "--", 2) == 0 && eq && eq > argv[i] + 2) {
            *eq = '\0';
            out[n++] = argv[i];
            out[n++] = eq + 1;
        } else {
            out[n++] = argv[i];
        }
    }
    out[n] = NULL;
    *new_argc = n;
    return out;
}

int main(int argc, char **argv)
{
    /* Past `ulimit -f` a write then fails with EFBIG, reported with the file's name, instead
     * of the process dying silently. */
    signal(SIGXFSZ, SIG_IGN);
    if (argc < 2) {
        fputs(usage_main, stderr);
        return EXIT_USAGE;
    }
    argv = split_equals(argc, argv, &argc);
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
        fputs(usage_main, stdout);
        return 0;
    }
    if (!strcmp(cmd, "--version")) {
        printf("neatm %s\n", NEATM_VERSION);
        return 0;
    }
    static const cli_command *const commands[] = {&cmd_run,     &cmd_validate, &cmd_show,
                                                   &cmd_bench,   &cmd_inspect,  &cmd_replay,
                                                   &cmd_summarize, &cmd_report};
    enum { N_COMMANDS = sizeof commands / sizeof commands[0] };
    if (!strcmp(cmd, "help")) {
        if (argc <= 2) {
            fputs(usage_main, stdout);
            return 0;
        }
        for (int c = 0; c < N_COMMANDS; c++)
            if (!strcmp(argv[2], commands[c]->name)) {
                fputs(commands[c]->usage, stdout);
                return 0;
            }
        fprintf(stderr, "neatm help: no command '%s' (see 'neatm --help')\n", argv[2]);
        return EXIT_USAGE;
    }
    for (int c = 0; c < N_COMMANDS; c++)
        if (!strcmp(cmd, commands[c]->name))
            return commands[c]->run(argc - 2, argv + 2);
    fprintf(stderr, "neatm: unknown command '%s' (see 'neatm --help')\n", cmd);
    return EXIT_USAGE;
}
