"""What the config tests share (a helper module, not a test file): the checks the Snakefile
makes of a config, and a config with one value changed."""

import copy
from pathlib import Path

from diskimpact import workflow_config
from diskimpact.sheet import build_sheet

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = workflow_config.load_schema(ROOT / "schemas" / "config.schema.yaml")


def check_like_the_workflow(config):
    """What the Snakefile does with a config before it builds a path or a job."""
    workflow_config.validate(config, SCHEMA)
    workflow_config.results_folder(config, config["profile"])
    build_sheet(config["profiles"][config["profile"]])


def set_key(config, path, value):
    """A copy of `config` with the value at `path` (keys and list indices) replaced."""
    changed = copy.deepcopy(config)
    target = changed
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = value
    return changed
