"""The ``slow`` marker (``make test-fast`` runs ``-m "not slow"``; ``make test`` runs all).

Slow are the tests that execute a whole task in DART (end to end, under faults, through the
command line, recorded to video) or a benchmark campaign: together about three quarters of
the suite's time. Which they are is written here, in one place, by module (every test in
it) or by module and test name; a new test file of that kind adds its line. Tests may also
carry ``@pytest.mark.slow`` themselves.
"""

from __future__ import annotations

import pytest

#: module (relative to tests/) -> the slow tests in it (None: all of them).
SLOW: dict[str, frozenset[str] | None] = {
    "execution/test_end_to_end.py": None,
    "execution/test_faults.py": None,
    "tools/test_bench_faults.py": None,
    "tools/test_bench_run.py": None,
    "tools/test_bench_reach.py": None,
    "viz/test_cli_viz.py": None,
    "sim/test_clearance.py": frozenset({"test_a_skipped_check_would_have_found_nothing"}),
    "test_cli.py": frozenset({
        "test_run_writes_report_and_exits_zero",
        "test_unreachable_target_is_exit_1_with_a_report",
        "test_interrupted_run_leaves_a_partial_valid_report",
        "test_fault_option_recovers_and_reports",
    }),
}


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    root = config.rootpath / "tests"
    for item in items:
        try:
            module = item.path.relative_to(root).as_posix()
        except ValueError:
            continue
        if module not in SLOW:
            continue
        names = SLOW[module]
        if names is None or item.originalname in names:  # type: ignore[attr-defined]
            item.add_marker(pytest.mark.slow)
