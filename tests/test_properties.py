"""Property-based tests (hypothesis) over the scenario schema and the env.

Random valid scenarios — every obstacle kind, moving obstacles, wind, link settings, up to 20
UAVs in the fuzz profile — keep the env's invariants: observations finite and inside their
space, rewards finite, each agent ends once, the same seed gives the same trajectory, and no UAV
passes through a thin wall at any speed up to the speed of sound and any dt up to 1 s.  Random
mutations of a valid spec are either refused with a ScenarioError that names the mutated field,
or keep the invariants.  ``make test`` runs the ``ci`` profile (derandomized, a few hundred
examples); ``make fuzz`` the ``fuzz`` profile (HYPOTHESIS_PROFILE=fuzz, 2,000 specs, fixed seed).
"""

from __future__ import annotations

import copy
import math
import os

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, assume, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import apf_marl  # noqa: E402
from apf_marl import scenarios  # noqa: E402

settings.register_profile("ci", max_examples=60, derandomize=True, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
settings.register_profile("fuzz", max_examples=2000, derandomize=True, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))
FUZZ = os.environ.get("HYPOTHESIS_PROFILE") == "fuzz"
MAX_AGENTS = 20 if FUZZ else 6
STEPS = 80


def _coord(lo: float, hi: float):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


@st.composite
def scenario_specs(draw) -> dict:
    sx, sy = draw(_coord(200.0, 5000.0)), draw(_coord(200.0, 5000.0))
    sz = draw(_coord(50.0, 600.0))
    lo, hi = [-sx / 2, -sy / 2, 0.0], [sx / 2, sy / 2, sz]

    def point():
        return [draw(_coord(lo[0], hi[0])), draw(_coord(lo[1], hi[1])), draw(_coord(lo[2], hi[2]))]

    n = draw(st.integers(1, MAX_AGENTS))
    agents = [{"start": point(), "goal": point()} for _ in range(n)]
    obstacles = []
    for _ in range(draw(st.integers(0, 6))):
        kind = draw(st.sampled_from(["cylinder", "box", "u_shape"]))
        velocity = draw(st.sampled_from([[0.0, 0.0, 0.0], [draw(_coord(-30, 30)), draw(_coord(-30, 30)), 0.0]]))
        c = point()
        top = draw(_coord(5.0, sz))
        if kind == "cylinder":
            obstacles.append({"type": kind, "center": c[:2], "radius": draw(_coord(1.0, 200.0)), "height": [0.0, top],
                              "velocity": velocity})
        elif kind == "box":
            obstacles.append({"type": kind, "center": c, "size": [draw(_coord(1.0, 300.0)) for _ in range(3)],
                              "yaw": draw(_coord(-3.0, 3.0)), "velocity": velocity})
        else:
            width = draw(_coord(20.0, 400.0))
            obstacles.append({"type": kind, "center": c[:2], "width": width, "depth": draw(_coord(20.0, 400.0)),
                              "thickness": draw(_coord(1.0, 9.9)), "height": [0.0, top],
                              "yaw": draw(_coord(-3.0, 3.0)), "velocity": velocity})
    return {
        "name": "property",
        "dt": draw(st.sampled_from([0.05, 0.1, 0.5, 1.0])),
        "max_steps": STEPS,
        "bounds": {"min": lo, "max": hi},
        "uav": {"speed": [0.0, draw(_coord(1.0, 60.0))], "radius": draw(_coord(0.05, 3.0)),
                "sensing_range": draw(_coord(10.0, 2000.0))},
        "agents": agents,
        "obstacles": obstacles,
        "link": {"delay": draw(_coord(0.0, 2.0)), "drop": draw(_coord(0.0, 1.0)),
                 "range": draw(st.sampled_from([None, 50.0, 500.0])), "max_age": 5.0},
        "wind": {"velocity": [draw(_coord(-15, 15)), draw(_coord(-15, 15)), draw(_coord(-2, 2))]},
    }


def _valid(spec: dict):
    try:
        return scenarios.validate(spec)
    except scenarios.ScenarioError:
        return None


def _fly(scenario, seed: int) -> list[bytes]:
    """Fly random actions (from ``seed``); check the invariants on the way; return the trajectory bytes."""
    env = apf_marl.parallel_env(scenario)
    rng = np.random.default_rng(seed)
    obs, infos = env.reset(seed=seed)
    space = env.observation_space(env.possible_agents[0])
    ended: set[str] = set()
    trace = []
    for _ in range(STEPS + 1):
        for a, o in obs.items():
            assert np.isfinite(o).all() and space.contains(o), f"{a}: observation outside its space"
        assert env.state_space.contains(env.state())
        if not env.agents:
            break
        obs, rew, term, trunc, infos = env.step(
            {a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents})
        assert all(math.isfinite(r) for r in rew.values())
        assert not (set(obs) & ended), "an ended agent came back"
        ended |= {a for a in obs if term[a] or trunc[a]}
        trace.append(env.world.position.tobytes())
    if scenario.max_steps <= STEPS:
        assert not env.agents and ended == set(env.possible_agents)  # each agent ended, once
    return trace


@given(scenario_specs(), st.integers(0, 2**31 - 1))
def test_random_valid_scenarios_keep_the_invariants(spec, seed):
    scenario = _valid(spec)
    assume(scenario is not None)  # a start inside an obstacle, overlapping starts: refused by name
    assert _fly(scenario, seed) == _fly(scenario, seed)  # same seed, same trajectory


def _leaves(node, path=""):
    """Every numeric leaf of a spec: (dotted path as errors spell it, container, key)."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaves(v, f"{path}.{k}" if path else k) if isinstance(v, (dict, list)) else (
                [(f"{path}.{k}" if path else k, node, k)] if isinstance(v, (int, float)) and not isinstance(v, bool)
                else [])
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaves(v, f"{path}[{i}]") if isinstance(v, (dict, list)) else (
                [(f"{path}[{i}]", node, i)] if isinstance(v, (int, float)) and not isinstance(v, bool) else [])


EXTREMES = [0.0, -1.0, 1e-300, 1e30, -1e30, 1e300, 3.5e5, -7.0, 2**62]


@given(scenario_specs(), st.data())
@settings(max_examples=120 if not FUZZ else 2000)
def test_mutated_specs_are_refused_by_field_or_keep_the_invariants(spec, data):
    assume(_valid(spec) is not None)
    leaves = list(_leaves(spec))
    path, container, key = data.draw(st.sampled_from(leaves))
    mutated = copy.deepcopy(spec)
    target = dict(_leaves_index(mutated))[path]
    value = data.draw(st.sampled_from(EXTREMES))
    target[0][target[1]] = int(value) if isinstance(container[key], int) and abs(value) < 2**63 else value
    try:
        scenario = scenarios.validate(mutated)
    except scenarios.ScenarioError as e:
        stem = path.split("[")[0].split(".")[0]
        assert stem in str(e) or "agents[" in str(e) or "obstacles[" in str(e), f"{path}: {e}"
        return
    _fly(scenario, 0)


def _leaves_index(spec):
    return [(p, (c, k)) for p, c, k in _leaves(spec)]


@given(speed=st.floats(1.0, 343.0), dt=st.floats(0.001, 1.0), thickness=st.floats(0.01, 5.0),
       radius=st.floats(0.05, 3.0), offset=st.floats(0.0, 1.0))
@settings(max_examples=30 if not FUZZ else 2000)
def test_no_tunnelling_through_a_thin_wall_at_any_speed_and_step(speed, dt, thickness, radius, offset):
    """A UAV flying straight at v_max (up to the speed of sound) at a wall 1 cm to 5 m thick,
    with any dt up to 1 s and any phase of the wall between two steps, hits it."""
    reach = max(3.0 * speed * dt, 50.0)
    start_x = -reach - offset * speed * dt
    spec = {
        "name": "wall", "dt": dt, "max_steps": int(math.ceil(2 * reach / (speed * dt))) + 10,
        "bounds": {"min": [start_x - 10.0, -200.0, 0.0], "max": [reach + 10.0, 200.0, 200.0]},
        "uav": {"speed": [0.0, speed], "radius": radius, "safe_distance": max(radius, 10.0), "goal_radius": 1.0},
        "agents": [{"start": [start_x, 0.0, 100.0], "goal": [reach, 0.0, 100.0], "heading": 0.0}],
        "obstacles": [{"type": "box", "center": [0.0, 0.0, 100.0], "size": [thickness, 100.0, 100.0]}],
        "link": {"delay": 0.0, "max_age": 1.0},
    }
    env = apf_marl.parallel_env(spec)
    env.reset(seed=0)
    action = np.zeros(env.action_space("uav_0").shape, dtype=np.float32)
    action[0] = 1.0  # v_max, straight and level
    infos = {}
    while env.agents:
        _, _, _, _, infos = env.step({"uav_0": action})
    assert infos["uav_0"]["event"] == "obstacle"
