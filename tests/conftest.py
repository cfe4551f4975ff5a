import os
import shutil
import sys
import textwrap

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


@pytest.fixture
def conf(tmp_path):
    """A copy of conf/ without its studies, to drop study files into."""
    target = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), target)
    shutil.rmtree(target / "study")
    (target / "study").mkdir()
    return target


def write_study(conf, name, text):
    path = conf / "study" / f"{name}.yaml"
    path.write_text(textwrap.dedent(text))
    return str(path)


def load_studies(conf):
    from pipelines import studies

    return studies.load(str(conf))


def refused(conf, text):
    """The message of the StudyError that a study file "bad.yaml" with this text gives."""
    from pipelines.studies import StudyError

    write_study(conf, "bad", text)
    with pytest.raises(StudyError) as err:
        load_studies(conf)
    message = str(err.value)
    assert message.startswith(os.path.join("conf", "study", "bad.yaml") + ":"), message
    return message
