"""Reading a `neatm run` results folder: summary.json and each run's generations.csv."""

import csv
import json
import os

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


class Experiment:
    """One results folder: the summary and, per method, each run's rows."""

    def __init__(self, folder):
        self.folder = folder
        path = os.path.join(folder, "summary.json")
        try:
            with open(path) as f:
                self.summary = json.load(f)
        except (OSError, ValueError) as e:
            raise SystemExit(f"{path}: not a neatm results folder ({e})")
        blocks = self.summary.get("blocks")
        if blocks is None:
            raise SystemExit(f"{path}: not a gathering experiment (no blocks)")
        self.blocks = (blocks["small"], blocks["medium"], blocks["large"])
        self.environment = ENVIRONMENTS.get(self.blocks)
        self.records = self.summary["records"]
        self.methods = list(self.summary["methods"])

    @property
    def label(self):
        if self.environment:
            return f"env {self.environment}"
        return "{} / {} / {}".format(*self.blocks)

    def runs(self, method):
        return [r for r in self.records if r["method"] == method]

    def rows(self, method, run):
        path = os.path.join(self.folder, method, f"run-{run:02d}", "generations.csv")
        with open(path) as f:
            return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def load(folders):
    experiments = [Experiment(f) for f in folders]
    experiments.sort(key=lambda e: (e.environment or 99, e.label))
    return experiments
