# FD Studio — the whole set-up is `make run` and `make test`.
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP_RUN  := $(VENV)/.stamp-run
STAMP_TEST := $(VENV)/.stamp-test
STAMP_BENCH := $(VENV)/.stamp-bench
EXAMPLE ?= resources/examples/fig3-casting.fdstudio

.PHONY: run test bench lint screenshots package package-test clean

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
	$(BIN)/python -m fdstudio.launch $(EXAMPLE)

test: $(STAMP_TEST)
	$(BIN)/ruff check fdstudio tests benchmarks
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest -q

bench: $(STAMP_BENCH)
	QT_QPA_PLATFORM=offscreen $(BIN)/python benchmarks/run.py

lint: $(STAMP_TEST)
	$(BIN)/ruff check fdstudio tests benchmarks

clean:
	rm -rf $(VENV) build dist .pytest_cache
