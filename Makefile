# Two entry points for a fresh clone; each builds .venv first when it is missing.
#   make reproduce   build the environment, then run the workflow (PROFILE=quick or paper)
#   make test        build the environment, then run the test suite
# `make reproduce` picks up where a killed run stopped: it clears the lock the run left (only
# when no Snakemake run works in this directory: diskimpact.stale_lock) and profiles/local
# reruns the jobs that were cut off. RESULTS=folder writes elsewhere, TARGETS=... builds less.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
PROFILE ?= quick
JOBS   ?= 2
RESULTS ?=
TARGETS ?=
# the cluster path's executor plugin (pyproject.toml), so that its test runs too; EXTRAS= for none
EXTRAS ?= slurm
SNAKEMAKE = $(BIN)/snakemake --profile profiles/local -j$(JOBS) $(TARGETS) \
	--config profile=$(PROFILE) $(if $(RESULTS),"results=$(RESULTS)")

.PHONY: reproduce test bench env clean-env

$(BIN)/diskimpact: pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e "$(if $(EXTRAS),.[$(EXTRAS)],.)"
	touch $@

env: $(BIN)/diskimpact

reproduce: env
	if $(BIN)/python -m diskimpact.stale_lock; then $(SNAKEMAKE) --unlock; fi
	$(SNAKEMAKE)

test: env
	$(BIN)/python -m pytest -q

bench: env
	$(BIN)/python benchmarks/bench_model_a.py

clean-env:
	rm -rf $(VENV)
