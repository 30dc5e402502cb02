# FD Studio — the whole set-up is `make run` and `make test`.
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP_RUN  := $(VENV)/.stamp-run
STAMP_TEST := $(VENV)/.stamp-test
STAMP_BENCH := $(VENV)/.stamp-bench
EXAMPLE ?= resources/examples/fig3-casting.fdstudio
LINT_DIRS := fdstudio tests benchmarks docs resources packaging scripts

.PHONY: run test bench lint screenshots package package-test clean
STAMP_PACKAGE := $(VENV)/.stamp-package

$(BIN)/python:
	$(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip

$(STAMP_RUN): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e .
	touch $@

$(STAMP_TEST): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e ".[test]"
	touch $@ $(STAMP_RUN)

$(STAMP_BENCH): pyproject.toml $(STAMP_TEST)
	$(BIN)/python -m pip install -q -e ".[test,bench]"
	touch $@

run: $(STAMP_RUN)
	$(BIN)/python -m fdstudio.launch --play $(EXAMPLE)

# make lint's checks first (ruff, the import contracts, the type check), then the tests
test: lint
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest -q

bench: $(STAMP_BENCH)
	QT_QPA_PLATFORM=offscreen $(BIN)/python benchmarks/run.py

$(STAMP_PACKAGE): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e ".[package]"
	touch $@ $(STAMP_RUN)

package: $(STAMP_PACKAGE)
	PY=$(BIN)/python bash packaging/build.sh

package-test: $(STAMP_RUN)
	@test -x dist/fdstudio/fdstudio || $(MAKE) package
	PY=$(BIN)/python bash packaging/package_test.sh

screenshots: $(STAMP_RUN)
	QT_QPA_PLATFORM=offscreen $(BIN)/python scripts/screenshots.py

# ruff (with RUF100: no unused noqa), the layer contracts (.importlinter), mypy over
# fdstudio/core and fdstudio/model in basic mode (mypy.ini)
lint: $(STAMP_TEST)
	$(BIN)/ruff check $(LINT_DIRS)
	$(BIN)/lint-imports
	$(BIN)/mypy

clean:
	rm -rf $(VENV) build dist .pytest_cache .mypy_cache .import_linter_cache
