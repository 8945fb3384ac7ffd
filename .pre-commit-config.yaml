# `pip install pre-commit && pre-commit install` runs these on every commit; the test suite runs the same checks
# (tests/test_lint.py), with the same pinned versions (pyproject.toml's test extras).
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.8
    hooks:
      - id: ruff
        args: [--fix]
  - repo: https://github.com/pre-commit/mirrors-clang-format
    rev: v19.1.7
    hooks:
      - id: clang-format
        types_or: [c++]
