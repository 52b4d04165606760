"""``python -m arrow_analog``: the ``arrow-analog`` command."""
import sys

from .cli import main

sys.exit(main())
