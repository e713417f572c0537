/* The neatm command's pieces: one argument parser, the helpers the subcommands share, and
 * the subcommands (one file each, cli/cmd_*.c). */
#ifndef NEATM_CLI_H
#define NEATM_CLI_H

#include "exit_status.h"

#include <neatm/neatm.h>

#include <stdio.h>

/* What an option does with its value. */
typedef enum cli_kind {
    CLI_FLAG,    /* no value: *(int *)target = 1 */
    CLI_TEXT,    /* *(const char **)target = the value, which may not be empty */
    CLI_COUNT,   /* *(long long *)target = the value, an integer in [lo, hi] */
    CLI_UNSIGNED, /* the cli_unsigned at target: an integer in [0, its max], and given */
    CLI_SET,     /* a spec override KEY=VALUE */
    CLI_KEY      /* the spec override key=VALUE */
} cli_kind;

/* An unsigned value up to 2^64 - 1 (a seed), and whether the command line gave it. */
typedef struct cli_unsigned {
    unsigned long long value, max;
    int given;
} cli_unsigned;

typedef struct cli_option {
    const char *name;            /* "--out" */
    cli_kind kind;
    const char *value;           /* what the value is, for messages: "a folder" */
    void *target;
    const char *key;             /* CLI_KEY: the spec key */
    long long lo, hi;            /* CLI_COUNT */
} cli_option;

#define CLI_MAX_POSITIONAL 4

/* What a command line gave besides its options' targets. */
typedef struct cli_args {
    const char *positional[CLI_MAX_POSITIONAL];
    int n_positional;
    const char **overrides;      /* --set and CLI_KEY options, in order */
    int n_overrides;
    char **owned;
    int n_owned;
} cli_args;

/* The one parser of every subcommand: argv after `neatm COMMAND` ("--option=value" already
 * split), its options, and positional arguments named `positional` ("SPEC"), at least
 * min_positional and at most max_positional of them. --help and -h print usage. Returns -1
 * to go on, else the exit status (0 after --help; EXIT_USAGE, having said why). */
int cli_parse(const char *command, const char *usage, const cli_option *options, int n_options,
              const char *positional, int min_positional, int max_positional, int argc,
              char **argv, cli_args *a);
void cli_free(cli_args *a);
/* "neatm COMMAND: <fmt with arg> (see 'neatm COMMAND --help')" on stderr; EXIT_USAGE. */
int usage_error(const char *command, const char *fmt, const char *arg);

/* "neatm COMMAND: " and the status as neatm_status_print puts it ("FILE:LINE: message"), on
 * stderr: how every command says why the library refused. Returns the status's exit status
 * (cli_exit_of_status). */
int cli_complain(const char *command, const neatm_status *status);

/* The spec at path with the overrides, or -1 having printed the errors. */
int load_spec(const char *path, const cli_args *a, neatm_spec *spec);
neatm_genome *load_genome_or_complain(const char *command, const char *path);
/* DIR/spec.resolved.yaml for a genome at DIR/METHOD/run-NN/FILE, if it exists; newly
 * allocated, or NULL. */
char *cli_results_folder_spec(const char *genome_path);
/* Write a file through a temporary name, so a failure leaves nothing half-written. */
int write_file_atomically(const char *path, int (*draw)(FILE *, void *), void *ctx);

/* The subcommands and their help. */
typedef struct cli_command {
    const char *name;
    const char *usage;
    int (*run)(int argc, char **argv);
} cli_command;
extern const cli_command cmd_run, cmd_validate, cmd_show, cmd_bench, cmd_inspect, cmd_replay,
    cmd_export, cmd_summarize, cmd_report;

#endif
