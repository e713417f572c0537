/* The neatm command: the subcommands' table (each in cli/cmd_*.c, parsed by cli_parse). */
#include "cli.h"
#include "plugins.h"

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
    "  replay GENOME   re-evaluate a gathering genome (--spec SPEC: its run's by default; --svg,\n"
    "                  --html FILE)\n"
    "  export GENOME --c FILE   its controller as one C99 file for a robot's firmware\n"
    "  summarize DIR   rebuild DIR/summary.json from its run folders\n"
    "  report DIR...   Figure 2, learning curves, tables and an HTML report (--out REPORT)\n"
    "  help [COMMAND]  this text, or a command's options in full (also: neatm COMMAND --help)\n"
    "  help spec       every spec key: type, default, limits, meaning, unit and source\n"
    "                  (--markdown: docs/spec.md; --man: the man page neatm-spec(5))\n"
    "\n"
    "options of each command (--key=value works as --key value):\n"
    "  run        --runs N  --generations N  --seed N  --threads N  --out DIR\n"
    "             --set KEY=VALUE  --quiet  --resume  --force  --only METHOD:RUN  --mpi\n"
    "  validate   --set KEY=VALUE\n"
    "  show       --set KEY=VALUE\n"
    "  bench      --steps N  --threads N  --seconds S  --case NAME\n"
    "  inspect    --dot  --svg FILE  --role K\n"
    "  replay     --spec SPEC  --seed N  --generation G  --svg FILE  --html FILE\n"
    "             --set KEY=VALUE\n"
    "  export     --c FILE  --spec SPEC\n"
    "  summarize  (none)\n"
    "  report     --out REPORT\n"
    "  every one  --help  --plugin FILE (tasks from a shared object: examples/own_task.c;\n"
    "             NEATM_PLUGINS=FILE:FILE... loads them for every command)\n"
    "  neatm      --help  --version  (neatm help --man: the man page neatm(1))\n";

static const cli_command *const commands[] = {&cmd_run,     &cmd_validate, &cmd_show,
                                               &cmd_bench,   &cmd_inspect,  &cmd_replay,
                                               &cmd_export,  &cmd_summarize, &cmd_report};
enum { N_COMMANDS = sizeof commands / sizeof commands[0] };

/* troff of a usage text: verbatim, with what troff would read as requests or escapes made
 * plain. */
static void write_troff_verbatim(const char *text)
{
    int line_start = 1;
    for (; *text; text++) {
        if (line_start && (*text == '.' || *text == '\''))
            fputs("\\&", stdout);
        if (*text == '\\')
            fputs("\\e", stdout);
        else if (*text == '-')
            fputs("\\-", stdout);
        else
            putchar(*text);
        line_start = *text == '\n';
    }
}

/* The man page neatm(1): the overview, then every command's help. */
static void write_man_page(void)
{
    printf(".TH NEATM 1 \"\" \"neatm %s\" \"User Commands\"\n", NEATM_VERSION);
    puts(".SH NAME\nneatm \\- evolve robot team controllers and sensor morphologies (NEAT, "
         "NEAT\\-M)");
    puts(".SH SYNOPSIS\n.nf");
    write_troff_verbatim(usage_main);
    puts(".fi");
    for (int c = 0; c < N_COMMANDS; c++) {
        printf(".SH %s\n.nf\n", commands[c]->name);
        write_troff_verbatim(commands[c]->usage);
        puts(".fi");
    }
    cli_write_exit_statuses(stdout);
    puts(".SH ENVIRONMENT\n.TP\nNEATM_PYTHON\nthe Python `neatm report` runs (else the .venv "
         "scripts/setup.sh makes, else python3)\n.TP\nOMP_NUM_THREADS\nthe threads of "
         "`threads: 0` (every core by default); results are the same for any count\n.TP\n"
         "NEATM_PLUGINS\nshared objects whose tasks every command loads, separated by ':', "
         "as \\-\\-plugin FILE does (each defines neatm_plugin_init, include/neatm/task.h)\n.TP\n"
         "NEATM_NO_SKIP\nthe test scripts fail a suite that cannot run instead of skipping it");
    puts(".SH FILES\n.TP\nDIR/spec.resolved.yaml, DIR/summary.json\nthe spec a results "
         "folder was made with, and its summary\n.TP\nDIR/METHOD/run\\-NN/\ngenerations.csv, "
         "champion.genome, run.txt (a finished run), checkpoint (an unfinished one)\n.TP\n"
         "PREFIX/share/neatm/specs\nthe paper's specs (table2_env1.spec ...; original/: the "
         "authors' code's reading), looked in by include:\n.TP\nPREFIX/share/neatm/analysis\n"
         "the scripts `neatm report` runs");
    puts(".SH EXAMPLES\n.nf\n"
         "neatm run specs/quick.spec                       # a small experiment, both methods\n"
         "neatm run specs/table2_env1.spec \\-\\-only neatm:3 \\-\\-threads 1 \\-\\-resume\n"
         "neatm report results/table2_env1 \\-\\-out report   # Figure 2, curves, tests\n"
         "neatm replay results/quick/neatm/run\\-00/champion.genome \\-\\-html champion.html\n"
         "neatm export results/quick/neatm/run\\-00/champion.genome \\-\\-c controller.c\n"
         "neatm show specs/original/table2_env1.spec        # every key, resolved\n"
         ".fi");
    puts(".SH SEE ALSO\nneatm\\-spec(5): every spec key and the language (also `neatm help spec`)");
}

/* neatm help spec [--markdown | --man]: the key reference, as text, docs/spec.md or
 * neatm-spec(5). */
static int write_spec_help(int markdown, int man)
{
    if (markdown && man)
        return usage_error("help", "%s: help spec takes --markdown or --man, not both", "spec");
    if (markdown) {
        puts("# Spec keys\n\nGenerated by `neatm help spec --markdown` (a test fails "
             "when this file is stale):\ndo not edit; the keys' tables in lib/ are "
             "the source.");
        neatm_spec_write_reference(stdout, NEATM_REFERENCE_MARKDOWN);
    } else if (man) {
        printf(".TH NEATM-SPEC 5 \"\" \"neatm %s\" \"File Formats\"\n"
               ".SH NAME\nneatm\\-spec \\- the keys of a neatm experiment spec\n"
               ".SH DESCRIPTION\nA spec is YAML: `neat:` then `  population: 150` "
               "sets neat.population; \\-\\-set neat.population=150 sets it from "
               "the command line.\n",
               NEATM_VERSION);
        neatm_spec_write_reference(stdout, NEATM_REFERENCE_MAN);
    } else {
        fputs("Every spec key: KEY = DEFAULT (TYPE: LIMITS), then its meaning, unit and\n"
              "source. Set one in a spec (`neat:` then `  population: 150`) or with\n"
              "--set neat.population=150.\n",
              stdout);
        neatm_spec_write_reference(stdout, NEATM_REFERENCE_TEXT);
    }
    return 0;
}

static const char usage_help[] =
    "usage: neatm help [COMMAND] [--man]\n"
    "       neatm help spec [--markdown | --man]\n"
    "\n"
    "Without COMMAND the overview (--man: the man page neatm(1)); with one its options in\n"
    "full; `spec` every spec key (--markdown: docs/spec.md; --man: neatm-spec(5)).\n";

static int run_help(int argc, char **argv)
{
    cli_args a = {0};
    int man = 0, markdown = 0;
    const cli_option options[] = {{"--man", CLI_FLAG, NULL, &man, NULL, 0, 0},
                                  {"--markdown", CLI_FLAG, NULL, &markdown, NULL, 0, 0}};
    int rc = cli_parse("help", usage_help, options, (int)(sizeof options / sizeof options[0]),
                       "COMMAND", 0, 1, argc, argv, &a);
    const char *topic = a.n_positional ? a.positional[0] : NULL;
    cli_free(&a);
    if (rc >= 0)
        return rc;
    if (topic && !strcmp(topic, "spec"))
        return write_spec_help(markdown, man);
    if (markdown)
        return usage_error("help", "%s: only help spec takes --markdown or --man",
                           "--markdown");
    if (!topic) {
        if (man)
            write_man_page();
        else
            fputs(usage_main, stdout);
        return 0;
    }
    if (man)
        return usage_error("help", "%s: help spec takes --markdown or --man; the man page "
                                   "neatm(1) is `neatm help --man`", "--man");
    for (int c = 0; c < N_COMMANDS; c++)
        if (!strcmp(topic, commands[c]->name)) {
            fputs(commands[c]->usage, stdout);
            return 0;
        }
    fprintf(stderr, "neatm help: no command '%s' (see 'neatm --help')\n", topic);
    return EXIT_USAGE;
}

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

/* The library never prints: on out of memory it calls this, which says so and ends. */
static void out_of_memory(void *ctx, size_t size)
{
    (void)ctx;
    if (size)
        fprintf(stderr, "neatm: out of memory (asked for %zu bytes)\n", size);
    else
        fputs("neatm: out of memory\n", stderr);
    exit(EXIT_OUT_OF_MEMORY);
}

int main(int argc, char **argv)
{
    neatm_set_out_of_memory(out_of_memory, NULL);
    /* Past `ulimit -f` a write then fails with EFBIG, reported with the file's name, instead
     * of the process dying silently. */
    signal(SIGXFSZ, SIG_IGN);
    if (argc < 2) {
        fputs(usage_main, stderr);
        return EXIT_USAGE;
    }
    argv = split_equals(argc, argv, &argc);
    /* Before any command reads a spec: a plugin's task is then as the built-in ones. */
    int plugins = cli_load_plugins(&argc, argv);
    if (plugins)
        return plugins;
    if (argc < 2) {
        fputs(usage_main, stderr);
        return EXIT_USAGE;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
        fputs(usage_main, stdout);
        return 0;
    }
    if (!strcmp(cmd, "--version")) {
        printf("neatm %s\n", NEATM_VERSION);
        return 0;
    }
    if (!strcmp(cmd, "help"))
        return run_help(argc - 2, argv + 2);
    for (int c = 0; c < N_COMMANDS; c++)
        if (!strcmp(cmd, commands[c]->name))
            return commands[c]->run(argc - 2, argv + 2);
    fprintf(stderr, "neatm: unknown command '%s' (see 'neatm --help')\n", cmd);
    return EXIT_USAGE;
}
