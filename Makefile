# One-command set-up: every target that runs something first makes sure .venv exists and holds
# the project as pyproject.toml describes it (re-installed whenever pyproject.toml changes).
PYTHON ?= python3
VENV := .venv
STAMP := $(VENV)/.installed
BIN := $(VENV)/bin
CAMPAIGN ?= fighter-washout
CAMPAIGN_OUT ?= runs/fighter-washout

.PHONY: setup test test-all lint format campaign clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

lint: $(STAMP)
	$(BIN)/ruff check cosim tests scripts
	$(BIN)/ruff format --check cosim tests scripts

format: $(STAMP)
	$(BIN)/ruff format cosim tests scripts
	$(BIN)/ruff check --fix cosim tests scripts

# The CI suite: lint, then every test but the long end-to-end ones, on all cores.
test: lint
	$(BIN)/python -m pytest -q -n auto -m "not slow" tests

# Everything, long runs included.
test-all: lint
	$(BIN)/python -m pytest -q -n auto tests

# The main job: the SIVOR study's experiment (F-16, smooth and aggressive, washout baseline vs tuned).
campaign: $(STAMP)
	$(BIN)/cosim campaign $(CAMPAIGN) --out $(CAMPAIGN_OUT)
	@echo "report: $(CAMPAIGN_OUT)/report.md"

clean:
	rm -rf $(VENV) runs .pytest_cache
