#include "progress.h"

#include <stdlib.h>
#include <string.h>

progress_display progress_display_for(FILE *out, int tty)
{
    progress_display d;
    memset(&d, 0, sizeof d);
    d.out = out;
    d.tty = tty;
    return d;
}

static void format_duration(double s, char *buf, size_t size)
{
    long t = (long)(s + 0.5);
    if (t >= 3600)
        snprintf(buf, size, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    else
        snprintf(buf, size, "%ld:%02ld", t / 60, t % 60);
}

/* Time left from the generations done so far against the most there can be (a run that
 * stops when solved makes fewer). */
static void time_left(const neatm_progress *p, char *buf, size_t size)
{
    double done = (double)p->job * p->generations + p->generation + 1;
    double total = (double)p->jobs * p->generations;
    format_duration(p->elapsed_seconds / done * (total - done), buf, size);
}

static void remember_run(progress_display *d, const neatm_progress *p)
{
    progress_method *m = NULL;
    for (int i = 0; i < d->n_methods && !m; i++)
        if (!strcmp(d->methods[i].name, p->method))
            m = &d->methods[i];
    if (!m) {
        if (d->n_methods == NEATM_MAX_METHODS)
            return;
        m = &d->methods[d->n_methods++];
        m->name = p->method;
    }
    double *grown = realloc(m->best, (size_t)(m->runs + 1) * sizeof *grown);
    if (!grown)
        return; /* the table is a courtesy: the results are in the folder */
    m->best = grown;
    m->best[m->runs++] = p->best_fitness;
    m->solved += p->solved;
    m->best_sum_generations += p->generation + 1;
}

/* Runs named as their folders and --only name them: METHOD/run-NN, counted from 0. */
static void show_live_line(progress_display *d, const neatm_progress *p)
{
    char left[32];
    time_left(p, left, sizeof left);
    double done = (double)p->job * p->generations + p->generation + 1;
    int width = 20, filled = (int)(width * done / ((double)p->jobs * p->generations));
    fprintf(d->out,
            "\r\033[K[%.*s%*s] %s/run-%02d (of %d)  gen %d/%d  best %.4g  mean %.4g%s  left <= %s",
            filled, "####################", width - filled, "", p->method, p->run, p->runs,
            p->generation + 1, p->generations, p->best_fitness, p->mean_fitness,
            p->solved ? "  solved" : "", left);
    d->drew_line = 1;
    if (p->job + 1 == p->jobs && p->run_finished) {
        fputc('\n', d->out);
        d->drew_line = 0;
    }
}

/* One line per generation, every field named, for logs and grep. */
static void show_log_line(progress_display *d, const neatm_progress *p)
{
    char left[32], sensors[16];
    time_left(p, left, sizeof left);
    if (p->best_sensors < 0)
        snprintf(sensors, sizeof sensors, "-");
    else
        snprintf(sensors, sizeof sensors, "%d", p->best_sensors);
    fprintf(d->out,
            "%s/run-%02d gen %d/%d: best %.6g, mean %.6g, species %d, hidden %d (mean %.2f), "
            "sensors %s, %.3g s/gen, left <= %s\n",
            p->method, p->run, p->generation + 1, p->generations, p->best_fitness,
            p->mean_fitness, p->species, p->best_hidden, p->mean_hidden, sensors,
            p->generation_seconds, left);
    if (p->run_finished) {
        char elapsed[32];
        format_duration(p->elapsed_seconds, elapsed, sizeof elapsed);
        fprintf(d->out, "%s/run-%02d (of %d): %d generations, best fitness %.6g%s (elapsed %s)\n",
                p->method, p->run, p->runs, p->generation + 1, p->best_fitness,
                p->solved ? ", solved" : "", elapsed);
    }
}

void progress_show(void *ctx, const neatm_progress *p)
{
    progress_display *d = ctx;
    if (p->run_finished)
        remember_run(d, p);
    if (d->tty)
        show_live_line(d, p);
    else
        show_log_line(d, p);
    fflush(d->out);
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void progress_finish(progress_display *d)
{
    if (d->drew_line)
        fputc('\n', d->out);
    d->drew_line = 0;
    if (d->n_methods == 0)
        return;
    fprintf(d->out, "the runs finished now:\n%-8s %5s %7s %12s %12s %12s %10s\n", "method",
            "runs", "solved", "best: min", "median", "max", "mean gens");
    for (int i = 0; i < d->n_methods; i++) {
        progress_method *m = &d->methods[i];
        qsort(m->best, (size_t)m->runs, sizeof *m->best, by_value);
        int h = m->runs / 2;
        double median = m->runs % 2 ? m->best[h] : (m->best[h - 1] + m->best[h]) / 2;
        fprintf(d->out, "%-8s %5d %7d %12.6g %12.6g %12.6g %10.1f\n", m->name, m->runs,
                m->solved, m->best[0], median, m->best[m->runs - 1],
                m->best_sum_generations / m->runs);
        free(m->best);
        m->best = NULL;
    }
    fflush(d->out);
}
