"""The package's house: its imports form a tree (no cycle), no two modules share a name, and the
core imports no model and no analysis (a model is its folder plus one registry line)."""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# import name -> folder, as pyproject.toml's package-dir maps them
PACKAGES = {"diskimpact": "python", "diskimpact.modal": "modal", "diskimpact.linear": "linear",
            "diskimpact.analysis": "analysis"}
MODEL_PACKAGES = ("diskimpact.model_a", "diskimpact.network", "diskimpact.modal", "diskimpact.linear")


def package_modules():
    """{module name: source file} of every module of the package."""
    modules = {}
    for package, folder in PACKAGES.items():
        for path in sorted((ROOT / folder).rglob("*.py")):
            if package == "diskimpact" and any(path.is_relative_to(ROOT / PACKAGES[p]) for p in PACKAGES if p != package):
                continue
            parts = list(path.relative_to(ROOT / folder).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            modules[".".join([package, *parts])] = path
    return modules


def imports_of(name, path, modules):
    """The package modules `name` imports anywhere in its file (functions too)."""
    is_package = path.name == "__init__.py"
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = name.split(".")
                base = base[: len(base) - node.level + (1 if is_package else 0)]
                stem = ".".join(base + ([node.module] if node.module else []))
            else:
                stem = node.module
            targets = [stem] + [f"{stem}.{alias.name}" for alias in node.names]
        else:
            continue
        for target in targets:
            while target and target not in modules:
                target = target.rpartition(".")[0]
            if target and target != name:
                found.add(target)
    return found


@pytest.fixture(scope="module")
def graph():
    modules = package_modules()
    return {name: imports_of(name, path, modules) for name, path in modules.items()}


def test_the_package_imports_form_no_cycle(graph):
    state = {}

    def visit(name, trail):
        state[name] = "open"
        for other in sorted(graph[name]):
            if state.get(other) == "open":
                raise AssertionError("import cycle: " + " -> ".join(trail[trail.index(other):] + [other]))
            if other not in state:
                visit(other, trail + [other])
        state[name] = "done"

    for name in sorted(graph):
        if name not in state:
            visit(name, [name])


def test_no_two_modules_share_a_name():
    seen = {}
    for name in package_modules():
        leaf = name.rpartition(".")[2]
        if leaf in ("__main__",) or name in PACKAGES or name in MODEL_PACKAGES:
            continue
        assert leaf not in seen, f"{name} and {seen[leaf]} share the name {leaf}"
        seen[leaf] = name


def test_the_core_imports_no_model_and_no_analysis(graph):
    rooms = MODEL_PACKAGES + ("diskimpact.analysis",)
    for name, imported in graph.items():
        if name.startswith(rooms):
            continue
        leaks = sorted(other for other in imported if other.startswith(rooms))
        assert leaks == [], f"{name} imports {leaks}"


def test_a_model_imports_no_other_model(graph):
    """Models A and L share diskimpact.network; none imports another's folder or the analysis."""
    for name, imported in graph.items():
        own = next((room for room in MODEL_PACKAGES if name.startswith(room)), None)
        if own is None:
            continue
        others = sorted(other for other in imported if other.startswith(MODEL_PACKAGES + ("diskimpact.analysis",))
                        and not other.startswith((own, "diskimpact.network")))
        assert others == [], f"{name} imports {others}"
