"""The project checkout and the config tree a run uses.

Its own module, apart from the report's output paths (pipelines/core/paths.py): the batch jobs need these two
and nothing of the report, and their code digest, their rerun trigger, holds what they import.
"""

import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # the project checkout


def conf_dir(config) -> str:
    """The config tree a run uses: `--config conf=DIR` (the tests use it), else this checkout's conf/."""
    return os.path.abspath(config.get("conf", os.path.join(ROOT, "conf")))
