#!/usr/bin/env python3
"""The old path of `vdcs-sweep` (the vdcs_crash package, python/; `pip install -e python`): same options."""

import sys

from vdcs_crash.cli import sweep

if __name__ == "__main__":
    sys.exit(sweep())
