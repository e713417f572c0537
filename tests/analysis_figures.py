"""What the figures must show, checked on matplotlib's objects (test_analysis.sh runs this).

    python3 tests/analysis_figures.py SRC ENV1 ENV3 SINGLE REPORT

ENV1 and ENV3 are results folders of several runs a method, SINGLE one of a single run each,
REPORT a folder `neatm report` wrote. Prints one line per failed check and exits 1 if any.
"""

import os
import struct
import sys

src, env1, env3, single, report = sys.argv[1:6]
sys.path.insert(0, os.path.join(src, "analysis"))
import curves  # noqa: E402
import numpy as np  # noqa: E402
import figure2  # noqa: E402
import plotting  # noqa: E402
from matplotlib.colors import to_hex  # noqa: E402
from results import load  # noqa: E402

failures = []


def check(name, ok):
    if not ok:
        failures.append(name)
        print(f"FAIL: {name}")


def texts(ax):
    return [t.get_text() for t in ax.texts]


# Figure 2 on environments 1 and 3 (three runs a method).
experiments = load([env3, env1])
runs = sum(len(e.runs(m)) for e in experiments for m in e.methods)
fig = figure2.figure(experiments)
check("figure2: one shared legend, none on the panels",
      len(fig.legends) == 1 and all(ax.get_legend() is None for ax in fig.axes))
for ax in fig.axes:
    title = ax.get_title()
    faces = {to_hex(p.get_facecolor()) for p in ax.patches}
    medians = [line for line in ax.lines if line.get_linewidth() == 2.2]
    check(f"figure2 {title}: a median line on every box, in a colour no box has",
          len(medians) == 4 and all(to_hex(m.get_color()) not in faces for m in medians))
    points = sum(len(c.get_offsets()) for c in ax.collections)
    check(f"figure2 {title}: every run a point ({points} of {runs})", points == runs)
    notes = texts(ax)
    check(f"figure2 {title}: n and p above each environment ({notes})",
          len(notes) == 2 and all("n = 3, 3" in t and "p = " in t for t in notes))
    ticks = [t.get_text() for t in ax.get_xticklabels()]
    check(f"figure2 {title}: environments labelled with their block mix ({ticks})",
          ticks == ["env 1's blocks\n0 small, 5 medium, 10 large",
                   "env 3's blocks\n10 small, 5 medium, 0 large"])
    check(f"figure2 {title}: y label", ax.get_ylabel() != "")

fig = figure2.figure(load([single]))
check("figure2: a single run says 'n too small' on the plot",
      all(any("n too small" in t for t in texts(ax)) for ax in fig.axes))

# The learning curves.
fig = curves.figure(experiments)
axes = [ax for ax in fig.axes]
check("curves: four panels an environment", len(axes) == 4 * len(experiments))
check("curves: in a 2 x 2 block each",
      all(ax.get_subplotspec().get_geometry()[:2] == (2, 2) for ax in axes))
check("curves: a y label on every panel", all(ax.get_ylabel() for ax in axes))
titles = [ax.get_title() for ax in axes[:4]]
check(f"curves: range and FOV on panels of their own ({titles})",
      "range" in titles[2] and "FOV" not in titles[2] and "FOV" in titles[3]
      and "range" not in titles[3])
caption = " ".join(t.get_text() for t in fig.texts)
check("curves: the caption says median and interquartile band",
      "median" in caption and "interquartile" in caption)
check("curves: one shared legend, none on the panels",
      len(fig.legends) == 1 and all(ax.get_legend() is None for ax in axes))
neat = plotting.COLORS["neat"]
type_colors = {to_hex(c) for c in curves.SENSOR_COLORS.values()}
method_colors = {to_hex(c) for c in plotting.COLORS.values()}
check("curves: a colour per sensor type, none a method's",
      len(type_colors) == 2 and not type_colors & method_colors)
check(f"curves: the legend names both types and the population mean ({fig.legends[0].texts})",
      {"IR (body)", "ultrasonic (body)", "population mean"}
      <= {t.get_text() for t in fig.legends[0].texts})
for i, ax in enumerate(axes):
    kind = i % 4
    exp = experiments[i // 4]
    lines = ax.get_lines()
    if kind == 0:
        mean = [line for line in lines if line.get_linestyle() == ":"][0]  # NEAT-M's first
        want = np.median(curves.series(exp, "neatm", "mean_fitness"), axis=0)
        check(f"curves panel {i}: the line is the median over runs",
              np.allclose(mean.get_ydata(), want))
        best = [line for line in lines if line.get_linestyle() == "-"]
        check(f"curves panel {i}: best-so-far fitness never falls",
              len(best) == 2 and all((line.get_ydata()[1:] >= line.get_ydata()[:-1]).all()
                                     for line in best))
        continue
    fixed = [line for line in lines if line.get_linestyle() == "-."]
    check(f"curves panel {i}: NEAT's fixed body as reference lines, one a sensor type",
          len(fixed) == 2 and all(len(set(line.get_ydata())) == 1 for line in fixed)
          and {to_hex(line.get_color()) for line in fixed} == type_colors)
    check(f"curves panel {i}: no NEAT curve beside them",
          not any(to_hex(line.get_color()) == neat for line in lines))
    solid = [line for line in lines if line.get_linestyle() == "-"]
    check(f"curves panel {i}: NEAT-M's best team so far, a line a type",
          len(solid) == 2 and {to_hex(line.get_color()) for line in solid} == type_colors)
    dotted = [line for line in lines if line.get_linestyle() == ":"]
    check(f"curves panel {i}: the population's mean sensor counts on the sensor panel only",
          len(dotted) == (2 if kind == 1 else 0))
    if kind == 1:
        check(f"curves panel {i}: whole-number ticks for sensor counts",
              all(float(t).is_integer() for t in ax.get_yticks()))
        # The body of the team holding the best-so-far fitness, found here another way:
        # the first generation up to g with the highest best fitness.
        fit = curves.series(exp, "neatm", "best_fitness")
        ir = curves.series(exp, "neatm", "best_ir_sensors")
        held = np.array([[run_ir[np.argmax(run_fit[:g + 1])] for g in range(len(run_fit))]
                         for run_fit, run_ir in zip(fit, ir)])
        red = [line for line in solid
               if to_hex(line.get_color()) == to_hex(curves.SENSOR_COLORS["ir"])][0]
        check(f"curves panel {i}: the IR count is the best-so-far team's, median over runs",
              np.allclose(red.get_ydata(), np.median(held, axis=0)))
    if kind == 2:
        check(f"curves panel {i}: range in the arena's unit ({ax.get_ylabel()})",
              ax.get_ylabel() == "range (arena side = 1)")


class FakeRuns:
    """Two runs' generations as results.Experiment gives them, for best_team_so_far."""
    def __init__(self, fitness, ir):
        self.data = {k: [{"best_fitness": f, "best_ir_sensors": s} for f, s in zip(fs, ss)]
                     for k, (fs, ss) in enumerate(zip(fitness, ir))}

    def runs(self, method):
        return [{"run": k} for k in self.data]

    def rows(self, method, run):
        return self.data[run]


held = curves.best_team_so_far(FakeRuns([[1, 3, 2, 3, 5], [2, 1, 4, 4, 0]],
                                        [[4, 6, 1, 2, 7], [1, 2, 3, 4, 5]]),
                               "neatm", "best_ir_sensors")
check(f"curves: the body is the team's that first reached the best-so-far fitness ({held})",
      held.tolist() == [[4, 6, 6, 6, 7], [1, 1, 3, 3, 3]])


def png_dpi(path):
    """The dots per inch a PNG's pHYs chunk records (None without one)."""
    with open(path, "rb") as f:
        data = f.read()
    at = data.find(b"pHYs")
    if at < 0:
        return None
    x, y, unit = struct.unpack(">IIB", data[at + 4:at + 13])
    return round(x * 0.0254) if unit == 1 else None


for name in ("figure2", "curves"):
    dpi = png_dpi(os.path.join(report, f"{name}.png"))
    check(f"{name}.png at 300 dpi (it records {dpi})", dpi == 300)
    for ext in ("svg", "pdf"):
        check(f"{name}.{ext} written", os.path.getsize(os.path.join(report, f"{name}.{ext}")) > 0)

print(f"figures: {len(failures)} checks failed")
sys.exit(1 if failures else 0)
