"""The surface block of the policy's features: range rays and closest surface points."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

import apf_marl  # noqa: E402
from apf_marl import slots as S  # noqa: E402
from apf_marl.training import TrainConfig  # noqa: E402
from apf_marl.training.features import PolicyFeatures  # noqa: E402
from apf_marl.training.surface import RAY_DIRECTIONS, RAY_LENGTH  # noqa: E402

AHEAD, RIGHT, LEFT, DOWN = 5, 0, 10, 12  # indices into RAY_DIRECTIONS


def _two_uavs(layout) -> np.ndarray:
    """UAV 0 in mid-field heading east with a 40 m wide, 600 m tall cylinder centred 100 m ahead;
    UAV 1 50 m above the floor and 100 m from the east wall, heading north, nothing sensed."""
    raw = np.zeros((2, layout.size), dtype=np.float32)
    raw[:, S.GOAL_DISTANCE] = 100.0
    raw[0, 0:3] = (2500.0, 2500.0, 100.0)
    raw[1, 0:3] = (4900.0, 2500.0, 50.0)
    raw[1, S.HEADING] = np.pi / 2
    slot = layout.obstacle_slice.start
    raw[0, slot + S.OB_TYPE] = 1.0
    raw[0, slot + S.OB_CENTER:slot + S.OB_CENTER + 3] = (100.0, 0.0, 0.0)
    raw[0, slot + S.OB_DIMENSIONS:slot + S.OB_DIMENSIONS + 3] = (40.0, 40.0, 600.0)
    raw[0, slot + S.OB_CLEARANCE] = 80.0
    raw[0, slot + S.OB_VALID] = 1.0
    return raw


def test_the_rays_stop_at_the_obstacle_the_walls_and_the_floor_and_the_closest_point_is_exact():
    """Straight ahead UAV 0's ray ends 80 m out, at the cylinder's face; the ray pitched 25° down
    meets the same face after 80 / cos 25°; the side rays run free.  UAV 1's right-hand ray meets
    the east wall at 100 m, its down ray the floor at 50 / sin 25°.  Every ray stops within the
    2 m of a sphere-tracing step short of the surface.  The cylinder's closest point is 80 m
    straight ahead, over ρ0; the empty slots read 0."""
    env = apf_marl.parallel_env("monte_carlo_5km")
    env.reset(seed=0)
    plain = PolicyFeatures(env.layout, env.scenario)
    f = PolicyFeatures(env.layout, env.scenario, surface=True)
    n_rays, m = len(RAY_DIRECTIONS), env.layout.n_obstacles
    assert f.size == plain.size + n_rays + 3 * m
    out = f(_two_uavs(env.layout))
    np.testing.assert_array_equal(out[:, :plain.size], plain(_two_uavs(env.layout)))
    rays = out[:, plain.size:plain.size + n_rays] * RAY_LENGTH
    expected = {(0, AHEAD): 80.0, (0, DOWN): 80.0 / np.cos(np.radians(25.0)),
                (1, RIGHT): 100.0, (1, DOWN): 50.0 / np.sin(np.radians(25.0))}
    for (uav, ray), d in expected.items():
        assert d - 2.0 <= rays[uav, ray] <= d + 1e-3, (uav, ray, rays[uav, ray], d)
    assert rays[0, RIGHT] == rays[0, LEFT] == RAY_LENGTH
    assert rays[1, AHEAD] == RAY_LENGTH  # 2,500 m to the north wall
    closest = out[:, plain.size + n_rays:].reshape(2, m, 3)
    rho = env.scenario.uav.sensing_range
    np.testing.assert_allclose(closest[0, 0], [80.0 / rho, 0.0, 0.0], atol=1e-5)
    np.testing.assert_array_equal(closest[0, 1:], 0.0)
    np.testing.assert_array_equal(closest[1], 0.0)


def test_the_surface_block_is_off_by_default_and_reaches_the_training_env():
    """Runs saved before the switch load as trained; with it on, the vector env's observations
    carry the block, rays inside [0, 1]."""
    from apf_marl.training.vector_vec_env import VectorSwarmVecEnv

    assert TrainConfig().surface_features is False
    assert TrainConfig(surface_features=True).feature_switches() == {"bounds": False, "surface": True,
                                                                     "course": False}
    plain = VectorSwarmVecEnv("train_fields_2km", 2, seed=5)
    venv = VectorSwarmVecEnv("train_fields_2km", 2, seed=5, feature_switches={"surface": True})
    obs = venv.reset()
    n_rays = len(RAY_DIRECTIONS)
    assert obs.shape[1] == plain.observation_space.shape[0] + n_rays + 3 * venv.vec.layout.n_obstacles
    for _ in range(20):
        obs, *_ = venv.step(np.zeros((venv.num_envs, 3), dtype=np.float32))
        rays = obs[:, plain.observation_space.shape[0]:][:, :n_rays]
        assert ((rays >= 0.0) & (rays <= 1.0)).all()


@pytest.mark.skipif(not __import__("apf_marl")._jit.AVAILABLE, reason="numba (the fast extra) is not installed")
def test_the_compiled_rays_are_the_numpy_rays_bit_for_bit(monkeypatch):
    """The sphere-tracing kernel against the numpy reference on fields with cylinders, U-shapes
    and nothing sensed, along a flown path (the surface block of 8 UAVs over 300 steps)."""
    from apf_marl import _jit, controllers
    from apf_marl.training.surface import SurfaceView

    env = apf_marl.vector_env("train_fields_2km", num_envs=8)
    obs, _ = env.reset(seed=list(range(8)))
    ctrl = controllers.make_vector("negotiated_apf", env)
    ctrl.reset(seeds=env.reset_seeds)
    view = SurfaceView(env.layout, env.scenario.bounds.min, env.scenario.bounds.max, 400.0)
    batches = []
    for _ in range(300):
        batches.append(obs.reshape(-1, obs.shape[-1]).astype(np.float64))
        obs, *_ = env.step(ctrl.act(obs, np.ones(obs.shape[:2], dtype=bool)))
    raw = np.concatenate(batches)
    empty = raw[:5].copy()
    empty[:, env.layout.obstacle_slice] = 0.0
    for batch in (raw, empty, raw[:1]):
        monkeypatch.setattr(_jit, "ENABLED", True)
        fast = view(batch)
        monkeypatch.setattr(_jit, "ENABLED", False)
        reference = view(batch)
        assert fast.tobytes() == reference.tobytes()
    rays = view(raw)[:, :len(RAY_DIRECTIONS)]
    assert (rays < 1.0).mean() > 0.05  # obstacles were in reach of the rays
