"""`python -m vdcs_crash.sweep ...` is `vdcs-sweep ...`."""

import sys

from vdcs_crash.cli import sweep

sys.exit(sweep())
