# Quick start: `make demo` then `make test`. The virtual environment is made on first use.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
SCENARIO ?= sar-1

.PHONY: demo test fuzz lint bench docs clean

# The core and each built-in plugin are distributions of their own, installed editable.
DISTS := cemrs_core plugins/itags plugins/explain plugins/cmaoe plugins/templates_en plugins/scaffold plugins/operators plugins/study plugins/console plugins/exact plugins/bench
PYPROJECTS := pyproject.toml $(addsuffix /pyproject.toml,$(DISTS))

$(STAMP): $(PYPROJECTS)
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet $(addprefix -e ./,$(DISTS)) -e '.[dev]'
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/cemrs scenarios
	$(BIN)/cemrs plugins
	$(BIN)/cemrs plan $(SCENARIO)
	@echo "== Why not the ambulance on D1, instead of firetruck1? (CE-MRS)"
	$(BIN)/cemrs explain $(SCENARIO) --foil "ambulance1 -> D1" --foil "firetruck1 -/-> D1"
	@echo "== And with the dump truck's forklift beside it? (CE-MRS)"
	$(BIN)/cemrs explain $(SCENARIO) --foil "dumptruck1 -> D1" --foil "ambulance1 -> D1" --foil "firetruck1 -/-> D1"
	@echo "== The same question to the CMAoE baseline"
	$(BIN)/cemrs --explainer cmaoe explain $(SCENARIO) --foil "dumptruck1 -> D1" --foil "ambulance1 -> D1" --foil "firetruck1 -/-> D1"

# lint first: CI runs make test alone, so ruff, mypy and the import contracts run there too
test: $(STAMP) lint
	@# the console's browser tests drive Debian's chromium (Playwright downloads no browser)
	@test -x /usr/bin/chromium || { apt-get update -qq && apt-get install -y -qq chromium; }
	@# one worker per CPU, a test file per worker at a time (a file's tests share its fixtures)
	$(BIN)/python -m pytest -q -n auto --dist loadfile

# The long fuzz profile: twenty times the examples `make test` runs (tests/fuzz, and the console API's).
fuzz: $(STAMP)
	CEMRS_FUZZ=long $(BIN)/python -m pytest -q tests/fuzz tests/console/test_console_api_fuzz.py

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy cemrs_core plugins/itags/cemrs_itags plugins/explain/cemrs_explain plugins/cmaoe/cemrs_cmaoe plugins/templates_en/cemrs_templates_en plugins/scaffold/cemrs_scaffold plugins/operators/cemrs_operators plugins/study/cemrs_study plugins/console/cemrs_console plugins/exact/cemrs_exact plugins/bench/cemrs_bench
	$(BIN)/lint-imports

bench: $(STAMP)
	@for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

docs: $(STAMP)
	$(BIN)/mkdocs build --strict --site-dir site

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .mypy_cache .ruff_cache
