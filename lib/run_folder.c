/* Results folders a run must not write over unasked (see run_folder.h). */
#include "run_folder.h"
#include "neatm/experiment.h"
#include "util.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* What a run writes into its folder DIR/METHOD/run-NN: the finished run's files, and the
 * checkpoint of an unfinished one. */
static const char *const run_files[] = {"run.txt", "generations.csv", "species.csv",
                                        "champion.genome", "checkpoint", NULL};
/* What a run of the whole spec writes into DIR. */
static const char *const folder_files[] = {"summary.json", NULL}; /* spec.resolved.yaml is
                                                                   * written anew anyway */

static int is_dir(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0 && S_ISDIR(st.st_mode); /* a symlink is not followed */
}

static int exists(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
}

typedef struct claim {
    int force, status;
    int found;             /* result files seen */
    char first[512];       /* the first of them, for the message */
    neatm_status *why;
} claim;

/* Found (and with force, removed) a result file. */
static void result_file(claim *c, const char *path)
{
    if (!c->found++)
        snprintf(c->first, sizeof c->first, "%s", path);
    if (c->force && remove(path) != 0 && errno != ENOENT && c->status == NEATM_STATUS_OK) {
        c->status = NEATM_STATUS_IO;
        neatm_status_set(c->why, c->status, "cannot remove %s (for --force): %s", path,
                         strerror(errno));
    }
}

static void claim_files(claim *c, const char *dir, const char *const *names)
{
    for (int i = 0; names[i]; i++) {
        char *path = neatm_path_join(dir, names[i]);
        if (exists(path))
            result_file(c, path);
        free(path);
    }
}

/* A run folder of the whole spec's: with force, also an --only run's lock (no --only run
 * holds it now: the whole spec's run holds the folder alone) and the folder itself, if
 * nothing of anyone else's is left in it. */
static void claim_run_folder(claim *c, const char *dir)
{
    claim_files(c, dir, run_files);
    if (!c->force)
        return;
    neatm_remove_dead_temporaries(dir);
    char *lock = neatm_path_join(dir, ".neatm-lock");
    remove(lock);
    free(lock);
    rmdir(dir);
}

/* Every DIR/METHOD/run-* folder, of any method and any run number. */
static void claim_method_folders(claim *c, const char *out_dir)
{
    DIR *d = opendir(out_dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        char *method_dir = neatm_path_join(out_dir, e->d_name);
        DIR *m = e->d_name[0] != '.' && is_dir(method_dir) ? opendir(method_dir) : NULL;
        struct dirent *r;
        while (m && (r = readdir(m)) != NULL) {
            char *run_dir = neatm_path_join(method_dir, r->d_name);
            if (!strncmp(r->d_name, "run-", 4) && is_dir(run_dir))
                claim_run_folder(c, run_dir);
            free(run_dir);
        }
        if (m) {
            closedir(m);
            if (c->force)
                rmdir(method_dir); /* only if empty */
        }
        free(method_dir);
    }
    closedir(d);
}

int run_folder_claim(const char *out_dir, const char *only_run_dir, int force,
                     neatm_status *status)
{
    claim c;
    memset(&c, 0, sizeof c);
    c.force = force;
    c.status = NEATM_STATUS_OK;
    c.why = status;
    if (only_run_dir) {
        claim_files(&c, only_run_dir, run_files); /* its lock is this run's */
    } else {
        claim_files(&c, out_dir, folder_files);
        claim_method_folders(&c, out_dir);
    }
    if (c.found && !force)
        neatm_error(status, "%s already holds results (%s%s): --resume goes on "
                    "from them, --force deletes them and starts over, or use another --out",
                    only_run_dir ? only_run_dir : out_dir, c.first,
                    c.found > 1 ? " and more" : "");
    return c.found && !force ? NEATM_STATUS_INVALID : c.status;
}
