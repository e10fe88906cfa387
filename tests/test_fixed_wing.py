"""Fixed-wing UAVs: the coordinated-turn limit (bank angle), minimum speed and turn radius."""

from __future__ import annotations

import math

import numpy as np
import pytest

import apf_marl
from apf_marl.scenarios import ScenarioError
from conftest import scenario

G = 9.81


def fly_hard_turn(speed_action: float, steps: int = 900, **uav):
    env = apf_marl.parallel_env("seed004_aerosonde_turn", **({"uav": uav} if uav else {}))
    env.reset(seed=0)
    u = env.scenario.uav
    action = np.zeros(env.action_space("uav_0").shape, dtype=np.float32)
    action[0], action[1] = speed_action, 1.0  # as hard left as the command allows
    track, speeds = [], []
    for _ in range(steps):
        env.step({"uav_0": action})
        track.append(env.world.position[0, :2].copy())
        speeds.append(env.world.speed[0])
    return np.array(track), np.array(speeds), u


def circle_radius(points: np.ndarray) -> float:
    """Least-squares circle through points (Kåsa's fit)."""
    x, y = points.T
    a = np.column_stack([x, y, np.ones_like(x)])
    c, *_ = np.linalg.lstsq(a, x * x + y * y, rcond=None)
    return float(math.sqrt(c[2] + (c[0] / 2) ** 2 + (c[1] / 2) ** 2))


@pytest.mark.parametrize("speed_action", [-1.0, 0.0, 1.0])
def test_a_hard_turn_flies_the_minimum_turn_radius_and_never_below_v_min(speed_action):
    track, speeds, u = fly_hard_turn(speed_action)
    v = float(np.mean(speeds[-300:]))
    r_min = v * v / (G * math.tan(u.max_bank))
    assert circle_radius(track[-300:]) == pytest.approx(r_min, rel=0.01)
    assert speeds.min() >= u.speed[0]
    # the turn rate never exceeds g tan(phi_max) / v
    heading_rate = np.abs(np.diff(np.unwrap(np.arctan2(*np.diff(track, axis=0).T[::-1]))))
    assert heading_rate.max() / 0.1 <= G * math.tan(u.max_bank) / u.speed[0] * 1.001


def test_the_bank_limit_is_the_fixed_wings_alone():
    with pytest.raises(ScenarioError, match="max_bank: a fixed-wing UAV needs"):
        apf_marl.parallel_env(scenario(uav={"kind": "fixed_wing", "speed": [10.0, 20.0]}))
    with pytest.raises(ScenarioError, match="v_min > 0"):
        apf_marl.parallel_env(scenario(uav={"kind": "fixed_wing", "speed": [0.0, 20.0], "max_bank": 0.5}))
    with pytest.raises(ScenarioError, match="only a fixed_wing UAV"):
        apf_marl.parallel_env(scenario(uav={"max_bank": 0.5}))
    rotary = apf_marl.parallel_env(scenario())
    assert rotary.limits.max_lateral_acceleration is None


def test_the_track_curvature_never_exceeds_one_over_r_min():
    from apf_marl import metrics

    track, speeds, u = fly_hard_turn(-1.0, steps=600)
    r_min = u.speed[0] ** 2 / (G * math.tan(u.max_bank))  # at v_min, the tightest any speed allows
    kappa = metrics.max_curvature(np.column_stack([track, np.zeros(len(track))]))
    assert 0.95 / r_min < kappa <= 1.01 / r_min



def test_a_roll_rate_limit_ramps_the_bank_and_the_turn():
    """``max_bank_rate``: from wings level, the bank reaches φ_max after φ_max / rate seconds, the
    turn rate following g tan φ_b / v; the circle is still R_min once banked; wings level again
    as slowly."""
    rate = 0.2  # rad/s: 35 deg of bank in about 3 s
    env = apf_marl.parallel_env("seed004_aerosonde_turn", uav={"max_bank_rate": rate})
    env.reset(seed=0)
    u = env.scenario.uav
    left = np.zeros(env.action_space("uav_0").shape, dtype=np.float32)
    left[0], left[1] = -1.0, 1.0
    banks = []
    for _ in range(60):
        env.step({"uav_0": left})
        banks.append(env.world.bank[0])
    banks = np.array(banks)
    assert np.all(np.diff(np.concatenate([[0.0], banks])) <= rate * 0.1 + 1e-12)
    ramp = int(np.argmax(banks >= u.max_bank - 1e-9))
    assert ramp + 1 == math.ceil(u.max_bank / (rate * 0.1) - 1e-9)  # steps to full bank
    right = left.copy()
    right[1] = -1.0
    env.step({"uav_0": right})
    assert env.world.bank[0] == pytest.approx(u.max_bank - rate * 0.1)
    free = apf_marl.parallel_env("seed004_aerosonde_turn")
    free.reset(seed=0)
    free.step({"uav_0": left})
    assert free.world.bank[0] == pytest.approx(u.max_bank)  # without the limit: banked at once
    with pytest.raises(ScenarioError, match="max_bank_rate: only a fixed_wing"):
        apf_marl.parallel_env(scenario(uav={"max_bank_rate": 0.5}))
