"""The collision-course block of the policy's features (apf_marl.training.course)."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from apf_marl import slots as S  # noqa: E402
from apf_marl.environment.observation import ObservationLayout  # noqa: E402
from apf_marl.training import TrainConfig  # noqa: E402
from apf_marl.training.course import COURSE_SLOT_SIZE, CourseView  # noqa: E402

LAYOUT = ObservationLayout(n_neighbors=2, n_obstacles=1, message_size=2)
L_SAFE = 10.0  # D = 50 m


def _own(heading: float = 0.0, speed: float = 20.0) -> np.ndarray:
    raw = np.zeros(LAYOUT.size)
    raw[S.HEADING] = heading
    raw[S.VELOCITY:S.VELOCITY + 3] = (speed * np.cos(heading), speed * np.sin(heading), 0.0)
    return raw


def _hear(raw: np.ndarray, slot: int, rel, velocity, age: float = 0.0) -> np.ndarray:
    start = LAYOUT.neighbor_slice.start + slot * LAYOUT.neighbor_size
    raw[start + S.NB_POSITION:start + S.NB_POSITION + 3] = rel
    raw[start + S.NB_VELOCITY:start + S.NB_VELOCITY + 3] = velocity
    raw[start + S.nb_age(LAYOUT.message_size)] = age
    raw[start + S.nb_valid(LAYOUT.message_size)] = 1.0
    return raw


def _block(*rows: np.ndarray, fed: int = 2) -> np.ndarray:
    return CourseView(LAYOUT, fed, L_SAFE)(np.stack(rows)).reshape(len(rows), fed, COURSE_SLOT_SIZE)


def test_head_on_crossing_wide_and_parting_courses():
    """Head on at 100 m closing at 40 m/s: threat 1 at t* = 2.5 s, no side; a neighbour that
    will pass 30 m to the left: threat 1 − 30/50 on the left; one 80 m behind drawing apart, or one whose
    closest approach lies beyond the 10 s horizon: nothing."""
    head_on = _hear(_own(), 0, (100.0, 0.0, 0.0), (-20.0, 0.0, 0.0))
    left = _hear(_own(), 0, (100.0, 30.0, 0.0), (-20.0, 0.0, 0.0))
    parting = _hear(_own(), 0, (-80.0, 0.0, 0.0), (-20.0, 0.0, 0.0))
    far = _hear(_own(), 0, (1000.0, 0.0, 0.0), (-20.0, 0.0, 0.0))
    out = _block(head_on, left, parting, far)
    np.testing.assert_allclose(out[0, 0], [1.0, 0.75, 0.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(out[1, 0], [0.4, 0.4 * 0.75, 0.0, 0.4, 0.0], atol=1e-12)
    np.testing.assert_array_equal(out[2:], 0.0)
    np.testing.assert_array_equal(out[:, 1], 0.0)  # empty slot


def test_the_side_is_in_the_heading_frame_and_the_packet_is_dead_reckoned():
    """Flying north, a neighbour that passes 30 m to the west passes on the left; a packet 1 s old
    from a neighbour closing head on puts it 20 m nearer, so the closest approach comes 0.5 s sooner."""
    north = _hear(_own(np.pi / 2), 0, (-30.0, 100.0, 0.0), (0.0, -20.0, 0.0))
    old = _hear(_own(), 0, (100.0, 0.0, 0.0), (-20.0, 0.0, 0.0), age=1.0)
    above = _hear(_own(), 0, (100.0, 0.0, 20.0), (-20.0, 0.0, 0.0))
    out = _block(north, old, above)
    np.testing.assert_allclose(out[0, 0], [0.4, 0.3, 0.0, 0.4, 0.0], atol=1e-12)
    np.testing.assert_allclose(out[1, 0, :2], [1.0, 1.0 - 2.0 / 10.0], atol=1e-12)
    np.testing.assert_allclose(out[2, 0], [0.6, 0.45, 0.0, 0.0, 0.6], atol=1e-12)


def test_slots_beyond_the_layout_are_empty_and_fewer_are_refused():
    row = _hear(_own(), 1, (100.0, 0.0, 0.0), (-20.0, 0.0, 0.0))
    out = _block(row, fed=5)
    assert out[0, 1, 0] == 1.0
    np.testing.assert_array_equal(out[0, [0, 2, 3, 4]], 0.0)
    with pytest.raises(ValueError, match="n_neighbors=1"):
        CourseView(LAYOUT, 1, L_SAFE)


def test_the_switch_reaches_the_features_and_a_saved_policy_reads_its_slot_count(tmp_path):
    """Off by default; on, it adds 5 inputs per fed neighbour slot, and a policy trained on 6 slots
    flies a 4-UAV field (3 slots) with the missing ones empty in both blocks."""
    import apf_marl
    from apf_marl import policies
    from apf_marl.training import train

    assert TrainConfig().course_features is False
    assert TrainConfig(course_features=True).feature_switches()["course"] is True
    cfg = TrainConfig(scenario="train_swarm_5km", timesteps=256, n_envs=2, n_steps=16, batch_size=32, n_epochs=1,
                      net_arch=[8], bounds_features=True, course_features=True)
    out = tmp_path / "run"
    path = train(cfg, out, progress=False)
    env = apf_marl.parallel_env("monte_carlo_5km_swarm", generator={"n_uavs": 4})
    policy = policies.make(f"ppo:{path}", env)
    assert policy.features.n_neighbors == 6 and policy.features.course.n_neighbors == 6
    obs, _ = env.reset(seed=0)
    actions = policy.act(obs)
    assert set(actions) == set(env.agents)
    assert all(np.isfinite(a).all() for a in actions.values())


def test_the_threat_distance_is_a_setting_of_its_own():
    """``course_distance`` sets D: the neighbour that passes 30 m to the left is no threat at
    D = 20 m, and one that passes 10 m away is a threat of 1 − 10/20; it is refused without the
    block, as a bad value is."""
    from apf_marl.training import TrainConfigError

    left = _hear(_own(), 0, (100.0, 30.0, 0.0), (-20.0, 0.0, 0.0))
    near = _hear(_own(), 0, (100.0, 10.0, 0.0), (-20.0, 0.0, 0.0))
    out = CourseView(LAYOUT, 2, L_SAFE, distance=20.0)(np.stack([left, near])).reshape(2, 2, COURSE_SLOT_SIZE)
    np.testing.assert_array_equal(out[0], 0.0)
    np.testing.assert_allclose(out[1, 0, :4], [0.5, 0.375, 0.0, 0.5], atol=1e-12)
    config = TrainConfig(course_features=True, course_distance=20.0)
    assert config.feature_switches()["course_distance"] == 20.0
    assert "course_distance" not in TrainConfig(course_features=True).feature_switches()
    with pytest.raises(TrainConfigError, match="course_distance: .*course_features: true only"):
        TrainConfig.parse({"course_distance": 20.0})
    with pytest.raises(TrainConfigError, match="course_distance"):
        TrainConfig.parse({"course_features": True, "course_distance": -1.0})
    with pytest.raises(ValueError, match="course distance must be > 0"):
        CourseView(LAYOUT, 2, L_SAFE, distance=0.0)
