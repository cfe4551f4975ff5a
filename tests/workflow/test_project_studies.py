"""The project's own studies (conf/study/), loaded as the workflow loads them: every point of every study
composed and checked, the 768 points of the example Sobol' study included, so once per module."""

import os

import pytest

from tests.helpers import ROOT, load_studies

pytestmark = pytest.mark.project  # every point of every study of the paper


@pytest.fixture(scope="module")
def project_studies():
    # each point resolved and checked as pipelines.studies.reader.load does (a bad one raises its StudyError);
    # its YAML text, which these tests do not read, is not written (0.2 s a point: 250 s of the 270 s it took)
    loaded, _ = load_studies(os.path.join(ROOT, "conf"))
    return loaded


def test_the_projects_studies_reproduce_the_papers_sweeps(project_studies):
    s = project_studies
    axis_values = {name: {k: v for k, v in st.axes.items()} for name, st in s.items()}
    assert axis_values["gear_ratio"] == {"driveline.gear_ratio": [6, 7, 8, 9, 10]}
    assert axis_values["vehicle_mass"] == {"vehicle.mass_kg": [240, 255, 270, 285, 300]}
    assert axis_values["battery_config"] == {"battery.modules_in_series": [4, 5, 6]}
    assert s["gear_ratio"].scenario == "endurance_4h"


def test_the_example_sobol_study_has_four_axes_and_768_points(project_studies):
    study = project_studies["sensitivity_vehicle"]
    assert study.design.method == "sobol" and len(study.axes) == 4
    assert len(study.points) == study.design.n * (4 + 2) == 768
