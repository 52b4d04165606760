"""Shared by the flight tests: the reference on the cg29 cards, the Arrow patch as a machine, a trim."""
import pytest

from arrow_analog.flight.arrow import load_arrow
from arrow_analog.flight.reference import Reference
from arrow_analog.flight.trim import trim


@pytest.fixture(scope="session")
def ref():
    return Reference()


@pytest.fixture(scope="session")
def arrow():
    """The Arrow patch, loaded once (tests change its settings only per run, never the machine)."""
    return load_arrow()


@pytest.fixture(scope="session")
def trim_09(ref):
    """The trim at M 0.9, 30,000 ft: the report's main case."""
    return trim(0.9, 30000, ref)
