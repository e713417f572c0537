#include "exit_status.h"

#include <neatm/neatm.h>

#include <string.h>

/* Every status neatm exits with and what it means, once. */
static const struct {
    int status;
    const char *meaning;
} statuses[] = {
    {EXIT_DONE, "done"},
    {EXIT_WRITE_FAILED, "a file could not be written (the message names it and the reason)"},
    {EXIT_USAGE, "bad input: a spec, genome, checkpoint or results folder refused, or a usage "
                 "error"},
    {EXIT_BUSY, "run: the results folder is in use by another neatm; report: no Python, a "
                "package or the analysis scripts missing"},
    {EXIT_REPLAY_DIFFERS, "replay: the fitness is not the one the run recorded"},
    {EXIT_OUT_OF_MEMORY, "out of memory (the message names the size asked for)"},
    {EXIT_INTERNAL, "a bug: something neatm made itself was refused (the message says what)"},
    {EXIT_INTERRUPTED, "run: interrupted (Ctrl-C or SIGTERM) after a checkpoint; --resume goes "
                       "on"},
};

/* The library's status codes (neatm/status.h) and the exit statuses they are. */
static const struct {
    int code, exit_status;
} of_code[] = {
    {NEATM_STATUS_OK, EXIT_DONE},
    {NEATM_STATUS_IO, EXIT_WRITE_FAILED},
    {NEATM_STATUS_INVALID, EXIT_USAGE},
    {NEATM_STATUS_BUSY, EXIT_BUSY},
    {NEATM_STATUS_UNSUPPORTED, EXIT_USAGE},
    {NEATM_STATUS_OUT_OF_MEMORY, EXIT_OUT_OF_MEMORY},
    {NEATM_STATUS_INTERNAL, EXIT_INTERNAL},
    {NEATM_STATUS_INTERRUPTED, EXIT_INTERRUPTED},
};

int cli_exit_of_status(int code)
{
    for (size_t k = 0; k < sizeof of_code / sizeof of_code[0]; k++)
        if (of_code[k].code == code)
            return of_code[k].exit_status;
    return EXIT_USAGE; /* a code this neatm does not know: a refusal, not a success */
}

/* One meaning, troff-escaped (a '-' would be typeset as a hyphen of another kind), wrapped at
 * spaces to 80 columns under its 5-column status. */
static void write_meaning(FILE *out, const char *meaning)
{
    int column = 5;
    for (const char *word = meaning; *word;) {
        size_t n = strcspn(word, " ");
        if (column > 5 && column + 1 + (int)n > 80) {
            fputs("\n     ", out);
            column = 5;
        } else if (column > 5) {
            fputc(' ', out);
            column++;
        }
        for (size_t k = 0; k < n; k++) {
            if (word[k] == '-')
                fputc('\\', out);
            fputc(word[k], out);
        }
        column += (int)n;
        word += n;
        word += *word == ' ';
    }
    fputc('\n', out);
}

void cli_write_exit_statuses(FILE *out)
{
    fputs(".SH EXIT STATUS\n.nf\n", out);
    for (size_t k = 0; k < sizeof statuses / sizeof statuses[0]; k++) {
        fprintf(out, "%-4d ", statuses[k].status);
        write_meaning(out, statuses[k].meaning);
    }
    fputs(".fi\n", out);
}
