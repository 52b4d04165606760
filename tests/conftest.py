"""Shared reference problems: the example patches, with their analytic answers."""
from pathlib import Path

import pytest

import arrow_analog

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="session")
def example():
    """example("oscillator") -> a loaded Machine of examples/oscillator.yaml (cached per session)."""
    cache = {}

    def get(name):
        if name not in cache:
            cache[name] = arrow_analog.load(EXAMPLES / f"{name}.yaml")
        return cache[name]
    return get
