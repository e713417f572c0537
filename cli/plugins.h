/* Tasks loaded from shared objects into the neatm command (docs: README, "A task as a
 * plugin"). */
#ifndef NEATM_CLI_PLUGINS_H
#define NEATM_CLI_PLUGINS_H

/* Loads the plugins NEATM_PLUGINS lists, then those of every `--plugin FILE` in argv[1..],
 * which it takes out of argv (the command's own parser never sees them). Returns 0, or
 * EXIT_USAGE having said which plugin failed and why: a file that does not load, one without
 * the entry point, one whose entry point refuses (a task of another neatm's task.h). */
int cli_load_plugins(int *argc, char **argv);

#endif
