# Two entry points for a fresh clone; each builds .venv first when it is missing.
#   make reproduce   build the environment, then run the workflow (PROFILE=quick or paper)
#   make test        build the environment, then run the test suite
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
PROFILE ?= quick
JOBS   ?= 2

.PHONY: reproduce test bench env clean-env

$(BIN)/diskimpact: pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e .
	touch $@

env: $(BIN)/diskimpact

reproduce: env
	$(BIN)/snakemake -j$(JOBS) --config profile=$(PROFILE)

test: env
	$(BIN)/python -m pytest -q

bench: env
	$(BIN)/python benchmarks/bench_model_a.py

clean-env:
	rm -rf $(VENV)
