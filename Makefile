# IWB: make targets. Every target sets itself up (venv + install) on a fresh machine.
PYTHON ?= python3
WORKERS ?= 2
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: all test lint typecheck unit soundness demo experiment calibrate ncap bench traffic robustness consistency fleet doe falsify margin nets curve clean readme verdicts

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

## nets: build sumo_nets/*.net.xml with netconvert (only those whose sources changed) and
## sumo_nets/grid/ from sumo_nets/grid.recipe.toml with netgenerate + randomTrips.py (only
## when the recipe or SUMO changed)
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
## -> results/soundness/summary.csv; 1e5 late, noisy observations against the robust region
## -> results/soundness/robust.csv
soundness: $(STAMP)
	$(PY) -m iwb.soundness --pairs 100000 --seed 1 --out results/soundness/summary.csv \
		--robust-out results/soundness/robust.csv
	$(PY) -m iwb.experiments.readme

## experiment: the main job, thesis chapter 4 in SUMO -> results/*.csv, *.png, SUMMARY.md
experiment: $(STAMP) nets
	$(PY) -m iwb.cli experiment --workers $(WORKERS)
	$(PY) -m iwb.experiments.readme

## calibrate: thesis 3.1.4-3.1.5 + 4.1 in SUMO -> results/calibration/ (incl. the fitted
## sumo_ego.toml); INSTALL=1 also installs it as the package's profile iwb/profiles/sumo_ego.toml
calibrate: $(STAMP) nets
	$(PY) -m iwb.cli calibrate $(if $(INSTALL),--install)
	$(PY) -m iwb.experiments.readme

## ncap: Euro NCAP pedestrian suite + near misses, IWB, the recommended iwb_safe and the baselines
## -> results/ncap/; the recommended configuration with the truth and the onboard sensing spec
## -> results/ncap/sensing/
ncap: $(STAMP) nets
	$(PY) -m iwb.cli ncap --workers $(WORKERS)
	$(PY) -m iwb.experiments.ncap_sensing --workers $(WORKERS)
	$(PY) -m iwb.experiments.readme

## traffic: real SUMO traffic (SUMO's walkers, signals, other vehicles; the project's
## intersection and SUMO's Braunschweig scenario), IWB vs baselines, each with its unassisted
## twin -> results/traffic/quick/ (a few minutes); FULL=1: the committed reference (about an hour
## of driving per network where the targets are judged) -> results/traffic/ (about 75 min on 2 cores; its size is in
## results/traffic/SUMMARY.md). Every study target reuses each simulation or run whose inputs
## (model and study code, profile, nets, SUMO, settings) are unchanged, says how many it
## reused, resumes after Ctrl-C and refuses a second run on the same folder
traffic: $(STAMP) nets
	$(PY) -m iwb.experiments.traffic $(if $(FULL),--full) --workers $(WORKERS)
	$(PY) -m iwb.experiments.readme

## fleet: penetration study, 0/10/25/50/100 % of the cars equipped on the intersection and
## SUMO's Braunschweig scenario, pedestrian SSM of every vehicle -> results/fleet/ (25
## simulations, about 16 min on 2 cores; reuses unchanged ones, see traffic; DASK=1: on a local
## Dask cluster, each simulation a task); FULL=1: SUMO's Braunschweig hour at 0 % and 25 %
## equipped -> results/fleet/full/ (2 simulations, about 75 min on 2 cores)
fleet: $(STAMP) nets
	$(PY) -m iwb.experiments.fleet $(if $(FULL),--full) $(if $(DASK),--dask) --workers $(WORKERS)
	$(PY) -m iwb.experiments.readme

## robustness: imperfect knowledge (onboard sensor latency / noise / rate / detection, V2X),
## IWB, iwb_robust and the baselines on scenario 1, Euro NCAP cases and near misses ->
## results/robustness/ (2,641 SUMO runs, about 9 min on 2 cores)
robustness: $(STAMP) nets
	$(PY) -m iwb.experiments.robustness --workers $(WORKERS)
	$(PY) -m iwb.experiments.readme

## consistency: the walker tracker's NEES / NIS against the truth per sensing spec and walker
## motion -> results/consistency/ (no SUMO; about a minute)
consistency: $(STAMP)
	$(PY) -m iwb.experiments.consistency
	$(PY) -m iwb.experiments.readme

## doe: design of experiments over scenario 1's space (LHS + Saltelli/Sobol, SALib indices)
## -> results/doe/quick/ (512 + 576 runs, about 3 min); FULL=1: the 10^4-run LHS study on a
## local Dask cluster of $(WORKERS) workers -> results/doe/ (12,176 runs, 50 min on 2 cores; resumable);
## then the recommended iwb_safe on the same LHS points and the oracle on its collisions, by
## family -> results/doe[/quick]/iwb_safe/
doe: $(STAMP) nets
	$(PY) -m iwb.experiments.doe $(if $(FULL),--full --dask) --workers $(WORKERS)
	$(PY) -m iwb.experiments.doe $(if $(FULL),--full) --controller iwb_safe --workers $(WORKERS)
	$(PY) -m iwb.experiments.readme

## falsify: search for IWB's worst cases (optuna TPE) vs random sampling, 2,000 runs each ->
## results/falsify/, then the same for the recommended iwb_safe -> results/falsify/iwb_safe/
## (each found case as a scenario file for `iwb run`; about 30 min on 2 cores)
falsify: $(STAMP) nets
	$(PY) -m iwb.experiments.falsify --workers $(WORKERS)
	$(PY) -m iwb.experiments.falsify --controller iwb_safe --workers $(WORKERS)
	$(PY) -m iwb.experiments.readme

## margin: the falsifier's worst cases, the DOE's IWB collisions and the near misses again
## with a straight-road margin m_straight_m of 0 / 0.1 / 0.2 / 0.3 m -> results/falsify/margin.csv
## (needs results/falsify and results/doe; a few minutes)
margin: $(STAMP) nets
	$(PY) -m iwb.experiments.margin --workers $(WORKERS)
	$(PY) -m iwb.experiments.readme

## bench: performance figures (predictor, closed loop, batch, memory, busy intersection) and
## the scaling table (each pair bare / IWB at the same time, one per core) -> results/bench/
bench: $(STAMP) nets
	$(PY) -m iwb.bench
	$(PY) -m iwb.experiments.readme

## demo: the SUMO-free point-mass closed loop (results/pointmass/)
demo: $(STAMP)
	$(PY) -m iwb.cli demo

## readme: rewrite README.md's headline block and all of results/README.md from results/ (the
## result targets above end with it; python -m iwb.experiments.readme --check only compares)
readme: $(STAMP)
	$(PY) -m iwb.experiments.readme

## verdicts: every study's targets (met / missed) on the committed results/ as a short table;
## STUDIES="traffic fleet" only those, JUNIT=path / JSON=path also write a JUnit XML / JSON
## report there, FAIL=1 exits 1 when a target is missed (docs/usage.md "Verdicts for CI")
verdicts: $(STAMP)
	$(PY) -m iwb.cli verdicts $(STUDIES) $(if $(JUNIT),--junit $(JUNIT)) \
		$(if $(JSON),--json $(JSON)) $(if $(FAIL),--fail-on-miss)

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache .hypothesis
