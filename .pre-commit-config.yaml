# `pip install pre-commit && pre-commit install` runs these on every commit. They are local hooks: they run the
# ruff and clang-format that the test extras install (pyproject.toml pins both), the same the suite checks with
# (tests/test_lint.py), so that there is one version of each.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff (the test extras' version)
        entry: ruff check --fix
        language: system
        types: [python]
        exclude: ^python/manikin/_core\.pyi$
      - id: clang-format
        name: clang-format (the test extras' version)
        entry: clang-format -i
        language: system
        types_or: [c++]
