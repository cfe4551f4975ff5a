"""The study pipeline: study files to points, the rules' scripts, the reproducibility check."""

import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))   # the project checkout
