# Two commands: `make demo` and `make test`. Both create .venv when it is missing
# or older than pyproject.toml (or the planner's C exploration), and install the project
# into it (pip compiles the C exploration in place when a C compiler is found).
# `make test` type-checks tooluse/ (mypy, configured in pyproject.toml) and runs the whole
# suite; `make test-fast` type-checks and runs the suite without the `slow` tests (whole
# task runs in DART), for the inner loop.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: demo test test-fast typecheck venv clean

$(STAMP): pyproject.toml tooluse/planning/heuristics/_explore.c
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

venv: $(STAMP)

demo: $(STAMP)
	mkdir -p runs
	$(BIN)/tooluse run worlds/screwdriver.toml --out runs/demo --overwrite

typecheck: $(STAMP)
	$(BIN)/python -m mypy

test: typecheck
	$(BIN)/python -m pytest -q

test-fast: typecheck
	$(BIN)/python -m pytest -q -m "not slow"

clean:
	rm -rf $(VENV) runs build *.egg-info tooluse/planning/heuristics/_explore.*.so
