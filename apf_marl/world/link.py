"""Broadcast data link with latency, independent packet loss and a communication range.

Every live UAV broadcasts one packet per step: its state (position, ground velocity) and the
message slots of its last action.  A packet sent at time t reaches receiver j at the first step
time ≥ t + delay, unless it is lost (independently per sender, receiver and packet, probability
``drop``) or the receiver was beyond ``range`` when it was sent.  Each receiver keeps the last
packet it got from every sender and its send time, so the age of a neighbour's information is
``now − send_time`` (≥ delay).  Entries older than ``max_age`` are reported invalid.
"""

from __future__ import annotations

from collections import deque

import numpy as np

__all__ = ["DataLink"]

_EPS = 1e-9


class DataLink:
    """Delayed, lossy, range-limited broadcast among ``n_agents`` UAVs.

    ``payload_size`` floats per packet; the caller packs them (state and message).
    """

    def __init__(
        self,
        n_agents: int,
        payload_size: int,
        delay: float,
        drop: float,
        comm_range: float | None,
        max_age: float | None,
    ) -> None:
        self.n = n_agents
        self.payload_size = payload_size
        self.delay = float(delay)
        self.drop = float(drop)
        self.range = comm_range
        self.max_age = max_age
        self.reset()

    def reset(self) -> None:
        self._pending: deque[tuple[float, np.ndarray, np.ndarray]] = deque()
        self.payload = np.zeros((self.n, self.n, self.payload_size))
        self.send_time = np.full((self.n, self.n), -np.inf)
        self.sent = 0
        self.lost = 0

    def broadcast(
        self,
        time: float,
        payload: np.ndarray,
        positions: np.ndarray,
        senders: np.ndarray,
        receivers: np.ndarray,
        rng: np.random.Generator,
    ) -> None:
        """Queue one packet per sender; loss and range are decided now, at send time.

        ``payload (n, payload_size)``; ``senders`` and ``receivers`` are boolean masks over UAVs.
        """
        mask = senders[None, :] & receivers[:, None]  # [receiver, sender]
        np.fill_diagonal(mask, False)
        if self.range is not None:
            diff = positions[:, None, :] - positions[None, :, :]
            mask &= np.einsum("ijk,ijk->ij", diff, diff) <= self.range**2
        attempted = int(mask.sum())
        if self.drop > 0.0:
            mask &= rng.random((self.n, self.n)) >= self.drop
        self.sent += attempted
        self.lost += attempted - int(mask.sum())
        self._pending.append((time, payload.copy(), mask))

    def deliver(self, now: float) -> None:
        """Hand over every queued packet whose latency has elapsed by ``now``."""
        while self._pending and self._pending[0][0] + self.delay <= now + _EPS:
            sent_at, payload, mask = self._pending.popleft()
            np.copyto(self.payload, payload[None, :, :], where=mask[:, :, None])
            self.send_time[mask] = sent_at

    def age(self, now: float) -> np.ndarray:
        """``(receiver, sender)`` age of the last received packet (inf if none)."""
        return now - self.send_time

    def valid(self, now: float) -> np.ndarray:
        """``(receiver, sender)`` whether a packet was received and is not older than max_age."""
        age = self.age(now)
        ok = np.isfinite(age)
        if self.max_age is not None:
            ok &= age <= self.max_age + _EPS
        return ok
