"""The planner's loggers: no ``logging`` import at start-up, records once it is loaded."""

from __future__ import annotations

import logging
import subprocess
import sys

from tooluse.planning import plan
from tooluse.planning.lazy_logger import get_logger


def test_planning_starts_without_importing_logging():
    code = "import sys, tooluse.planning.__main__; print('logging' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_records_reach_logging_once_it_is_imported(caplog, gripper2):
    with caplog.at_level(logging.INFO, logger="tooluse.planning"):
        plan(gripper2, config="lama-first")
    assert any("plan of" in r.getMessage() and r.name == "tooluse.planning.api"
               for r in caplog.records)


def test_warnings_always_go_through_logging(caplog):
    with caplog.at_level(logging.WARNING):
        get_logger("tooluse.planning.test").warning("odd value %d", 7)
    assert [r.getMessage() for r in caplog.records] == ["odd value 7"]
