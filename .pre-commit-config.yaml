# pre-commit install   (the hooks run ruff as make lint does, and check generated/ is current)
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.7
    hooks:
      - id: ruff
        args: [--fix]
      - id: ruff-format
  - repo: local
    hooks:
      - id: check-generated
        name: generated/ is current (make check-generated)
        entry: make check-generated
        language: system
        pass_filenames: false
        files: ^(derive|generated)/
