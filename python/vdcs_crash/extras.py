"""Optional dependencies: one clear line when an extra is not installed.

The core package (the sweeps on the local cores, the fmpy master, the
notebook API) needs fmpy, numpy, pandas and tqdm; the rest comes with an
extra of the ``vdcs-crash`` distribution (python/pyproject.toml):
``[dask]`` (distributed), ``[optimize]`` (optuna), ``[plot]`` (matplotlib)
and ``[test]``. :func:`need` imports a module of an extra or raises
:class:`MissingExtra`, whose message says which extra to install; the
command-line entry points print that message alone, without a traceback.
"""

from __future__ import annotations

import importlib
from types import ModuleType

DISTRIBUTION = "vdcs-crash"


class MissingExtra(ImportError):
    """A module of an optional extra is not installed; the message names the extra."""


def need(module: str, extra: str, feature: str | None = None) -> ModuleType:
    """Import `module`, or raise MissingExtra: "FEATURE needs the [EXTRA] extra: pip install ..."."""
    try:
        return importlib.import_module(module)
    except ImportError as e:
        what = feature or extra
        raise MissingExtra("%s needs the [%s] extra: pip install %s[%s] (%s)"
                           % (what, extra, DISTRIBUTION, extra, e)) from None
