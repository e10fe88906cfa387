"""The geodesic progress rewards (``progress_reward: geodesic`` and ``geodesic_climb``,
apf_marl/training/geodesic.py)."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("scipy")
pytest.importorskip("stable_baselines3")

import apf_marl  # noqa: E402
from apf_marl.training.config import TrainConfig, TrainConfigError  # noqa: E402
from apf_marl.training.geodesic import GeodesicField  # noqa: E402
from apf_marl.training.vector_vec_env import VectorSwarmVecEnv  # noqa: E402
from apf_marl.world.obstacles import ObstacleField  # noqa: E402


def test_in_the_open_the_geodesic_distance_is_the_straight_line():
    """No obstacle: Φ is the straight-line distance to within the 16-neighbourhood's 2.7 % (and
    within a metre next to the goal, where the source's edges are exact)."""
    goal = np.array([730.0, 410.0, 100.0])
    field = GeodesicField(ObstacleField.empty(), np.zeros(3), np.array([2000.0, 2000.0, 600.0]), goal, margin=10.0)
    rng = np.random.default_rng(0)
    points = np.column_stack([rng.uniform(0, 2000, (500, 2)), rng.uniform(50, 300, 500)])
    straight = np.linalg.norm(points - goal, axis=1)
    ratio = field(points) / straight
    assert ratio.min() > 0.995 and ratio.max() < 1.03
    near = goal + np.array([[5.0, 0.0, 0.0], [0.0, -8.0, 3.0]])
    assert np.allclose(field(near), np.linalg.norm(near - goal, axis=1), atol=1.0)


def u_trap_field(margin: float | None = None) -> tuple[GeodesicField, np.ndarray]:
    """u_trap's Φ keeping ``margin`` (None: its L_safe), and its goal."""
    env = apf_marl.parallel_env("u_trap")
    env.reset(seed=0)
    s = env.scenario
    goal = env.world.goal[0]
    margin = s.uav.safe_distance if margin is None else margin
    return GeodesicField(env.world.obstacles, s.bounds.min, s.bounds.max, goal, margin), goal


def test_the_bottom_of_a_u_is_farther_from_the_goal_than_its_mouth():
    """u_trap: the goal lies behind the U's base. In a straight line the cavity's bottom is
    300 m nearer the goal than a point 50 m outside the mouth; around the arms it is farther, by
    the extra way to an arm's end (√(250² + 210²) − √(50² + 210²) ≈ 110 m)."""
    field, goal = u_trap_field()
    bottom, mouth = np.array([100.0, 0.0, 100.0]), np.array([-200.0, 0.0, 100.0])
    straight = np.linalg.norm(np.stack([bottom, mouth]) - goal, axis=1)
    phi = field(np.stack([bottom, mouth]))
    assert straight[0] < straight[1] - 250
    assert phi[0] > phi[1] + 100
    # the way from the mouth goes round an arm's end (±200 m), never through the base
    assert phi[1] >= np.hypot(-150 - (-200), 210) + np.hypot(600 - (-150), 210) - 20


def fly(progress: str, steps: int, turn_from: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Fly u_trap's UAV at full speed straight at its goal (it starts facing it), from step
    ``turn_from`` on turning at full rate for 63 steps (0.5 rad/s for 6.3 s: about π), then
    straight again: (x positions, rewards)."""
    env = VectorSwarmVecEnv("u_trap", 1, seed=0, progress=progress)
    env.reset()
    xs, rewards = [], []
    for k in range(steps):
        turn = 1.0 if turn_from is not None and turn_from <= k < turn_from + 63 else 0.0
        env.step_async(np.array([[1.0, turn, 0.0]], dtype=np.float32))
        _, r, done, _ = env.step_wait()
        assert not done[0]
        xs.append(env.vec.envs[0].world.position[0, 0])
        rewards.append(r[0])
    return np.array(xs), np.array(rewards)


def test_flying_into_the_u_pays_under_the_straight_line_and_costs_under_the_geodesic():
    """Straight at the goal into the U's cavity: each step inside is progress for the env's
    straight-line reward and a loss for the geodesic one, the more so the deeper it goes (the
    way out round an arm's end grows by cos of its angle to the axis: ≈ 0.3 a metre at the
    mouth, ≈ 0.8 near the bottom)."""
    xs, straight = fly("euclidean", 340)
    xs_g, geodesic = fly("geodesic", 340)
    assert np.array_equal(xs, xs_g)  # the reward option changes no dynamics
    inside = (xs > -100) & (xs < 80)
    assert inside.sum() > 80
    assert straight[inside].min() > 0.9 and geodesic[inside].max() < -0.15
    assert geodesic[inside][-10:].mean() < -0.6


def test_turning_back_out_of_the_u_is_progress_under_the_geodesic():
    """Into the cavity, a half turn at its middle, and back out: on the way out the
    straight-line reward pays less than nothing and the geodesic one more than nothing."""
    xs, straight = fly("euclidean", 480, turn_from=300)
    _, geodesic = fly("geodesic", 480, turn_from=300)
    out = (np.arange(480) >= 370) & (xs > -140)  # turned, flying back to the mouth, still inside
    assert out.sum() > 40 and np.all(np.diff(xs[out]) < 0)
    assert straight[out].mean() < -0.5 and geodesic[out].mean() > 0.5


GAMMA_MAX = 0.5
"""rad: the default ``uav.flight_path_angle`` bound of every single-UAV scenario here."""


def spiral_up(goal: np.ndarray, below: float, metres: float, radius: float = 40.0) -> np.ndarray:
    """Points every metre along a circle of ``radius`` round the goal's vertical, flown at
    γ_max from ``below`` metres under it: the way a UAV under its goal climbs to it (it cannot
    climb in place)."""
    s = np.arange(int(metres) + 1, dtype=float)
    angle = s * np.cos(GAMMA_MAX) / radius
    return np.column_stack([goal[0] - radius * np.cos(angle), goal[1] + radius * np.sin(angle),
                            goal[2] - below + s * np.sin(GAMMA_MAX)])


def test_with_the_climb_bound_a_uav_below_its_goal_is_paid_for_climbing_to_it():
    """60 m below the goal, 40 m beside it: the shortest way up is a spiral at γ_max, at least
    60 / sin 0.5 ≈ 125 m long. With the bound, Φ is that length and each metre of the spiral is a
    metre of progress until the climb left is shallow enough for a straight line (about 22 m
    below); with the altitude difference in quadrature alone, Φ starts at 72 m and the same 75 m
    of spiral are paid a third as much."""
    goal = np.array([1000.0, 1000.0, 160.0])
    field = GeodesicField(ObstacleField.empty(), np.zeros(3), np.array([2000.0, 2000.0, 600.0]), goal, margin=10.0)
    climb = (-GAMMA_MAX, GAMMA_MAX)
    path = spiral_up(goal, 60.0, 75.0)
    bounded, quadrature = field(path, climb), field(path)
    assert quadrature[0] == pytest.approx(np.hypot(40.0, 60.0), abs=0.5)
    assert bounded[0] == pytest.approx(60.0 / np.sin(GAMMA_MAX), abs=0.5)
    assert np.allclose(-np.diff(bounded), 1.0, atol=0.02)
    assert quadrature[0] - quadrature[-1] < 0.4 * (bounded[0] - bounded[-1])
    # far from the goal a shallow climb is a straight line either way
    far = np.array([[100.0, 200.0, 100.0]])
    assert field(far, climb)[0] == field(far)[0]
    # a goal below is bounded by the descent angle (here the same)
    above = goal + np.array([0.0, 5.0, 60.0])
    assert field(above[None], climb)[0] == pytest.approx(60.0 / np.sin(GAMMA_MAX), abs=0.5)


def test_a_wider_margin_pays_the_way_that_keeps_it():
    """u_trap's mouth, going round an arm's end: Φ with a 30 m margin is longer than with L_safe
    (10 m), by about the extra offset from each of the two corners it rounds (within a few cells),
    and the vector env builds its fields with the margin it is given."""
    mouth = np.array([[-200.0, 0.0, 100.0]])
    near = u_trap_field(10.0)[0](mouth)[0]
    wide = u_trap_field(30.0)[0](mouth)[0]
    assert 10.0 < wide - near < 80.0
    vec = VectorSwarmVecEnv("u_trap", 1, seed=0, progress="geodesic", progress_margin=30.0)
    vec.reset()
    assert vec.progress.margin == 30.0
    default = VectorSwarmVecEnv("u_trap", 1, progress="geodesic")
    assert default.progress.margin == default.vec.scenario.uav.safe_distance


def test_the_setting_is_validated_and_reaches_the_vector_env():
    assert TrainConfig.parse({"progress_reward": "geodesic"}).progress_reward == "geodesic"
    assert VectorSwarmVecEnv("u_trap", 1, progress="geodesic_climb").progress.climb == (-GAMMA_MAX, GAMMA_MAX)
    assert VectorSwarmVecEnv("u_trap", 1, progress="geodesic").progress.climb is None
    with pytest.raises(TrainConfigError, match="progress_reward.*'euclidean', 'geodesic' or 'geodesic_climb'"):
        TrainConfig.parse({"progress_reward": "around"})
    with pytest.raises(ValueError, match="progress.*allowed: euclidean, geodesic, geodesic_climb"):
        VectorSwarmVecEnv("u_trap", 1, progress="around")
    assert TrainConfig.parse({"progress_reward": "geodesic", "geodesic_margin": 20.0}).geodesic_margin == 20.0
    with pytest.raises(TrainConfigError, match="geodesic_margin.*geodesic progress_reward only"):
        TrainConfig.parse({"geodesic_margin": 20.0})
    with pytest.raises(TrainConfigError, match="geodesic_margin.*greater than or equal to 0"):
        TrainConfig.parse({"progress_reward": "geodesic", "geodesic_margin": -1.0})
    with pytest.raises(ValueError, match="progress_margin applies to a geodesic progress only"):
        VectorSwarmVecEnv("u_trap", 1, progress_margin=20.0)
