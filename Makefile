# One-command set-up: every target that runs something first makes sure .venv exists and holds
# the project as pyproject.toml describes it (re-installed whenever pyproject.toml changes).
PYTHON ?= python3
VENV := .venv
STAMP := $(VENV)/.installed
BIN := $(VENV)/bin
CAMPAIGN ?= fighter-washout
CAMPAIGN_OUT ?= runs/fighter-washout

RAY_STAMP := $(VENV)/.installed-ray

.PHONY: setup setup-ray test test-install test-all lint format campaign clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	@# numba's cache, filled once here rather than by every test worker and campaign process at once
	$(BIN)/python -c 'import cosim.platforms.compiled as c; c.warm()'
	touch $(STAMP)

# the optional Ray executor (`--executor ray`), for the tests that use it
setup-ray: $(RAY_STAMP)

$(RAY_STAMP): $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[dev,ray]'
	touch $(RAY_STAMP)

lint: $(STAMP)
	$(BIN)/ruff check cosim tests scripts
	$(BIN)/ruff format --check cosim tests scripts

format: $(STAMP)
	$(BIN)/ruff format cosim tests scripts
	$(BIN)/ruff check --fix cosim tests scripts

# The quick tier: lint, then unit tests and a short version of every end-to-end test.
test: lint
	$(BIN)/python -m pytest -q -n auto --dist loadgroup -m "not slow and not install and not ray" tests

# The wheel, installed (not editable) into a fresh venv, run from outside the checkout.
test-install: $(STAMP)
	$(BIN)/python -m pytest -q -m install tests

# Everything: the long end-to-end runs, the install and the Ray executor included.
test-all: lint setup-ray
	$(BIN)/python -m pytest -q -n auto --dist loadgroup tests

# The main job: the SIVOR study's experiment (F-16, smooth and aggressive, washout baseline vs tuned).
campaign: $(STAMP)
	$(BIN)/cosim campaign $(CAMPAIGN) --out $(CAMPAIGN_OUT)
	@echo "report: $(CAMPAIGN_OUT)/report.md"

clean:
	rm -rf $(VENV) runs .pytest_cache
