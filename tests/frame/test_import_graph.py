"""The package's layout holds: no stage imports another, and no import cycle.

Each stage (``system``, ``component``, ``cells``) is a package that talks to the others only
through files (``targets.json``, ``tradeoffs.parquet``, the strain histories); what they
share lives beside them (``config``, ``atomic_io``, the solver's face ``wheelsim``). The
graph is read from the source with ``ast`` (every ``import`` and ``from ... import``,
including the ones inside functions), so it also covers modules a test never imports.
"""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "workflow" / "lunarwheel"
STAGES = ("system", "component", "cells")


def _module_name(path: Path) -> str:
    parts = ["lunarwheel", *path.relative_to(PACKAGE).with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _resolve(module: str, is_package: bool, node: ast.ImportFrom) -> list[str]:
    """Absolute names a ``from ... import`` brings in (the module, or its submodules)."""
    if node.level:
        base = module.split(".") if is_package else module.split(".")[:-1]
        base = base[: len(base) - (node.level - 1)]
        target = ".".join(base + ([node.module] if node.module else []))
    else:
        target = node.module or ""
    return [target] + [f"{target}.{alias.name}" for alias in node.names]


def import_graph() -> dict[str, set[str]]:
    """Module -> the lunarwheel modules it imports (names that are modules only)."""
    files = {_module_name(path): path for path in PACKAGE.rglob("*.py")}
    graph = {}
    for module, path in files.items():
        is_package = path.name == "__init__.py"
        names = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), filename=str(path))):
            if isinstance(node, ast.Import):
                names.update(alias.name for alias in node.names)
            elif isinstance(node, ast.ImportFrom):
                names.update(_resolve(module, is_package, node))
        graph[module] = {name for name in names if name in files and name != module}
    return graph


def _stage(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in STAGES else None


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle of the graph, or None (depth-first search, three colours)."""
    state, stack = {}, []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for child in sorted(graph[node]):
            if state.get(child) == "open":
                return stack[stack.index(child) :] + [child]
            if child not in state:
                found = visit(child)
                if found:
                    return found
        stack.pop()
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node)
            if found:
                return found
    return None


def test_every_stage_is_a_package():
    graph = import_graph()
    for stage in STAGES:
        assert f"lunarwheel.{stage}.cli" in graph, f"lunarwheel.{stage} has no cli module"


def test_no_stage_imports_another():
    crossings = [
        f"{module} imports {name}"
        for module, names in import_graph().items()
        for name in sorted(names)
        if _stage(module) and _stage(name) and _stage(name) != _stage(module)
    ]
    assert crossings == []


def test_shared_modules_import_no_stage():
    """config, atomic_io and wheelsim sit below the stages; above them are only the command
    line, the thesis comparison, which computes the project's side of the thesis's tables
    from the system and cell stages (and the report command that runs it with a campaign's
    system parameters), the one-wheel evaluation, which runs a cell's material through
    the component stage's decks, and the verification, which rebuilds the cells the cell
    stage fitted and runs them in the component stage's scenarios."""
    above = {
        "lunarwheel.cli",
        "lunarwheel.thesis_comparison",
        "lunarwheel.report.cli",
        "lunarwheel.wheel_evaluation",
    }
    offending = [
        f"{module} imports {name}"
        for module, names in import_graph().items()
        if not _stage(module) and module not in above and not module.startswith("lunarwheel.verification")
        for name in sorted(names)
        if _stage(name)
    ]
    assert offending == []


def test_the_import_graph_has_no_cycle():
    assert _cycle(import_graph()) is None


def test_the_checks_see_a_crossing_and_a_cycle():
    """The two detectors on a hand-made graph: they are not vacuous."""
    graph = {"lunarwheel.cells.a": {"lunarwheel.component.b"}, "lunarwheel.component.b": {"lunarwheel.cells.a"}}
    assert _cycle(graph) == ["lunarwheel.cells.a", "lunarwheel.component.b", "lunarwheel.cells.a"]
    assert _stage("lunarwheel.cells.a") != _stage("lunarwheel.component.b")
    assert _cycle({"lunarwheel.x": {"lunarwheel.y"}, "lunarwheel.y": set()}) is None
