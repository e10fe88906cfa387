"""Per-agent memory kept in arrays, one row per agent, for controllers that work on all agents
at once (a compiled kernel reads and writes the rows in place)."""

from __future__ import annotations

from typing import Any, Callable, Iterator

import numpy as np

__all__ = ["RowMemory"]


class RowMemory:
    """Arrays of per-agent fields, one row per agent name.

    It is the mapping ``agent → its memory`` that :attr:`Controller.memory` is: ``pop`` forgets
    an agent (its row is reused by the next new agent, so episode starts do not grow it), and
    ``in``, ``len``, iteration and ``memory[agent]`` (a dict of the row's values) work as on a
    dict.  ``fields`` maps each field's name to its shape per agent and dtype; a new row starts
    at zeros.
    """

    def __init__(self, **fields: tuple[tuple[int, ...], Any]) -> None:
        self.arrays: dict[str, np.ndarray] = {
            name: np.zeros((4,) + shape, dtype) for name, (shape, dtype) in fields.items()
        }
        self._row: dict[str, int] = {}
        self._last: tuple[tuple[str, ...], np.ndarray] | None = None  # the last rows() answer

    def rows(self, agents: list[str], on_new: Callable[[int], None] | None = None) -> np.ndarray:
        """The rows of ``agents`` (``(N,)`` int64, not to be modified), giving each agent not seen
        before a zeroed row and calling ``on_new(row)`` for it, in the order of ``agents``."""
        key = tuple(agents)
        if self._last is not None and self._last[0] == key:
            return self._last[1]
        for agent in agents:
            if agent not in self._row:
                row = self._free_row()
                for values in self.arrays.values():
                    values[row] = 0
                self._row[agent] = row
                if on_new is not None:
                    on_new(row)
        rows = np.array([self._row[a] for a in agents], dtype=np.int64)
        self._last = (key, rows)
        return rows

    def _free_row(self) -> int:
        used = set(self._row.values())
        capacity = next(iter(self.arrays.values())).shape[0]
        for row in range(capacity):
            if row not in used:
                return row
        for name, values in self.arrays.items():
            grown = np.zeros((2 * capacity,) + values.shape[1:], values.dtype)
            grown[:capacity] = values
            self.arrays[name] = grown
        return capacity

    def pop(self, agent: str, default: Any = None) -> Any:
        """Forget ``agent``: its memory as a dict, or ``default`` if it had none."""
        if agent not in self._row:
            return default
        values = self[agent]
        del self._row[agent]
        self._last = None
        return values

    def __getitem__(self, agent: str) -> dict[str, Any]:
        row = self._row[agent]
        return {name: values[row].copy() for name, values in self.arrays.items()}

    def __contains__(self, agent: object) -> bool:
        return agent in self._row

    def __iter__(self) -> Iterator[str]:
        return iter(self._row)

    def __len__(self) -> int:
        return len(self._row)
