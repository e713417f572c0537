#!/usr/bin/env python3
"""Reading `neatm run` results folders: summary.json and each run's generations.csv.

An importable module (the standard library alone, pandas if it is there):

    import sys; sys.path.insert(0, "analysis")
    import results
    df = results.frame(["results/table2_env1", "results/table2_env3"])

gives one table in long format: a row for every generation of every run, with the columns of
generations.csv plus folder, environment, blocks, method, run and best_so_far_fitness. With
pandas it is a DataFrame; without it, a list of dicts (and a message saying so on stderr).

As a script it writes that table as CSV:

    python3 analysis/results.py RESULTS... --csv FILE
"""

import argparse
import csv
import json
import os
import sys
import time

# The paper's Table II, and its reported results (section VI), per environment.
ENVIRONMENTS = {
    (0, 5, 10): 1,
    (5, 5, 5): 2,
    (10, 5, 0): 3,
}
PAPER = {
    # environment: {method: (best task performance %, generation of the best)}
    1: {"neatm": (65, 135), "neat": (45, 116)},
    2: {"neatm": (87, 227), "neat": (60, 121)},
    3: {"neatm": (93, 235), "neat": (88, 217)},
}
METHOD_NAMES = {"neatm": "NEAT-M", "neat": "NEAT"}
# The scale of the paper's runs (Table I): only a folder at it is set beside its numbers.
PAPER_SCALE = [("generations", 250), ("neat.population", 100), ("epochs", 5),
               ("sim.steps", 10000), ("sim.robots", 20), ("sim.width", 1), ("sim.height", 1)]


def resolved_spec(folder):
    """A results folder's spec.resolved.yaml as {"section.key": text} ({} without one): the
    file is neatm's own output, one key a line, sections two spaces in."""
    found, section = {}, ""
    try:
        lines = open(os.path.join(folder, "spec.resolved.yaml")).read().splitlines()
    except OSError:
        return found
    for line in lines:
        if not line.strip() or line.lstrip().startswith("#") or ":" not in line:
            continue
        key, value = line.split(":", 1)
        if line.startswith("  "):
            found[f"{section}.{key.strip()}"] = value.strip()
        elif value.strip():
            found[key.strip()] = value.strip()
        else:
            section = key.strip()
    return found

# The long table's own columns, before generations.csv's.
KEY_COLUMNS = ["folder", "environment", "blocks", "method", "run"]


def number(text):
    """A CSV cell: an int when it is written as one (generation, species), else a float."""
    try:
        return int(text)
    except ValueError:
        return float(text)


def sensor_types(columns):
    """The sensor types a generations.csv has columns of (best_NAME_sensors), in its order: the
    paper's ir and ultrasonic always, a later type (light, ...) when its run used it."""
    return [c[len("best_"):-len("_sensors")] for c in columns
            if c.startswith("best_") and c.endswith("_sensors")]


class ResultsError(Exception):
    """A folder that is not a (complete) neatm results folder; the message names the file."""


class Experiment:
    """One results folder: the summary and, per method, each run's rows."""

    def __init__(self, folder):
        self.folder = folder
        path = os.path.join(folder, "summary.json")
        try:
            with open(path) as f:
                self.summary = json.load(f)
        except (OSError, ValueError) as e:
            raise ResultsError(f"{path}: not a neatm results folder ({e})") from None
        # A task other than gathering (xor, a plugin's) has no blocks: task_report.py's report.
        self.task = self.summary.get("task", "gathering") if isinstance(self.summary, dict) else "?"
        try:
            self.blocks = None
            if self.task == "gathering":
                blocks = self.summary["blocks"]
                self.blocks = (blocks["small"], blocks["medium"], blocks["large"])
            self.records = self.summary["records"]
            self.methods = list(self.summary["methods"])
        except (KeyError, TypeError) as e:
            raise ResultsError(f"{path}: not a {self.task} experiment's summary (no {e})") from None
        self.environment = ENVIRONMENTS.get(self.blocks) if self.blocks else None
        self.spec = resolved_spec(folder)
        self._rows = {}

    def scale_differences(self):
        """How the folder's runs differ from the paper's scale, in words ("generations 40,
        not 250"); [] at the paper's scale. A key the folder does not say counts as a
        difference: nothing is assumed."""
        out = []
        for key, paper in PAPER_SCALE:
            ours = self.spec.get(key)
            try:
                same = ours is not None and float(ours) == paper
            except ValueError:
                same = False
            if not same:
                out.append(f"{key} {ours if ours is not None else 'unknown'}, not {paper}")
        return out

    def provenance(self):
        """What made the folder: the commits of neatm that finished its runs (each run.txt
        records its own), the spec and its fingerprint, the master seed, and which neatm wrote
        the summary and when (the file's time: a copy or checkout resets it)."""
        s = self.summary
        commits = sorted({r.get("commit", "not recorded") for r in self.records})
        when = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(
            os.path.getmtime(os.path.join(self.folder, "summary.json"))))
        return (f"runs finished by neatm {s.get('version', '?')} at commit"
                f"{'s' if len(commits) > 1 else ''} {', '.join(commits)}; "
                f"spec {s.get('spec', '?')} (fingerprint {s.get('spec_fingerprint', 'not recorded')}), "
                f"seed {s.get('seed_string', s.get('seed', '?'))}; summary written by commit "
                f"{s.get('commit', 'not recorded')}, {when}")

    @property
    def label(self):
        """"env N" for a folder of the paper's environment N at its scale; "env N's blocks"
        for its block mix at another scale (a quick run is not the paper's experiment);
        else the block counts."""
        if self.environment:
            at_scale = not self.scale_differences()
            return f"env {self.environment}" + ("" if at_scale else "'s blocks")
        if not self.blocks:
            return f"{self.task} ({os.path.basename(os.path.normpath(self.folder))})"
        return "{} / {} / {}".format(*self.blocks)

    @property
    def mix(self):
        """The block mix, as the paper's Table II gives it."""
        return "{} small, {} medium, {} large".format(*self.blocks)

    def runs(self, method):
        return [r for r in self.records if r["method"] == method]

    def rows(self, method, run):
        """The run's generations.csv as dicts of floats (read once)."""
        key = (method, run)
        if key not in self._rows:
            self._rows[key] = self._read_rows(method, run)
        return self._rows[key]

    def _read_rows(self, method, run):
        path = os.path.join(self.folder, method, f"run-{run:02d}", "generations.csv")
        try:
            with open(path, newline="") as f:
                rows = [{k: number(v) for k, v in row.items()} for row in csv.DictReader(f)]
        except (OSError, ValueError, TypeError) as e:
            raise ResultsError(f"{path}: cannot read the run's generations ({e})") from None
        if not rows:
            raise ResultsError(f"{path}: no generations")
        return rows


def write_text(path, text):
    """PATH holding TEXT, written under a temporary name and renamed: never half-written."""
    tmp = f"{path}.tmp.{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def load(folders):
    """Experiments of the folders, in environment order."""
    experiments = [Experiment(f) for f in folders]
    experiments.sort(key=lambda e: (e.environment or 99, e.label))
    return experiments


def records(folders):
    """Every generation of every run of the folders, as dicts: the long table."""
    out = []
    for exp in load(folders):
        for m in exp.methods:
            for r in exp.runs(m):
                best_so_far = float("-inf")
                for row in exp.rows(m, r["run"]):
                    best_so_far = max(best_so_far, row["best_fitness"])
                    out.append({"folder": exp.folder, "environment": exp.environment or "",
                                "blocks": "/".join(map(str, exp.blocks or ())), "method": m,
                                "run": r["run"], **row, "best_so_far_fitness": best_so_far})
    return out


def frame(folders):
    """The long table as a pandas DataFrame, or as a list of dicts if pandas is missing."""
    rows = records(folders)
    try:
        import pandas
    except ImportError:
        print("results.frame: pandas is not installed, so this is a list of dicts, one per "
              "generation of each run (pip install pandas for a DataFrame)", file=sys.stderr)
        return rows
    return pandas.DataFrame(rows)


def write_csv(rows, path):
    """The long table (from records()) as CSV, written under a temporary name and renamed.
    Its columns are every row's, in order of first appearance (folders of a team of several
    roles, or of a later sensor type, have columns the others have not: empty there)."""
    columns = list(dict.fromkeys(k for row in rows for k in row)) if rows else KEY_COLUMNS
    tmp = f"{path}.tmp.{os.getpid()}"
    try:
        with open(tmp, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
            writer.writeheader()
            writer.writerows(rows)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+", help="results folders of gathering runs")
    parser.add_argument("--csv", required=True, help="the long-format CSV to write")
    args = parser.parse_args(argv)
    try:
        rows = records(args.results)
    except ResultsError as e:
        print(f"results.py: {e}", file=sys.stderr)
        sys.exit(2)
    try:
        write_csv(rows, args.csv)
    except OSError as e:
        print(f"results.py: cannot write {args.csv}: {e.strerror}", file=sys.stderr)
        sys.exit(1)
    print(f"wrote {args.csv}: {len(rows)} rows")


if __name__ == "__main__":
    main()
