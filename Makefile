# Each target creates .venv when missing. PYTHON may be overridden (python3.11 or newer).
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
SCENARIO ?= scenarios/paper-four-docks.yaml

.PHONY: demo test test-slow bench reports clean check-same

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip >/dev/null

$(VENV)/.installed: $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install -e . >/dev/null
	touch $@

$(VENV)/.installed-test: $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install -e '.[test,dask]' >/dev/null
	touch $@

demo: $(VENV)/.installed
	$(BIN)/robotraffic run $(SCENARIO) --out reports/demo
	@echo "report written to reports/demo/summary.md"

# the suite's processes (pytest-xdist): TEST_WORKERS=0 runs it in one process, as before
TEST_WORKERS ?= 2

test: $(VENV)/.installed-test
	$(BIN)/python -m pytest -n $(TEST_WORKERS)

test-slow: $(VENV)/.installed-test
	$(BIN)/python -m pytest -n $(TEST_WORKERS) -m slow

bench: $(VENV)/.installed-test
	$(BIN)/python benchmarks/bench_loads.py
	$(BIN)/python benchmarks/bench_sim.py
	$(BIN)/python benchmarks/bench_control.py
	$(BIN)/python benchmarks/bench_startup.py
	$(BIN)/python benchmarks/bench_sweep.py
	$(BIN)/python benchmarks/bench_commands.py

REF ?= HEAD
check-same: $(VENV)/.installed-test
	rm -rf .check-ref && mkdir .check-ref && git archive $(REF) src | tar -x -C .check-ref
	$(BIN)/python benchmarks/check_same_results.py --ref .check-ref/src; s=$$?; rm -rf .check-ref; exit $$s

reports: $(VENV)/.installed
	for f in scenarios/*.yaml; do \
	  n=$$(basename $$f .yaml); \
	  $(BIN)/robotraffic run $$f --out reports/$$n || exit 1; \
	done
	$(BIN)/robotraffic plan-landmarks scenarios/warehouse.yaml --budget 3 --out reports/warehouse-landmarks
	$(BIN)/robotraffic sweep scenarios/paper-four-docks.yaml --set simulation.arrival_rate=0.02,0.05,0.1,0.15 --out reports/paper-four-docks-sweep

clean:
	rm -rf $(VENV) build src/*.egg-info .pytest_cache
