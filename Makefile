# FD Studio — the whole set-up is `make run` and `make test`.
#
# Everything the development environment installs comes from one lock,
# requirements/dev.lock (exact versions and sha256 hashes, made by uv; `make lock`
# refreshes it on purpose): the runtime dependencies, the tools that judge the code
# (ruff, mypy, import-linter, pytest, pytest-qt, hypothesis, nbclient …), the benchmark
# peers, PyInstaller, pip itself and the build backend (setuptools, used with
# --no-build-isolation so that the editable install is built by the locked one).
# The npm packages of the browser test and the quality benchmark come from
# tests/npm/package-lock.json and benchmarks/npm/package-lock.json (npm ci).
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
LOCK    := requirements/dev.lock
STAMP_DEV := $(VENV)/.stamp-dev
EXAMPLE ?= resources/examples/fig3-casting.fdstudio
LINT_DIRS := fdstudio tests benchmarks docs resources packaging scripts
# the newest releases of everything, in a venv of their own (make test-latest)
VENV_LATEST := .venv-latest
# uv for `make lock`, from the lock itself once the environment exists
UV      := $(BIN)/uv
LOCK_ARGS := pyproject.toml requirements/tools.in --extra test --extra bench --extra video \
	--extra package --universal --python-version 3.11 --generate-hashes \
	--no-header --annotation-style line

.PHONY: venv run test test-fast test-latest bench lint lock screenshots package package-test clean

$(BIN)/python:
	$(PY) -m venv $(VENV)

# one install for every target: the lock (hash-checked, nothing resolved), then FD Studio
# itself in editable mode with no dependency of its own fetched; pip check confirms the
# locked set satisfies pyproject's ranges
$(STAMP_DEV): $(LOCK) pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q --require-hashes --no-deps -r $(LOCK)
	$(BIN)/python -m pip install -q --no-deps --no-build-isolation -e .
	$(BIN)/python -m pip check
	touch $@

# the environment alone, nothing run
venv: $(STAMP_DEV)

run: $(STAMP_DEV)
	$(BIN)/python -m fdstudio.launch --play $(EXAMPLE)

# make lint's checks first (ruff, the import contracts, the type check), then every test
test: lint
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest -q

# the same without the tests marked slow (each over 5 s here)
test-fast: lint
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest -q -m "not slow"

# the suite against the newest release of every dependency and tool, resolved afresh,
# in .venv-latest: a break from upstream is found here on purpose, then fixed and locked
test-latest:
	rm -rf $(VENV_LATEST)
	$(PY) -m venv $(VENV_LATEST)
	$(VENV_LATEST)/bin/python -m pip install -q --upgrade pip setuptools
	$(VENV_LATEST)/bin/python -m pip install -q --upgrade --upgrade-strategy eager \
		--no-build-isolation -e ".[test]"
	$(VENV_LATEST)/bin/python -m pip list --format=freeze > $(VENV_LATEST)/versions.txt
	$(VENV_LATEST)/bin/ruff check $(LINT_DIRS)
	$(VENV_LATEST)/bin/lint-imports
	$(VENV_LATEST)/bin/mypy
	FDSTUDIO_TEST_LATEST=1 QT_QPA_PLATFORM=offscreen $(VENV_LATEST)/bin/python -m pytest -q

# refresh the lock to today's newest releases within pyproject's ranges (then make test,
# and commit the lock with whatever the new releases needed); the npm locks likewise
lock: $(STAMP_DEV)
	$(UV) pip compile $(LOCK_ARGS) --upgrade -o $(LOCK)
	cd tests/npm && npm install --package-lock-only --no-audit --no-fund
	cd benchmarks/npm && npm install --package-lock-only --no-audit --no-fund

bench: $(STAMP_DEV)
	QT_QPA_PLATFORM=offscreen $(BIN)/python benchmarks/run.py

package: $(STAMP_DEV)
	PY=$(BIN)/python bash packaging/build.sh

package-test: $(STAMP_DEV)
	@test -x dist/fdstudio/fdstudio || $(MAKE) package
	PY=$(BIN)/python bash packaging/package_test.sh

screenshots: $(STAMP_DEV)
	QT_QPA_PLATFORM=offscreen $(BIN)/python scripts/screenshots.py

# ruff (with RUF100: no unused noqa), the layer contracts (.importlinter), mypy over
# the whole of fdstudio/ in basic mode (mypy.ini) — all from the lock
lint: $(STAMP_DEV)
	$(BIN)/ruff check $(LINT_DIRS)
	$(BIN)/lint-imports
	$(BIN)/mypy

clean:
	rm -rf $(VENV) $(VENV_LATEST) build dist .pytest_cache .mypy_cache .import_linter_cache
