# IWB: make targets. Every target sets itself up (venv + install) on a fresh machine.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: all test lint typecheck unit soundness demo experiment nets curve clean

all: test

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

## lint: ruff (style + lint) over the whole tree
lint: $(STAMP)
	$(VENV)/bin/ruff check iwb tests
	$(VENV)/bin/ruff format --check iwb tests

## typecheck: mypy --strict on the package
typecheck: $(STAMP)
	$(VENV)/bin/mypy iwb

## nets: build sumo_nets/*.net.xml with netconvert (only those whose sources changed)
nets: $(STAMP)
	$(PY) -m iwb.cli nets build

## curve: generate and build a curve of any radius, e.g. make curve R=12.5
curve: $(STAMP)
	$(PY) -m iwb.cli nets curve --radius $(R)

## unit: the pytest suite (without the 1e5 soundness run), SUMO tests included
unit: $(STAMP) nets
	$(PY) -m pytest

## test: lint + typecheck + pytest (what CI runs)
test: lint typecheck unit

## soundness: 1e5 trajectory pairs against the sound region, 1e5 against the thesis polygon
soundness: $(STAMP)
	$(PY) -m iwb.cli soundness --pairs 100000 --seed 1

## demo / experiment: the main job (until the SUMO experiments land: the SUMO-free grid)
demo experiment: $(STAMP)
	$(PY) -m iwb.cli demo

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache .hypothesis
