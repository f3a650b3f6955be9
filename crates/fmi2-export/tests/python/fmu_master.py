"""A hand-written master around fmpy's FMU2Slave for one FMU: instantiate with our own
callbacks (every logged message kept), set values by name, step, read Reals. The layer's tests
import it from this folder (pytest puts a test's folder on sys.path): they need nothing of the
project the layer lives in. The project's saved-state tests (tests/python/test_saved_states.py)
use it too: the dependency runs from the project to the layer, not back."""

from __future__ import annotations

import ctypes
import math
import shutil
from typing import Any

from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

# fmpy's addLoggerProxy keeps the Python logger it wraps in ONE process-wide
# global of fmpy/logging/*.so, also used by every later FMU2Slave that runs with
# fmpy's default callbacks. If the logger were garbage-collected with its Master,
# the next message logged through the default callbacks (in any later test) would
# jump to a freed ctypes thunk and crash the process. Keep them alive.
_LOGGERS_KEPT_ALIVE: list[tuple[Any, ...]] = []


class Master:
    """A hand-written master around fmpy's FMU2Slave."""

    def __init__(self, fmu: str, guid: str | None = None, logging_on: bool = False) -> None:
        self.md = read_model_description(fmu)
        self.dir = extract(fmu)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages: list[tuple[int, str, str]] = []
        self.slave = FMU2Slave(guid=guid or self.md.guid, unzipDirectory=self.dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="py")
        self.callbacks = self._callbacks()
        self.logging_on = logging_on

    def _callbacks(self) -> Any:
        def log(env: Any, name: bytes, status: int, category: bytes, message: bytes) -> None:
            self.messages.append((status, category.decode(), message.decode()))

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(log)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(ctypes.CDLL(None).calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(ctypes.CDLL(None).free)
        from fmpy.logging import addLoggerProxy  # formats with vsnprintf, as a C master does
        addLoggerProxy(ctypes.byref(cb))
        _LOGGERS_KEPT_ALIVE.append((cb, cb.logger, log))
        return cb

    def start(self, stop: float = 2.0, **params: bool | int | float | str) -> None:
        s = self.slave
        s.instantiate(callbacks=self.callbacks, loggingOn=self.logging_on)
        s.setupExperiment(startTime=0.0, stopTime=stop)
        self.set(**params)
        s.enterInitializationMode()
        s.exitInitializationMode()

    def set(self, **values: bool | int | float | str) -> None:
        for name, x in values.items():
            vr = [self.vr[name]]
            if isinstance(x, bool):
                self.slave.setBoolean(vr, [x])
            elif isinstance(x, int):
                self.slave.setInteger(vr, [x])
            elif isinstance(x, str):
                self.slave.setString(vr, [x])
            else:
                self.slave.setReal(vr, [x])

    def real(self, name: str) -> float:
        return float(self.slave.getReal([self.vr[name]])[0])

    def run(self, t: float, n: int, h: float, u: bool | None = None) -> tuple[float, list[float]]:
        xs = []
        for i in range(n):
            if u is not None:
                self.set(u=math.sin(t))
            self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
            xs.append(self.real("x"))
        return t, xs

    def close(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)
