"""Writing outputs: atomically, and cleaning up after a writer that was killed."""

import os
import subprocess
import sys

import pytest

from model.io import TEMP_SUFFIX, atomic_path, remove_stale_temporaries


def test_a_failed_write_leaves_the_previous_file_and_no_temporary(tmp_path):
    target = tmp_path / "summary.parquet"
    target.write_text("old")
    with pytest.raises(RuntimeError):
        with atomic_path(str(target)) as tmp:
            with open(tmp, "w") as fh:
                fh.write("half")
            raise RuntimeError("killed")
    assert target.read_text() == "old"
    assert os.listdir(tmp_path) == ["summary.parquet"]


def test_a_temporary_never_ends_in_the_outputs_extension(tmp_path):
    with atomic_path(str(tmp_path / "timeseries.parquet")) as tmp:
        name = os.path.basename(tmp)
        assert name.startswith(".") and name.endswith(TEMP_SUFFIX) and not name.endswith(".parquet")


def test_the_temporary_of_a_dead_writer_is_removed_and_a_live_ones_kept(tmp_path):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    orphan = tmp_path / f".timeseries.parquet.{dead.stdout.strip()}.abc{TEMP_SUFFIX}"
    live = tmp_path / f".summary.json.{os.getpid()}.xyz{TEMP_SUFFIX}"
    orphan.write_text("half")
    live.write_text("being written")
    assert remove_stale_temporaries([str(tmp_path)]) == [str(orphan)]
    assert live.exists() and not orphan.exists()
