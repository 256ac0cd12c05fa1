"""`python -m treewright.cli`, as `python -m treewright` and the `treewright` command."""
import sys

from . import main

sys.exit(main())
