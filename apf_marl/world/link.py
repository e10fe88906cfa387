"""Broadcast data link with latency, independent packet loss and a communication range.

Every live UAV broadcasts one packet per step: its state (position, ground velocity) and the
message slots of its last action.  A packet sent at step k (time k·dt) reaches receiver j at the
first step time ≥ k·dt + delay, unless it is lost (independently per sender, receiver and
packet, probability ``drop``) or the receiver was beyond ``range`` when it was sent.  Each
receiver keeps the last packet it got from every sender, so the age of a neighbor's information
is ``now − send time`` (≥ delay).  Entries older than ``max_age`` are reported invalid.

Storage: senders' payloads live once in a ring of the last H steps; each receiver keeps only the
send step of the last packet it got from each sender.  Nothing is copied per receiver.

A link without loss or range (:attr:`DataLink.uniform`) keeps no per-pair state at all: every
live UAV hears every other, so the last packet receiver r holds from sender c is the latest
delivered one in which both were live, ``min(latest, live_until[r], live_until[c])`` — O(N) a
step instead of N².  That holds while UAVs only ever stop sending (as in the world, where an
ended UAV stays ended); a sender that comes back to life turns the link into the per-pair form,
rebuilt exactly from that state.
"""

from __future__ import annotations

import math

import numpy as np

from apf_marl import _jit
from apf_marl import slots as S
from apf_marl.world import compiled

__all__ = ["DataLink"]

_EPS = 1e-9
_NONE = np.iinfo(np.int64).min // 2  # "never received"
_NO_DRAW = np.zeros((0, 0), dtype=np.float32)  # the loss draw of a lossless link (never read)
_NO_PAIRS = np.zeros((0, 0), dtype=bool)  # the mask of a uniform link's packet


class DataLink:
    """Delayed, lossy, range-limited broadcast among ``n_agents`` UAVs at a fixed step ``dt``.

    ``payload_size`` floats per packet; by convention the first three are the sender's position.
    """

    def __init__(
        self,
        n_agents: int,
        payload_size: int,
        dt: float,
        delay: float,
        drop: float,
        comm_range: float | None,
        max_age: float,
        max_steps: int | None = None,
    ) -> None:
        if max_age < delay:
            raise ValueError(f"max_age ({max_age}) must be >= delay ({delay})")
        self.n = n_agents
        self.payload_size = payload_size
        self.dt = float(dt)
        self.delay = float(delay)
        self.drop = float(drop)
        self.range = comm_range
        self.max_age = float(max_age)
        # steps from sending to delivery, and the oldest generation still valid
        self.delay_steps = max(0, math.ceil(self.delay / self.dt - _EPS))
        self.max_age_steps = math.floor(self.max_age / self.dt + _EPS)
        # the ring keeps every generation still valid, and never more than an episode has
        self.history = min(self.max_age_steps, max_steps if max_steps is not None else self.max_age_steps) + 2
        self.reset()

    def reset(self) -> None:
        self.uniform = self.drop == 0.0 and self.range is None
        """No loss and no range: no per-pair state (module doc)."""
        pairs = 0 if self.uniform else self.n
        self._ring = np.zeros((self.history, self.n, self.payload_size))
        # packets in flight: one mask per step sent and not yet delivered, in a ring (a packet waits
        # delay_steps steps, and one is sent every step); empty masks when uniform
        self.pending_mask = np.zeros((self.delay_steps + 1, pairs, pairs), dtype=bool)
        self.pending_step = np.zeros(self.delay_steps + 1, dtype=np.int64)
        self.counters = np.array([_NONE, 0, 0, 0, 0], dtype=np.int64)
        """[latest, sent, lost, head, count]: the generation delivered most recently, packets sent
        and lost, and the pending ring's head and length (arrays, so compiled code updates them)."""
        self.pair_step = np.full((pairs, pairs), _NONE, dtype=np.int64)
        """``[receiver, sender]`` send step of the last packet received (``(0, 0)`` when uniform:
        :attr:`last_step` derives it)."""
        self.live_until = np.full(self.n, _NONE, dtype=np.int64)
        """Uniform link: the last step each UAV sent as a live sender."""
        self.sending = np.ones(self.n, dtype=bool)
        """Uniform link: who sent at the last broadcast (all, before the first)."""

    @property
    def last_step(self) -> np.ndarray:
        """``(receiver, sender)`` send step of the last packet received (a large negative number:
        none); derived from :attr:`live_until` when the link is uniform."""
        if not self.uniform:
            return self.pair_step
        lu = self.live_until
        last = np.minimum(np.minimum(lu[:, None], lu[None, :]), self.latest)
        np.fill_diagonal(last, _NONE)
        return last

    def _to_pairs(self) -> None:
        """Leave the uniform form: per-pair state rebuilt from it (received and in flight)."""
        last = self.last_step
        size = self.pending_step.shape[0]
        masks = np.zeros((size, self.n, self.n), dtype=bool)
        lu = self.live_until
        for q in range(int(self.counters[4])):  # packets in flight: both ends live when sent
            slot = (int(self.counters[3]) + q) % size
            live = lu >= self.pending_step[slot]
            masks[slot] = live[:, None] & live[None, :]
            np.fill_diagonal(masks[slot], False)
        self.pair_step, self.pending_mask, self.uniform = last, masks, False

    @property
    def latest(self) -> int:
        """The generation delivered most recently."""
        return int(self.counters[0])

    @property
    def sent(self) -> int:
        return int(self.counters[1])

    @property
    def lost(self) -> int:
        return int(self.counters[2])

    def broadcast(
        self,
        step: int,
        payload: np.ndarray,
        senders: np.ndarray,
        rng: np.random.Generator,
    ) -> None:
        """Queue the step-``step`` packet of every sender; loss and range are decided now.

        ``payload (n, payload_size)`` (positions first); ``senders`` is a boolean mask over UAVs
        (live UAVs send and receive).
        """
        self._ring[step % self.history] = payload
        if self.uniform and self._send_live(step, senders, rng):
            return
        mask = senders[None, :] & senders[:, None]  # [receiver, sender]
        np.fill_diagonal(mask, False)
        if self.range is not None:
            pos = payload[:, :3]
            sq = np.einsum("ik,ik->i", pos, pos)
            mask &= sq[:, None] + sq[None, :] - 2.0 * (pos @ pos.T) <= self.range**2
        self._send(step, mask, int(np.count_nonzero(mask)), rng)

    def broadcast_state(
        self, step: int, position: np.ndarray, velocity: np.ndarray, message: np.ndarray, senders: np.ndarray,
        rng: np.random.Generator,
    ) -> None:
        """:meth:`broadcast` of the payload [position, velocity, message] (the world's packets)."""
        if _jit.ENABLED and self.uniform:
            revived, attempted = compiled.broadcast_live(self._ring, step % self.history, position, velocity,
                                                         message, senders, self.live_until, self.sending, step)
            if not revived:
                self._send(step, _NO_PAIRS, attempted, rng)
                return
            self._to_pairs()
        if _jit.ENABLED and self.range is None:
            mask, attempted = compiled.broadcast_mask(self._ring, step % self.history, position, velocity, message,
                                                      senders)
            self._send(step, mask, attempted, rng)
        else:
            self.broadcast(step, np.concatenate([position, velocity, message], axis=1), senders, rng)

    def _send_live(self, step: int, senders: np.ndarray, rng: np.random.Generator) -> bool:
        """The uniform link's broadcast (numpy): the live senders noted; False (and nothing done)
        if one of them did not send last time — the caller then leaves the uniform form."""
        if (senders & ~self.sending).any():
            self._to_pairs()
            return False
        self.live_until[senders] = step
        self.sending[:] = senders
        live = int(np.count_nonzero(senders))
        self._send(step, _NO_PAIRS, live * (live - 1), rng)
        return True

    def _send(self, step: int, mask: np.ndarray, attempted: int, rng: np.random.Generator) -> None:
        """Apply loss to the ``attempted`` packets of ``mask`` and queue them."""
        c = self.counters
        size = self.pending_step.shape[0]
        if c[4] == size:  # sent without delivering (a caller of broadcast alone): the ring doubles
            order = (c[3] + np.arange(size)) % size
            self.pending_mask = np.concatenate([self.pending_mask[order], np.zeros_like(self.pending_mask)])
            self.pending_step = np.concatenate([self.pending_step[order], np.zeros_like(self.pending_step)])
            c[3], size = 0, 2 * size
        draw = rng.random((self.n, self.n), dtype=np.float32) if self.drop > 0.0 else _NO_DRAW
        if _jit.ENABLED:
            compiled.queue_packets(self.pending_mask, self.pending_step, c, mask, attempted, step, self.drop, draw)
            return
        c[1] += attempted
        if self.drop > 0.0:
            mask &= draw >= self.drop
            c[2] += attempted - int(np.count_nonzero(mask))
        tail = (c[3] + c[4]) % size
        self.pending_mask[tail] = mask
        self.pending_step[tail] = step
        c[4] += 1

    def deliver(self, now_step: int) -> None:
        """Hand over every queued packet whose latency has elapsed by step ``now_step``."""
        c = self.counters
        if _jit.ENABLED:
            compiled.deliver_packets(self.pending_mask, self.pending_step, c, self.pair_step, self.delay_steps,
                                     now_step)
            return
        size = self.pending_step.shape[0]
        while c[4] and self.pending_step[c[3]] + self.delay_steps <= now_step:
            head = int(c[3])
            sent_step = int(self.pending_step[head])
            if not self.uniform:
                np.copyto(self.pair_step, sent_step, where=self.pending_mask[head])
            c[0] = sent_step
            c[3] = (head + 1) % size
            c[4] -= 1

    def valid(self, now_step: int) -> np.ndarray:
        """``(receiver, sender)``: a packet was received and is at most max_age old."""
        return now_step - self.last_step <= self.max_age_steps

    def age(self, now_step: int) -> np.ndarray:
        """``(receiver, sender)`` age (s) of the last packet; meaningful where :meth:`valid`."""
        return (now_step - self.last_step) * self.dt

    def received(self, receivers: np.ndarray, senders: np.ndarray) -> np.ndarray:
        """Payloads receivers hold from senders (index arrays of one shape) ``(..., payload_size)``."""
        return self._ring[self.last_step[receivers, senders] % self.history, senders]

    def nearest(
        self, now_step: int, positions: np.ndarray, k: int
    ) -> tuple[np.ndarray, np.ndarray]:
        """The k senders nearest each receiver by last received position, nearest first.

        Returns ``(senders (n, k), ok (n, k))``; ``ok`` is False for invalid or padding slots.
        Ties are broken by sender index.  Squared distances are formed from the differences of
        positions (exact to rounding, unlike the ‖p‖² + ‖q‖² − 2 p·q of a matrix product, which
        cancels in a field thousands of metres wide).
        """
        return smallest(self._received_sq_distance(now_step, positions), k)

    def neighbor_block(self, now_step: int, positions: np.ndarray, k: int) -> np.ndarray:
        """The observation's neighbor slots ``(n, k, payload_size + 2)``: for the k nearest
        senders (:meth:`nearest`), the last received payload with its position made relative
        to the receiver, the packet's age (s) and 1 (valid); invalid or padding slots all zeros."""
        if _jit.ENABLED:
            return compiled.neighbor_block(self._ring, self.pair_step, self.live_until, self.latest, self.history,
                                           now_step, self.max_age_steps, self.dt, positions, k)
        pick, ok = self.nearest(now_step, positions, k)
        rows = np.arange(self.n)[:, None]
        got = self.received(np.broadcast_to(rows, pick.shape), pick)  # (n, k, payload)
        got[..., S.NB_POSITION:S.NB_POSITION + 3] -= positions[:, None, :]
        age = self.age(now_step)[rows, pick]
        block = np.concatenate([got, age[..., None], np.ones((self.n, k, 1))], axis=2)
        block[~ok] = 0.0
        return block

    def _received_sq_distance(self, now_step: int, positions: np.ndarray) -> np.ndarray:
        """``(receiver, sender)`` squared distance to the last received position (inf: invalid)."""
        last = self.last_step
        senders = np.arange(self.n)[None, :]
        rel = self._ring[last % self.history, senders, :3] - positions[:, None, :]
        d2 = (rel * rel).sum(axis=-1)
        d2[now_step - last > self.max_age_steps] = np.inf
        return d2


def smallest(values: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Column indices of the k smallest finite entries of each row, ascending (ties by index),
    and which of the k picks are real (finite, not padding)."""
    if _jit.ENABLED:
        return compiled.smallest(values, k)
    rows, cols = values.shape
    kk = min(k, cols)
    chosen = np.zeros((rows, k), dtype=np.intp)
    ok = np.zeros((rows, k), dtype=bool)
    if kk == 0:
        return chosen, ok
    r = np.arange(rows)[:, None]
    # a stable sort, not argpartition: a partition breaks ties at the k-th value arbitrarily
    pick = np.argsort(values, axis=1, kind="stable")[:, :kk]
    chosen[:, :kk] = pick
    ok[:, :kk] = np.isfinite(values[r, pick])
    return chosen, ok
