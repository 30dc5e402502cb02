# `pre-commit install` once (pip install pre-commit); then every commit runs these hooks
# with the tools of the active environment (the project's .venv: `make test` installs them).
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff (lint, RUF100)
        entry: ruff check
        language: system
        types: [python]
      - id: import-linter
        name: import contracts (.importlinter)
        entry: lint-imports
        language: system
        types: [python]
        pass_filenames: false
      - id: mypy
        name: mypy (the whole of fdstudio/; mypy.ini)
        entry: mypy
        language: system
        types: [python]
        files: ^fdstudio/
        pass_filenames: false
