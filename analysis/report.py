#!/usr/bin/env python3
"""One report from `neatm run` results folders (what `neatm report` runs).

    python3 analysis/report.py RESULTS... [--out DIR]

Writes to DIR (default: report): figure2.png / .svg / .pdf (the paper's Figure 2),
best_teams.md (each run's best team and cost, beside the paper's fittest teams),
curves.png / .svg / .pdf (the learning curves), table.md (task performance, beside the paper's
for a folder at the paper's scale, and the tests), generations.csv (every generation of every run, long format), report.md (all
of it in Markdown, the figures linked) and report.html (the same in one self-contained page, the
figures inlined). Every file is written under a temporary name and renamed.
Exit status: 0 done, 1 could not write, 2 not a results folder, 3 a Python package is missing.
"""

import argparse
import base64
import html
import importlib.util
import os
import sys
import time

REQUIRED = ["numpy", "scipy", "matplotlib"]  # analysis/requirements.txt
EXIT_CANNOT_WRITE, EXIT_BAD_RESULTS, EXIT_MISSING_PACKAGE = 1, 2, 3


def fail(code, message):
    print(f"neatm report: {message}", file=sys.stderr)
    sys.exit(code)


def check_packages():
    missing = [p for p in REQUIRED if importlib.util.find_spec(p) is None]
    if missing:
        here = os.path.dirname(os.path.abspath(__file__))
        fail(EXIT_MISSING_PACKAGE,
             f"the Python at {sys.executable} lacks {', '.join(missing)}: run "
             f"scripts/setup.sh (it makes .venv), or `{sys.executable} -m pip install -r "
             f"{os.path.join(here, 'requirements.txt')}`, or set NEATM_PYTHON to a Python "
             "that has them")


# Before the modules that import them, so that a missing package gets a message, not a trace.
check_packages()
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import best_teams  # noqa: E402
import curves  # noqa: E402
import figure2  # noqa: E402
import results  # noqa: E402
from results import METHOD_NAMES  # noqa: E402


def runs_of(n):
    return f"{n} run" if n == 1 else f"{n} runs"


def describe(exp):
    """A results folder in one line: its environment, block mix, runs and generations."""
    counts = ", ".join(f"{runs_of(len(exp.runs(m)))} of {METHOD_NAMES.get(m, m)}"
                       for m in exp.methods)
    gens = exp.summary.get("generations", "?")
    return (f"`{exp.folder}`: {exp.label}, {exp.mix} blocks; {counts}; {gens} generations. "
            f"Made by: {exp.provenance()}")


FIGURE2_CAPTION = (
    "Figure 2 of the paper from these runs: per environment and method, each run's average "
    "team fitness (its last generation's mean) and maximum (its best team), normalised as in "
    "equation (2). Boxes: quartiles, black line: median, whiskers: 1.5 IQR, points: the runs. "
    "n: runs per method (NEAT-M, NEAT); p: two-tailed Welch t-test, uncorrected, * p < 0.05.")
TABLE_CAPTION = (
    "Task performance, beside the paper's (section VI) for a folder at its scale, then per environment and fitness the "
    "difference of the means (NEAT-M - NEAT) with its 95% confidence interval, Welch's t-test "
    "and the Mann-Whitney U test, two-tailed, their p values raw and (in brackets) after Holm's "
    "correction over every comparison of the table; a method is better when both corrected p "
    "are below 0.05 (either way; 'neither' when not, 'n too small' with fewer than two runs a "
    "method).")


BEST_CAPTION = (
    "Each run's best team: its fitness, task performance and the generation it appeared in, "
    "its champion's body and the run's core-hours (its generations' wall-clock seconds times "
    "the spec's threads: more than its CPU time on a shared core); beside a folder of the paper's environment at its scale, the paper's own "
    "description of its fittest NEAT-M team (section VI); and each folder's cost in "
    "core-hours. Also best_teams.md.")


def sections(experiments, table_md, best_md):
    """The report as (kind, content) pieces, written out as Markdown and as HTML."""
    return [
        ("h1", "neatm report"),
        ("p", "Written " + time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()) + " by neatm "
              "report from the folders below, each with what made it."),
        ("p", "Results folders:"),
        ("ul", [describe(e) for e in experiments]),
        ("h2", "Figure 2: fitness per environment"),
        ("img", ("figure2.png", "Figure 2: box plots of the runs' average and maximum fitness")),
        ("p", FIGURE2_CAPTION + " Also figure2.svg and figure2.pdf."),
        ("h2", "Results beside the paper, and the tests"),
        ("p", TABLE_CAPTION),
        ("table", table_md),
        ("h2", "Best teams and cost"),
        ("p", BEST_CAPTION),
        ("md", best_md),
        ("h2", "Learning curves"),
        ("img", ("curves.png", "Fitness, sensors, range and FOV over generations")),
        ("p", curves.CAPTION + " Also curves.svg and curves.pdf."),
        ("h2", "Data"),
        ("p", "Made by `neatm report` with the analysis scripts in "
              f"`{os.path.dirname(os.path.abspath(__file__))}`."),
        ("p", "generations.csv: every generation of every run in long format (folder, "
              "environment, blocks, method, run, then generations.csv's columns and "
              "best_so_far_fitness); analysis/results.py's frame() loads the same as a pandas "
              "DataFrame."),
    ]


def markdown(pieces):
    out = []
    for kind, content in pieces:
        if kind == "h1":
            out.append(f"# {content}")
        elif kind == "h2":
            out.append(f"## {content}")
        elif kind == "p":
            out.append(content)
        elif kind == "ul":
            out.append("\n".join(f"- {item}" for item in content))
        elif kind == "img":
            out.append(f"![{content[1]}]({content[0]})")
        elif kind in ("table", "md"):
            out.append(content.strip())
    return "\n\n".join(out) + "\n"


def inline(text):
    """Markdown's `code` in a line of text, as HTML."""
    parts = html.escape(text, quote=False).split("`")
    return "".join(f"<code>{p}</code>" if i % 2 else p for i, p in enumerate(parts))


def html_tables(table_md):
    """The pipe tables of table.md as HTML tables (a blank line between tables)."""
    out = []
    for block in table_md.strip().split("\n\n"):
        lines = [line.strip().strip("|").split("|") for line in block.splitlines()]
        head, body = lines[0], lines[2:]  # lines[1] is the |---| rule
        rows = ["<tr>" + "".join(f"<th>{inline(c.strip())}</th>" for c in head) + "</tr>"]
        rows += ["<tr>" + "".join(f"<td>{inline(c.strip())}</td>" for c in r) + "</tr>"
                 for r in body]
        out.append("<table>\n" + "\n".join(rows) + "\n</table>")
    return "\n".join(out)


def html_blocks(text):
    """Markdown of headings (###), pipe tables and paragraphs, blank lines between, as HTML."""
    out = []
    for block in text.strip().split("\n\n"):
        if block.startswith("### "):
            out.append(f"<h3>{inline(block[4:])}</h3>")
        elif block.startswith("|"):
            out.append(html_tables(block))
        else:
            out.append(f"<p>{inline(block)}</p>")
    return "\n".join(out)


def data_uri(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode("ascii")


STYLE = """body { font-family: sans-serif; max-width: 1200px; margin: 2em auto; padding: 0 1em;
  color: #222; line-height: 1.4 }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: left }
th { background: #eee }
img { max-width: 100%; height: auto }
code { background: #f3f3f3; padding: 0 0.2em }"""


def html_page(pieces, out):
    body = []
    for kind, content in pieces:
        if kind in ("h1", "h2", "p"):
            body.append(f"<{kind}>{inline(content)}</{kind}>")
        elif kind == "ul":
            body.append("<ul>" + "".join(f"<li>{inline(i)}</li>" for i in content) + "</ul>")
        elif kind == "img":
            body.append(f'<img src="{data_uri(os.path.join(out, content[0]))}" '
                        f'alt="{html.escape(content[1])}">')
        elif kind == "table":
            body.append(html_tables(content))
        elif kind == "md":
            body.append(html_blocks(content))
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>neatm report</title>\n<style>\n{STYLE}\n</style>\n</head>\n<body>\n"
            + "\n".join(body) + "\n</body>\n</html>\n")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="neatm report",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+", help="results folders of gathering runs")
    parser.add_argument("--out", default="report", help="the report's folder")
    args = parser.parse_args(argv)
    # Everything is read, and every folder checked, before anything is written.
    try:
        experiments = results.load(args.results)
        rows = results.records(args.results)
        tasks = sorted({e.task for e in experiments})
        if len(tasks) > 1:
            raise results.ResultsError(f"folders of several tasks ({', '.join(tasks)}): "
                                       "report each task's folders apart")
        table_md = figure2.table(experiments) if tasks == ["gathering"] else None
    except results.ResultsError as e:
        fail(EXIT_BAD_RESULTS, str(e))
    if table_md is None:
        return write_task_report(experiments, rows, args.out)
    try:
        os.makedirs(args.out, exist_ok=True)
        figure2.plot(experiments, args.out)
        curves.plot(experiments, args.out)
        figure2.write_text(os.path.join(args.out, "table.md"), table_md)
        results.write_csv(rows, os.path.join(args.out, "generations.csv"))
        best_md = best_teams.text_of(experiments)
        figure2.write_text(os.path.join(args.out, "best_teams.md"), best_md)
        pieces = sections(experiments, table_md, best_md)
        figure2.write_text(os.path.join(args.out, "report.md"), markdown(pieces))
        figure2.write_text(os.path.join(args.out, "report.html"), html_page(pieces, args.out))
    except OSError as e:
        fail(EXIT_CANNOT_WRITE, f"cannot write the report to {args.out}: "
                                f"{e.filename or args.out}: {e.strerror}")
    sys.stdout.write(table_md)
    print(f"wrote {os.path.join(args.out, 'report.html')}, report.md, table.md, "
          "generations.csv, figure2 and curves (.png, .svg, .pdf)")


def write_task_report(experiments, rows, out):
    """The report of another task's folders (task_report.py): no Figure 2."""
    import task_report
    try:
        table_md = task_report.write(experiments, out)
        figure2.write_text(os.path.join(out, "table.md"), table_md)
        results.write_csv(rows, os.path.join(out, "generations.csv"))
        when = ("Written " + time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()) + " by neatm "
                "report from the folders below, each with what made it.")
        pieces = task_report.sections(experiments, table_md, when)
        figure2.write_text(os.path.join(out, "report.md"), markdown(pieces))
        figure2.write_text(os.path.join(out, "report.html"), html_page(pieces, out))
    except OSError as e:
        fail(EXIT_CANNOT_WRITE, f"cannot write the report to {out}: {e.filename or out}: "
                                f"{e.strerror}")
    sys.stdout.write(table_md)
    print(f"wrote {os.path.join(out, 'report.html')}, report.md, table.md, generations.csv "
          "and curves (.png, .svg, .pdf)")


if __name__ == "__main__":
    main()
