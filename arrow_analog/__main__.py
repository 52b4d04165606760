"""``python -m arrow_analog``: the ``arrow-analog`` command."""
from .cli import command

command()
