"""Metrics on hand-built trajectories with known answers."""

from __future__ import annotations

import numpy as np
import pytest

from apf_marl import metrics
from apf_marl.rollout import Episode


def episode(positions, velocities=None, headings=None, gammas=None, event="goal", dt=1.0, goal=None, kind="rotary"):
    p = np.asarray(positions, dtype=float)[:, None, :]
    T = p.shape[0]
    v = np.zeros_like(p) if velocities is None else np.asarray(velocities, dtype=float)[:, None, :]
    h = np.zeros((T, 1)) if headings is None else np.asarray(headings, dtype=float)[:, None]
    g = np.zeros((T, 1)) if gammas is None else np.asarray(gammas, dtype=float)[:, None]
    return Episode(
        scenario="hand", agents=["uav_0"], positions=p, velocities=v, speeds=np.linalg.norm(v, axis=-1),
        headings=h, gammas=g, events={"uav_0": event}, end_step={"uav_0": T - 1},
        min_separation_agent=np.array([np.inf]), min_clearance_agent=np.array([50.0]),
        starts=p[0].copy(), goals=(p[-1] if goal is None else np.asarray(goal, dtype=float)[None]).copy(),
        dt=dt, safe_distance=10.0, uav_kind=kind, act_time=1e-4, wall_time=0.5, steps=T - 1,
    )


def test_straight_line():
    ep = episode([[10.0 * k, 0.0, 100.0] for k in range(11)], velocities=[[10.0, 0.0, 0.0]] * 11)
    m = metrics.episode_metrics(ep)
    assert m.success and m.collisions == 0
    assert m.path_length == pytest.approx(100.0)
    assert m.rmse == pytest.approx(0.0) and m.heading_change == 0.0 and m.maneuvering_agents == 0
    assert m.steps == 10 and m.time_to_goal == 10.0
    assert m.energy == pytest.approx(metrics.RotaryWing().power(np.array(10.0)) * 10.0)


def test_hover_power_matches_the_published_constants():
    rw = metrics.RotaryWing()
    assert rw.p0 == pytest.approx(79.86, abs=0.01)
    assert rw.pi == pytest.approx(88.63, abs=0.01)
    assert rw.v0 == pytest.approx(4.03, abs=0.01)
    assert rw.power(np.array(0.0)) == pytest.approx(rw.p0 + rw.pi)


def test_circle():
    n, r = 360, 50.0
    th = np.linspace(0.0, 2 * np.pi, n + 1)
    pos = np.stack([r * np.cos(th), r * np.sin(th), np.full_like(th, 100.0)], axis=1)
    headings = np.mod(th + np.pi / 2 + np.pi, 2 * np.pi) - np.pi  # tangent direction, wrapped
    ep = episode(pos, headings=headings, goal=[r, 0.0, 100.0])
    m = metrics.agent_metrics(ep, 0, angle_threshold=np.deg2rad(0.5))
    assert m.path_length == pytest.approx(2 * n * r * np.sin(np.pi / n))
    assert m.heading_change == pytest.approx(2 * np.pi)
    assert m.heading_change_max == pytest.approx(2 * np.pi / n)
    assert m.heading_changes == n  # every step turns by 1° > 0.5°
    assert m.max_deviation == pytest.approx(2 * r, rel=1e-3) and m.maneuvering


def test_collision_counts_by_kind_and_is_not_a_success():
    ep = episode([[0.0, 0.0, 100.0], [5.0, 0.0, 100.0]], event="obstacle", goal=[100.0, 0.0, 100.0])
    m = metrics.episode_metrics(ep)
    assert not m.success and m.collisions == 1 and m.collisions_obstacle == 1 and m.collisions_uav == 0
    assert np.isnan(m.time_to_goal)


def test_ninety_degree_turn():
    leg = np.linspace(0.0, 100.0, 101)
    east = np.stack([leg, np.zeros_like(leg), np.full_like(leg, 100.0)], axis=1)
    north = np.stack([np.full_like(leg, 100.0), leg, np.full_like(leg, 100.0)], axis=1)[1:]
    pos = np.concatenate([east, north])
    headings = np.concatenate([np.zeros(101), np.full(100, np.pi / 2)])
    ep = episode(pos, headings=headings)
    m = metrics.agent_metrics(ep, 0)
    assert m.path_length == pytest.approx(200.0)
    assert m.heading_change == pytest.approx(np.pi / 2) and m.heading_change_max == pytest.approx(np.pi / 2)
    assert m.heading_changes == 1
    # distance of each point to the diagonal y = x (the start–goal line), by brute force
    dense = np.linspace(0, 1, 200001)[:, None] * np.array([100.0, 100.0, 0.0]) + [0.0, 0.0, 100.0]
    d = np.array([np.min(np.linalg.norm(dense - q, axis=1)) for q in pos])
    assert m.rmse == pytest.approx(np.sqrt(np.mean(d**2)), rel=1e-4)
    assert m.max_deviation == pytest.approx(100.0 / np.sqrt(2))


def test_heading_wraps_across_pi():
    total, largest, count = metrics.angle_changes(np.array([np.pi - 0.01, -np.pi + 0.01]), threshold=0.001)
    assert total == pytest.approx(0.02) and count == 1


def test_fixed_wing_energy_straight_and_level():
    v = np.array([[20.0, 0.0, 0.0]] * 11)
    e = metrics.energy(v, dt=1.0, kind="fixed_wing")
    fw = metrics.FixedWing()
    assert e == pytest.approx((fw.c1 * 20.0**3 + fw.c2 / 20.0) * 10.0)
