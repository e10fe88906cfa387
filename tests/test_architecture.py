"""The package's import graph: no circles (lazy imports included), and the layers import downwards only."""

from __future__ import annotations

import grimp
import pytest

LAYERS = (
    # lowest first: a module may import its own layer and the ones before it, never a later one
    ("apf_marl._jit", "apf_marl._libm", "apf_marl._fast", "apf_marl.slots"),
    ("apf_marl.world",),
    ("apf_marl.scenarios",),
    ("apf_marl.environment",),
    ("apf_marl.controllers",),
    ("apf_marl.training",),
    ("apf_marl.policies", "apf_marl.rollout", "apf_marl.metrics", "apf_marl.statistics"),
)
"""Physics first, then what reads it; the harness (evaluation, report, CLI, demo) sits above them all."""


@pytest.fixture(scope="module")
def graph() -> grimp.ImportGraph:
    return grimp.build_graph("apf_marl", include_external_packages=False)


def _strongly_connected(adjacency: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's components of more than one module (iterative: no recursion limit)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    for root in sorted(adjacency):
        if root in index:
            continue
        work = [(root, iter(sorted(adjacency[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(adjacency[child]))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    found.append(sorted(component))
    return found


def test_cycle_finder_finds_a_circle():
    assert _strongly_connected({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _strongly_connected({"a": {"b"}, "b": set()}) == []


def test_no_import_circles(graph):
    adjacency = {m: set(graph.find_modules_directly_imported_by(m)) for m in graph.modules}
    assert _strongly_connected(adjacency) == []


def _layer(module: str) -> int | None:
    for rank, members in enumerate(LAYERS):
        if any(module == m or module.startswith(m + ".") for m in members):
            return rank
    return None


def test_layers_import_downwards(graph):
    upward = []
    for module in sorted(graph.modules):
        rank = _layer(module)
        if rank is None:
            continue
        for imported in graph.find_modules_directly_imported_by(module):
            target = _layer(imported)
            if target is None and imported != "apf_marl":
                upward.append(f"{module} -> {imported} (harness)")
            elif target is not None and target > rank:
                upward.append(f"{module} -> {imported}")
    assert upward == [], "\n".join(upward)
