"""The rooms are layers that only point down, the same in C++ and Python (docs/architecture.md, "Layers"):
every import of a manikin module (anywhere in a file, not only at its top) and every include of a manikin
header names a room of a lower layer or the file's own room. Two rooms of one layer (posture and reach) do
not use each other. Each check is also run on a planted upward import, which it must catch."""

import ast
import pathlib
import re

from conftest import ROOT

# The layers, lowest first; a room may use the rooms of the layers before its own. Python's private helpers
# (_core: the compiled module; _validation, _native_view) and the named constants are the core; the plot room
# draws what it is given and uses only the core.
LAYERS = [
    {"core"},
    {"body", "plot"},
    {"anthropometry"},
    {"kinematics", "signal"},
    {"dynamics"},
    {"worker"},
    {"ergonomics"},
    {"posture", "reach"},
    {"study"},
    {"cli"},
    {"package"},  # manikin/__init__.py, __main__.py and the umbrella header manikin.hpp: the front door
]
LEVEL = {room: i for i, layer in enumerate(LAYERS) for room in layer}
PYTHON_ROOM = {"_core": "core", "_validation": "core", "_native_view": "core", "constants": "core", "__init__": "package",
               "__main__": "package"}


def _python_room(dotted: str) -> str:
    """The room of a module or name under manikin: manikin.posture.predict → posture, manikin → package."""
    parts = dotted.split(".")
    assert parts[0] == "manikin", dotted
    if len(parts) == 1:
        return "package"
    return PYTHON_ROOM.get(parts[1], parts[1])


def _module_name(package_root: pathlib.Path, path: pathlib.Path) -> str:
    rel = path.relative_to(package_root.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def python_upward_imports(package_root: pathlib.Path) -> list:
    """(file, line, imported module, why) for every import that points up or sideways; package_root is the
    manikin package folder."""
    found = []
    for path in sorted(package_root.rglob("*.py")):
        module = _module_name(package_root, path)
        is_package = path.name == "__init__.py"
        own = "package" if path.parent == package_root and path.stem in ("__init__", "__main__") else None
        own = own or _python_room(module)
        package = module if is_package else module.rpartition(".")[0]
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            targets = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names if a.name.split(".")[0] == "manikin"]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")
                    base = base[: len(base) - (node.level - 1)]
                    stem = ".".join(base + ([node.module] if node.module else []))
                elif node.module and node.module.split(".")[0] == "manikin":
                    stem = node.module
                else:
                    continue
                # `from . import posture` names a room; `from .posture import predict` the room of the module
                targets = [f"{stem}.{a.name}" for a in node.names] if not node.module else [stem]
            for target in targets:
                room = _python_room(target)
                if room == own:
                    continue
                if room not in LEVEL or own not in LEVEL:
                    found.append((path, node.lineno, target, f"room {room!r} or {own!r} is in no layer"))
                elif LEVEL[room] >= LEVEL[own]:
                    why = f"{own} (layer {LEVEL[own]}) uses {room} (layer {LEVEL[room]})"
                    found.append((path, node.lineno, target, why))
    return found


INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]manikin/([^">]+)[">]', re.M)


def _cpp_room(header: str) -> str:
    """manikin/<room>/x.hpp → room; manikin/manikin.hpp → package; the generated manikin/version.hpp → core."""
    if "/" not in header:
        return {"manikin.hpp": "package", "version.hpp": "core"}.get(header, header)
    return header.split("/")[0]


def cpp_upward_includes(cpp_root: pathlib.Path) -> list:
    """(file, line, header, why) for every include of a manikin header that points up or sideways; cpp_root
    holds include/manikin/<room>/ and src/<room>/."""
    found = []
    for path in sorted(list((cpp_root / "include").rglob("*.hpp")) + list((cpp_root / "src").rglob("*.[ch]pp"))):
        rel = path.relative_to(cpp_root)
        if rel.parts[0] == "include":
            own = _cpp_room("/".join(rel.parts[2:]))
        else:
            own = rel.parts[1]
        text = path.read_text()
        for m in INCLUDE.finditer(text):
            header = m.group(1)
            room = _cpp_room(header)
            line = text.count("\n", 0, m.start()) + 1
            if room == own:
                continue
            if room not in LEVEL or own not in LEVEL:
                found.append((path, line, header, f"room {room!r} or {own!r} is in no layer"))
            elif LEVEL[room] >= LEVEL[own]:
                found.append((path, line, header, f"{own} (layer {LEVEL[own]}) includes {room} (layer {LEVEL[room]})"))
    return found


def _report(found):
    return "\n".join(f"{p}:{line}: {what}: {why}" for p, line, what, why in found)


def test_python_imports_point_down():
    package = ROOT / "python" / "manikin"
    rooms = {_python_room(_module_name(package, p)) for p in package.rglob("*.py")}
    assert rooms <= set(LEVEL), rooms - set(LEVEL)
    found = python_upward_imports(package)
    assert not found, _report(found)


def test_cpp_includes_point_down():
    cpp = ROOT / "cpp"
    rooms = {p.name for p in (cpp / "include" / "manikin").iterdir() if p.is_dir()}
    assert {"core", "body", "kinematics", "dynamics", "worker", "ergonomics", "posture", "reach"} <= rooms
    assert rooms <= set(LEVEL), rooms - set(LEVEL)
    assert rooms == {p.name for p in (cpp / "src").iterdir() if p.is_dir()}  # each room's sources beside it
    found = cpp_upward_includes(cpp)
    assert not found, _report(found)


def test_python_rooms_mirror_the_cpp_rooms():
    """Every C++ room has its Python room (a module or a package of the same name)."""
    package = ROOT / "python" / "manikin"
    for room in (p.name for p in (ROOT / "cpp" / "include" / "manikin").iterdir() if p.is_dir()):
        if room == "core":  # the core is the compiled module itself, _core, and the exceptions
            continue
        assert (package / f"{room}.py").is_file() or (package / room / "__init__.py").is_file(), room


def _copy_tree(src: pathlib.Path, dst: pathlib.Path, suffixes):
    for f in src.rglob("*"):
        if f.is_file() and f.suffix in suffixes:
            out = dst / f.relative_to(src)
            out.parent.mkdir(parents=True, exist_ok=True)
            out.write_text(f.read_text())


def test_the_python_check_catches_a_planted_upward_import(tmp_path):
    package = tmp_path / "manikin"
    _copy_tree(ROOT / "python" / "manikin", package, {".py"})
    assert not python_upward_imports(package)
    worker = package / "worker.py"
    worker.write_text(worker.read_text() + "\n\ndef _planted():\n    from .posture import predict  # noqa\n")
    found = python_upward_imports(package)
    assert [(p.name, t) for p, _, t, _ in found] == [("worker.py", "manikin.posture")], _report(found)
    # a sideways import between the two rooms of one layer, at a module's top
    reach = package / "reach.py"
    reach.write_text("import manikin.posture.predict\n" + reach.read_text())
    assert ("reach.py", "manikin.posture.predict") in [(p.name, t) for p, _, t, _ in python_upward_imports(package)]


def test_the_cpp_check_catches_a_planted_upward_include(tmp_path):
    cpp = tmp_path / "cpp"
    _copy_tree(ROOT / "cpp", cpp, {".hpp", ".cpp"})
    assert not cpp_upward_includes(cpp)
    header = cpp / "include" / "manikin" / "ergonomics" / "assessment.hpp"
    planted = '#pragma once\n#include "manikin/posture/posture_problem.hpp"\n'
    header.write_text(header.read_text().replace("#pragma once\n", planted))
    found = cpp_upward_includes(cpp)
    assert [(p.name, h) for p, _, h, _ in found] == [("assessment.hpp", "posture/posture_problem.hpp")], _report(found)
    source = cpp / "src" / "worker" / "worker.cpp"
    source.write_text('#include <manikin/ergonomics/low_back.hpp>\n' + source.read_text())
    assert ("worker.cpp", "ergonomics/low_back.hpp") in [(p.name, h) for p, _, h, _ in cpp_upward_includes(cpp)]


def test_the_architecture_page_draws_these_layers():
    page = (ROOT / "docs" / "architecture.md").read_text()
    block = page.split("```text layers\n", 1)[1].split("```", 1)[0]
    drawn = [set(re.findall(r"[a-z_]+", line.split("|")[0])) for line in block.strip().splitlines()[::-1]
             if line.strip() and not line.lstrip().startswith("^")]
    assert drawn == LAYERS, drawn
