"""Test helpers that the tests import (never from one another): the headless-browser driver
(`headless_chromium`), the controller-FMU fixtures (`fixtures`: a pythonfmu controller and the
plain C third-party brake), where the checkout under test and its FMUs are, with the helpers
the tests share (`checkout`) and a hand-written fmpy master for one FMU (`fmi_master`)."""
