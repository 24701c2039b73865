# One-command set-up: every target that runs something first makes sure .venv exists and holds
# the project as pyproject.toml describes it (re-installed whenever pyproject.toml changes).
PYTHON ?= python3
VENV := .venv
STAMP := $(VENV)/.installed
BIN := $(VENV)/bin
CAMPAIGN_OUT ?= runs/fly-f16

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

# The main job. Until the campaign exists it is a 60 s hands-off F-16 flight.
campaign: $(STAMP)
	$(BIN)/cosim fly --aircraft f16 --duration 60 --out $(CAMPAIGN_OUT)
	@echo "results in $(CAMPAIGN_OUT)/"

clean:
	rm -rf $(VENV) runs .pytest_cache
