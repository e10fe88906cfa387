"""The compiled kernels (numba, the ``fast`` extra) against the numpy code they mirror.

Bit-identical, not merely close: results must not depend on whether numba is installed.  Every
comparison is of raw bytes.
"""

from __future__ import annotations

import numpy as np
import pytest

import apf_marl
from apf_marl import _jit, controllers
from apf_marl.rollout import run_episode
from apf_marl.scenarios import build_obstacles
from apf_marl.scenarios.spec import BoxSpec, CylinderSpec, UShapeSpec
from apf_marl.world.kinematics import UavLimits, integrate

pytestmark = pytest.mark.skipif(not _jit.AVAILABLE, reason="numba (the fast extra) is not installed")


def both(monkeypatch, fn):
    """``fn()`` with the compiled kernels, then with the numpy reference."""
    monkeypatch.setattr(_jit, "ENABLED", True)
    fast = fn()
    monkeypatch.setattr(_jit, "ENABLED", False)
    return fast, fn()


def assert_same_bits(fast, reference):
    for f, r in zip(np.atleast_1d(fast) if not isinstance(fast, tuple) else fast,
                    np.atleast_1d(reference) if not isinstance(reference, tuple) else reference):
        f, r = np.asarray(f), np.asarray(r)
        assert f.shape == r.shape and f.dtype == r.dtype
        assert f.tobytes() == r.tobytes(), f"{np.flatnonzero(f.ravel() != r.ravel())[:5]} differ"


def random_field(rng: np.random.Generator, n: int):
    specs = []
    for _ in range(n):
        kind = rng.integers(3)
        c = rng.uniform(-80, 80, 2).tolist()
        if kind == 0:
            specs.append(CylinderSpec(type="cylinder", center=c, radius=float(rng.uniform(1, 20)),
                                      height=[0.0, float(rng.uniform(5, 60))]))
        elif kind == 1:
            specs.append(BoxSpec(type="box", center=c + [float(rng.uniform(0, 30))],
                                 size=rng.uniform(1, 30, 3).tolist(), yaw=float(rng.uniform(-4, 4))))
        else:
            w = float(rng.uniform(10, 60))
            specs.append(UShapeSpec(type="u_shape", center=c, width=w, depth=float(rng.uniform(w / 2, 60)),
                                    thickness=float(rng.uniform(1, w / 4)), height=[0.0, 40.0],
                                    yaw=float(rng.uniform(-4, 4))))
    return build_obstacles(specs)


@pytest.mark.parametrize("acceleration", [None, 2.0])
def test_integrate_kernel_is_bit_identical(monkeypatch, acceleration):
    rng = np.random.default_rng(0)
    n = 500
    limits = UavLimits(speed=(5.0, 25.0), turn_rate=(-1.0, 1.0), climb_rate=(-0.5, 0.5),
                       flight_path_angle=(-0.4, 0.4), max_acceleration=acceleration)
    command = np.column_stack([rng.uniform(5, 25, n), rng.uniform(-1, 1, n), rng.uniform(-0.5, 0.5, n)])
    command[:50, 1:] = rng.uniform(-1e-6, 1e-6, (50, 2))  # the small-angle branch of sinc
    command[50:60, 1:] = 0.0
    state = (rng.uniform(-1e3, 1e3, (n, 3)), rng.uniform(5, 25, n), rng.uniform(-np.pi, np.pi, n),
             rng.uniform(-0.4, 0.4, n))
    for wind in (np.zeros(3), np.array([3.0, -2.0, 0.5])):
        fast, ref = both(monkeypatch, lambda: integrate(*state, command, limits, wind, 0.1))
        assert_same_bits(fast, ref)


@pytest.mark.parametrize("seed", range(4))
def test_clearance_kernel_is_bit_identical(monkeypatch, seed):
    rng = np.random.default_rng(seed)
    field = random_field(rng, 25)
    points = np.column_stack([rng.uniform(-120, 120, (300, 2)), rng.uniform(-5, 70, 300)])
    for horizon in (0.0, 15.0, 400.0):
        fast, ref = both(monkeypatch, lambda: field.clearance_within(points, horizon))
        assert_same_bits(fast, ref)
        assert (fast < 0).any() or horizon == 0.0  # some points lie inside obstacles


@pytest.mark.parametrize("seed", range(4))
def test_event_detection_kernel_is_bit_identical(monkeypatch, seed):
    """``World._detect`` for 400 steps through a random field, static and with moving
    obstacles: goal entries, bound exits and swept obstacle hits."""
    rng = np.random.default_rng(seed)
    env = apf_marl.parallel_env("crossing_3uav")
    env.reset(seed=seed)
    world = env.world
    field = random_field(rng, 20)
    if seed % 2:
        field.velocity[:] = rng.uniform(-3, 3, field.velocity.shape)
        field.__post_init__()
    n = 400
    a = np.column_stack([rng.uniform(-100, 100, (n, 2)), rng.uniform(0, 50, n)])
    b = a + rng.uniform(-6, 6, (n, 3))
    world.obstacles, world.n, world.radius = field, n, 1.5
    world.bounds_min, world.bounds_max = np.array([-95.0, -95.0, 0.0]), np.array([95.0, 95.0, 52.0])
    world.goal = b + rng.uniform(-8, 8, (n, 3))
    world.position = b
    world.distance = np.full((n, n), np.inf)  # UAV–UAV hits are numpy's in both runs
    world.clearance = field.clearance_within(b, 50.0)
    start = field.center - rng.uniform(-0.3, 0.3, field.center.shape) if field.moving else None
    idx = np.arange(n)

    def detect():
        e = world._detect(idx, a, b, start)
        return e.reached, e.obstacle_hit, e.uav_hit, e.out_of_bounds

    fast, ref = both(monkeypatch, detect)
    assert_same_bits(fast, ref)
    reached, obstacle_hit, _, out = fast
    assert (obstacle_hit >= 0).sum() > 10 and reached.sum() > 10 and out.sum() > 3  # every kind of event


def test_smallest_kernel_is_bit_identical(monkeypatch):
    from apf_marl.world.link import smallest

    rng = np.random.default_rng(0)
    for cols in (1, 5, 64, 65, 200):
        values = rng.integers(0, 6, (50, cols)).astype(float)  # many ties
        values[rng.random(values.shape) < 0.2] = np.inf
        for k in (1, 3, 8, cols + 2):
            fast, ref = both(monkeypatch, lambda: smallest(values, k))
            assert_same_bits(fast, ref)


@pytest.mark.parametrize(("scenario", "controller", "steps"), [
    ("crossing_3uav", "negotiated_apf", 300),  # moving obstacles, three UAVs
    ("complex_u_clutter", "a_apf", 400),  # U-shape and boxes
    ("monte_carlo_5km", "t_apf", 300),
])
def test_trajectories_do_not_depend_on_the_kernels(monkeypatch, scenario, controller, steps):
    def fly():
        env = apf_marl.parallel_env(scenario)
        ep = run_episode(env, controllers.make(controller, env), seed=3, max_steps=steps)
        return ep.positions, ep.headings, ep.min_clearance_agent, ep.min_separation_agent

    fast, ref = both(monkeypatch, fly)
    assert_same_bits(fast, ref)


def random_slots(rng: np.random.Generator, n: int, m: int, boxes: bool):
    """Sensed-obstacle slots as the observation carries them, many with the agent inside."""
    kind = rng.integers(0, 3 if boxes else 1, (n, m))
    size = rng.uniform(2, 40, (n, m, 3))
    width = size[..., 1]
    return {
        "type": kind,
        "valid": rng.random((n, m)) < 0.8,
        "rel_center": rng.uniform(-25, 25, (n, m, 3)),
        "size": size,
        "thickness": rng.uniform(0.5, 1.0, (n, m)) * width / 4,
        "yaw": rng.uniform(-np.pi, np.pi, (n, m)),
        "velocity": np.zeros((n, m, 3)),
    }


@pytest.mark.parametrize("boxes", [False, True])
def test_slot_geometry_kernels_are_bit_identical(monkeypatch, boxes):
    from apf_marl.controllers.perception import SlotGeometry

    rng = np.random.default_rng(int(boxes))
    geometry = SlotGeometry(random_slots(rng, 40, 8, boxes))
    points = rng.uniform(-40, 40, (40, 30, 3))
    fast, ref = both(monkeypatch, geometry.closest)
    assert_same_bits(fast, ref)
    assert (fast[0] < 0).sum() > 10  # agents inside obstacles: the push-to-surface branches run
    fast, ref = both(monkeypatch, lambda: geometry.distance(points))
    assert_same_bits(fast, ref)
    fast, ref = both(monkeypatch, lambda: geometry.distance(points[:, ::3]))  # a strided view
    assert_same_bits(fast, ref)


@pytest.mark.parametrize("scenario", ["complex_u_clutter", "local_min_multi"])
def test_observations_do_not_depend_on_the_kernels(monkeypatch, scenario):
    env = apf_marl.parallel_env(scenario)
    env.reset(seed=1)
    rng = np.random.default_rng(1)
    sensed = 0
    for _ in range(150):
        world = env.world
        fast, ref = both(monkeypatch, lambda: env.layout.encode(world, env.scenario.uav.sensing_range))
        assert_same_bits(fast, ref)
        sensed += int((world.clearance <= env.scenario.uav.sensing_range).sum())
        if not env.agents:
            break
        # ahead at full speed, with some noise in the turn and climb
        env.step({a: np.r_[1.0, rng.uniform(-0.2, 0.2, 2), np.zeros(env.action_space(a).shape[0] - 3)]
                  for a in env.agents})
    assert sensed > 0


@pytest.mark.parametrize("acceleration", [None, 1.5])
def test_world_steps_do_not_depend_on_the_kernels(monkeypatch, acceleration):
    """Raw ``World.step`` under random actions (values outside [-1, 1] too), with a speed-rate limit
    or without: every state array the step writes."""
    import copy
    import dataclasses

    env = apf_marl.parallel_env("crossing_3uav")
    env.reset(seed=2)
    env.world.limits = dataclasses.replace(env.world.limits, max_acceleration=acceleration)
    worlds = [copy.deepcopy(env.world) for _ in range(2)]
    rng = np.random.default_rng(2)
    for _ in range(40):
        action = rng.uniform(-1.5, 1.5, (env.world.n, 3 + env.world.message_size))
        for world, compiled_on in zip(worlds, (True, False)):
            monkeypatch.setattr(_jit, "ENABLED", compiled_on)
            world.step(action)
        fast, ref = ([getattr(w, k) for k in ("position", "speed", "heading", "gamma", "velocity", "command",
                                                "message", "clearance", "active")] for w in worlds)
        assert_same_bits(tuple(fast), tuple(ref))
