# Entry points for a fresh clone; each builds .venv first when it is missing.
#   make reproduce   build the environment, then run the workflow (PROFILE=quick or paper)
#   make check       build the environment, then run the fast tests (pytest -m "not slow", ~1 min)
#   make test        build the environment, then run the whole test suite (what CI runs, ~5 min)
# `make reproduce` picks up where a killed run stopped: it clears the lock the run left (only
# when no Snakemake run works in this directory: diskimpact.stale_lock) and profiles/local
# reruns the jobs that were cut off. Ctrl-C, a SIGTERM, even a SIGKILL of make stops it, jobs and
# all, within seconds (Snakemake runs under diskimpact.interruptible, which the recipe execs, so
# that it is make's own child, reached by its signals and its end). RESULTS=folder writes
# elsewhere, TARGETS=... builds less.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
PROFILE ?= quick
JOBS   ?= 2
RESULTS ?=
TARGETS ?=
# the test suite's tools and the cluster path's executor plugin (pyproject.toml), so that the
# slurm test runs too; EXTRAS= for neither (make check and make test then need pytest at hand)
EXTRAS ?= test,slurm
SNAKEMAKE = $(BIN)/snakemake --profile profiles/local -j$(JOBS) $(TARGETS) \
	--config profile=$(PROFILE) $(if $(RESULTS),"results=$(RESULTS)")

.PHONY: reproduce check test bench env clean-env

$(BIN)/diskimpact: pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e "$(if $(EXTRAS),.[$(EXTRAS)],.)"
	touch $@

env: $(BIN)/diskimpact

reproduce: env
	if $(BIN)/python -m diskimpact.stale_lock; then $(SNAKEMAKE) --unlock; fi
	exec $(BIN)/python -m diskimpact.interruptible $(SNAKEMAKE)

# Both run JOBS pytest-xdist workers (the quick profile's tests in one, which builds it once:
# tests/conftest.py). pytest exits 5 when it collects no test, and make passes any failure on.
PYTEST = $(BIN)/python -m pytest -q -n $(JOBS)

check: env
	$(PYTEST) -m "not slow"

test: env
	$(PYTEST)

bench: env
	$(BIN)/python benchmarks/bench_model_a.py

clean-env:
	rm -rf $(VENV)
