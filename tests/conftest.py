import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

import model  # noqa: E402  (after the path is set)


def cfg(*overrides):
    """The primary config, composed as `python -m model` would, with overrides."""
    return model.compose(list(overrides))


@pytest.fixture(scope="session")
def reference():
    """The paper's 1000 s reference run (default config)."""
    return model.simulate(cfg())
