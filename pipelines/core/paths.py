"""Where things are: the report's output paths by name (the checkout and the config tree: checkout.py)."""

import os


def figure_data_path(figure_path: str) -> str:
    """Where a figure's plotted data go: figures/<name>.png -> figures/data/<name>.csv"""
    folder, name = os.path.split(figure_path)
    return os.path.join(folder, "data", os.path.splitext(name)[0] + ".csv")


def extra_figure_path(study: str, kind: str) -> str:
    """A study's extra figure (extra_figures: [kind]): figures/study_<study>.<kind>.png, its study's by name."""
    return f"report/figures/study_{study}.{kind}.png"


def decision_files(name: str) -> dict[str, str]:
    """What rule decision_report writes for a decision (pipelines/rules/decision.smk)."""
    return {
        "figure": f"report/figures/decision_{name}.png",
        "data": figure_data_path(f"report/figures/decision_{name}.png"),
        "csv": f"report/tables/decision_{name}.csv",
        "md": f"report/tables/decision_{name}.md",
    }


# What an error naming a damaged output tells the user to do (the planner's, a job's, the report's).
DAMAGED_FIX = "delete it and run snakemake again, which rebuilds it"
TYRE_FIGURE = "report/figures/tyre_force_slip.png"


def by_stem(paths: list[str], prefix: str = "") -> dict[str, str]:
    """Output files keyed by their name without folder, extension and prefix ("study_")."""
    return {os.path.splitext(os.path.basename(p))[0][len(prefix) :]: p for p in paths}
