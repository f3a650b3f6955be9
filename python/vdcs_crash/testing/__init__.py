"""Test helpers that the tests import (never from one another): the headless-browser driver
(`headless_chromium`), the controller-FMU fixtures (`fixtures`: a pythonfmu controller and the
plain C third-party brake), where the checkout under test and its FMUs are, with the helpers
the tests share (`checkout`). The hand-written fmpy master for one FMU is the FMI layer's
(crates/fmi2-export/tests/python/fmu_master.py), which tests/python/test_saved_states.py uses."""
