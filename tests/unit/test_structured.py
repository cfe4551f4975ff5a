"""A schema as a structured config (model/schema.py, structured) is node for node what OmegaConf makes of it."""

import dataclasses

import pytest
from omegaconf import OmegaConf

import model.config
import pipelines.schemas.decision
import pipelines.schemas.settings
import pipelines.schemas.study
from model import schema
from tests.helpers import nodes

SCHEMAS = sorted(
    {
        c
        for module in (model.config, pipelines.schemas.settings, pipelines.schemas.study, pipelines.schemas.decision)
        for c in vars(module).values()
        if isinstance(c, type) and dataclasses.is_dataclass(c) and c.__module__ == module.__name__
    },
    key=lambda c: f"{c.__module__}.{c.__qualname__}",
)


def test_every_schema_class_is_found():
    assert len(SCHEMAS) > 40 and model.config.Config in SCHEMAS


@pytest.mark.parametrize("cls", SCHEMAS, ids=lambda c: c.__qualname__)
def test_a_schemas_structured_config_is_omegaconfs_own_node_for_node(cls):
    made = OmegaConf.structured(cls)
    assert nodes(schema.structured(cls)) == nodes(made)
    assert OmegaConf.to_yaml(schema.structured(cls)) == OmegaConf.to_yaml(made)


def test_each_structured_config_is_the_callers_own():
    first = schema.structured(model.config.VehicleConfig)
    first.mass_kg = 1.0
    assert OmegaConf.is_missing(schema.structured(model.config.VehicleConfig), "mass_kg")  # required: unset


def test_the_schema_is_stored_in_hydras_config_store_once_and_again_in_an_emptied_store():
    from hydra.core.config_store import ConfigStore

    store = ConfigStore.instance()
    model.config.register()
    kept = store.repo["schema.yaml"]
    model.config.register()
    assert store.repo["schema.yaml"] is kept
    saved = dict(store.repo)  # Hydra's own configs are in the store too
    store.repo.clear()
    try:
        model.config.register()
        assert store.repo["schema.yaml"] is not kept
        assert "schema_magic_formula.yaml" in store.repo["tyre"]
    finally:
        store.repo.clear()
        store.repo.update(saved)
