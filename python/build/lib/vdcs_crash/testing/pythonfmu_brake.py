"""A third-party controller FMU made with pythonfmu (tests/python/test_pythonfmu.py
builds it with `python -m pythonfmu build -f ConstantBrake.py`): a fixed brake
torque on every wheel while the car moves forward, with the plant's signal
names, so the study couples it without a mapping."""

from pythonfmu import Fmi2Causality, Fmi2Slave, Real


class ConstantBrake(Fmi2Slave):
    """Brakes every wheel with `torque` while vehicle_speed > 0.1 m/s."""

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.vehicle_speed = 0.0
        self.torque = 800.0
        self.brake_torque_fR = self.brake_torque_fL = 0.0
        self.brake_torque_rR = self.brake_torque_rL = 0.0
        self.register_variable(Real("vehicle_speed", causality=Fmi2Causality.input))
        self.register_variable(Real("torque", causality=Fmi2Causality.parameter, variability="tunable"))
        for c in ("fR", "fL", "rR", "rL"):
            self.register_variable(Real("brake_torque_" + c, causality=Fmi2Causality.output))

    def do_step(self, current_time: float, step_size: float) -> bool:
        t = self.torque if self.vehicle_speed > 0.1 else 0.0
        self.brake_torque_fR = self.brake_torque_fL = self.brake_torque_rR = self.brake_torque_rL = t
        return True
