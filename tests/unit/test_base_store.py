"""A base another process composed is taken from the store on disk (model/base_store.py), node for node
Hydra's, and a store that is damaged, or keyed by files that changed, is composed again."""

import os
import pathlib
import shutil

import pytest
from omegaconf import OmegaConf

from model import base_store, cache_folders, composition
from model.configure import compose
from tests.helpers import ROOT, nodes

CONF = os.path.join(ROOT, "conf")
compose = getattr(compose, "uncached", compose)  # the product's compose, not the tests' memo of it
OVERRIDES = ["scenario=lap", "motor=pmsm_8p4kw_losses"]


@pytest.fixture
def store(tmp_path, monkeypatch):
    """An empty store of the test's own, and a process that has kept no base; returns Hydra's compose calls."""
    folder = tmp_path / "store"
    folder.mkdir()
    monkeypatch.setattr(base_store, "folder", lambda: str(folder))
    monkeypatch.setattr(composition, "_bases", composition._bases.__class__())
    calls = []
    hydra = composition.hydra_compose
    monkeypatch.setattr(composition, "hydra_compose", lambda *a, **k: calls.append(a[1]) or hydra(*a, **k))
    return calls


def forget():
    """What a new process knows of the bases: nothing but the store."""
    composition._bases.clear()


def test_a_base_another_process_composed_is_taken_from_the_store_as_hydra_composes_it(store):
    compose(OVERRIDES + ["vehicle.mass_kg=280"])
    forget()
    cfg = compose(OVERRIDES + ["vehicle.mass_kg=285"])
    assert store == [OVERRIDES]  # composed once, by the first "process"
    hydra, _ = composition.hydra_compose(CONF, OVERRIDES + ["vehicle.mass_kg=285"])
    assert nodes(cfg) == nodes(hydra)
    assert OmegaConf.to_yaml(cfg) == OmegaConf.to_yaml(hydra)


def test_a_copy_of_the_tree_with_other_studies_takes_the_stored_base_by_the_files_it_reads(store, tmp_path):
    copies = []
    for name in ("one", "two"):
        conf = tmp_path / name
        shutil.copytree(CONF, conf)
        (conf / "study" / "mine.yaml").write_text(f"scenario: reference\naxes:\n  vehicle.mass_kg: 250\n# {name}\n")
        copies.append(str(conf))
    compose(OVERRIDES)
    forget()
    compose(OVERRIDES, copies[0])  # stored before, on another tree: composed again and keyed by its reads
    forget()
    compose(OVERRIDES, copies[1])
    assert len(store) == 2


def test_a_stored_base_whose_files_changed_is_composed_again(store, tmp_path):
    conf = tmp_path / "conf"
    shutil.copytree(CONF, conf)
    assert compose([], str(conf)).vehicle.mass_kg == 270.0
    vehicle = conf / "vehicle" / "ebaja_atv.yaml"
    vehicle.write_text(vehicle.read_text().replace("mass_kg: 270.0", "mass_kg: 271.0"))
    forget()
    assert compose([], str(conf)).vehicle.mass_kg == 271.0
    assert len(store) == 2


@pytest.mark.parametrize("damage", ["cut", "foreign", "empty"])
def test_a_damaged_store_file_is_composed_again_and_rewritten(store, damage):
    compose(OVERRIDES)
    (path,) = [pathlib.Path(base_store.folder(), n) for n in os.listdir(base_store.folder())]
    whole = path.read_bytes()
    path.write_bytes(
        {"cut": whole[: len(whole) // 2], "foreign": base_store.MAGIC + b"not a pickle", "empty": b""}[damage]
    )
    forget()
    assert compose(OVERRIDES + ["vehicle.mass_kg=285"]).vehicle.mass_kg == 285.0
    assert len(store) == 2
    assert base_store.versions(tuple(OVERRIDES))  # rewritten whole
    assert not [n for n in os.listdir(base_store.folder()) if n.startswith(".tmp-")]


def test_a_compose_that_raises_stores_nothing(store):
    with pytest.raises(Exception, match="no_such_motor"):
        compose(["motor=no_such_motor"])
    assert os.listdir(base_store.folder()) == []


def test_the_store_has_a_folder_per_version_of_the_schemas_code(tmp_path, monkeypatch):
    model = tmp_path / "model"
    model.mkdir()
    for name in base_store._SHAPERS:
        shutil.copy(os.path.join(cache_folders.MODEL_DIR, name), model / name)
    monkeypatch.setattr(cache_folders, "MODEL_DIR", str(model))
    base_store._folder.cache_clear()
    try:
        first = base_store.folder()
        base_store._folder.cache_clear()
        (model / "config.py").write_text((model / "config.py").read_text() + "\n# an edit\n")
        second = base_store.folder()
    finally:
        base_store._folder.cache_clear()
    assert first != second
    assert os.path.dirname(first) == os.path.dirname(second) == str(model / "__pycache__" / "composed")


def test_bases_composed_in_other_processes_are_taken_from_the_store_as_hydra_composes_them(store):
    bases = [OVERRIDES, ["scenario=hill_climb"], OVERRIDES]
    assert composition.compose_bases(CONF, bases, workers=2) == 2  # one process per base not stored
    asked = [[*overrides, "vehicle.mass_kg=285"] for overrides in (OVERRIDES, ["scenario=hill_climb"])]
    composed = [compose(overrides) for overrides in asked]
    assert store == []  # this process composed none of them
    for cfg, overrides in zip(composed, asked, strict=True):
        assert nodes(cfg) == nodes(composition.hydra_compose(CONF, overrides)[0])


def test_only_bases_no_process_stored_are_composed_in_other_processes(store):
    compose(OVERRIDES)
    assert composition.compose_bases(CONF, [OVERRIDES, ["scenario=hill_climb"]], workers=2) == 0  # one is left
    assert composition.compose_bases(CONF, [["scenario=lap"], ["scenario=hill_climb"]], workers=1) == 0  # one core


def test_a_base_that_fails_in_another_process_raises_in_the_process_that_asked(store):
    composition.compose_bases(CONF, [["motor=no_such_motor"], ["scenario=hill_climb"]], workers=2)
    with pytest.raises(Exception, match="no_such_motor"):
        compose(["motor=no_such_motor"])
    assert os.listdir(base_store.folder())  # what composed was stored
