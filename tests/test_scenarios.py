"""Scenario files: loading, overrides, round trip, the generator, and refusal of bad input."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import apf_marl
from apf_marl import scenarios
from apf_marl.scenarios import ScenarioError
from conftest import scenario


LATER_FIELDS = {"goal_velocity": [0.0, 0.0, 0.0], "goal_motion": None, "motion": None}
"""Spec fields added after the generators were frozen; a generated field leaves them at these."""


def frozen_dump(spec) -> dict:
    """``spec.model_dump()`` as it was when the generators were frozen: the later fields must be
    at their defaults and are left out."""
    data = spec.model_dump()
    for key, default in LATER_FIELDS.items():
        if key in data:
            assert data.pop(key) == default, key
    return data


def test_bundled_names():
    names = scenarios.names()
    for required in ("crossing_3uav", "u_trap", "monte_carlo_5km"):
        assert required in names


@pytest.mark.parametrize("name", scenarios.names())
def test_round_trip(name):
    s = scenarios.load(name)
    assert scenarios.validate(scenarios.dump(s)) == s


def test_load_by_path_equals_load_by_name(tmp_path):
    from importlib import resources

    text = (resources.files("apf_marl.envs") / "u_trap.yaml").read_text()
    path = tmp_path / "mine.yaml"
    path.write_text(text)
    assert scenarios.load(str(path)) == scenarios.load("u_trap")


def test_overrides_merge_nested_sections():
    s = scenarios.load("crossing_3uav", link={"delay": 0.5, "drop": 0.2}, max_steps=50)
    assert (s.link.delay, s.link.drop, s.max_steps) == (0.5, 0.2, 50)
    assert s.link.message_size == scenarios.load("crossing_3uav").link.message_size
    env = apf_marl.parallel_env(link={"delay": 0.5})
    assert env.scenario.link.delay == 0.5


def test_generated_field_is_reproducible_and_seed_dependent():
    env = apf_marl.parallel_env("monte_carlo_5km")
    env.reset(seed=5)
    a = (env.field_agents, env.field_obstacles)
    env.reset(seed=6)
    b = (env.field_agents, env.field_obstacles)
    env.reset(seed=5)
    c = (env.field_agents, env.field_obstacles)
    assert a == c and a != b
    start, goal = np.array(a[0][0].start), np.array(a[0][0].goal)
    assert np.linalg.norm(goal - start) > 5000.0
    assert sum(o.type == "u_shape" for o in a[1]) == 1
    assert 20 <= sum(o.type == "cylinder" for o in a[1]) <= 41
    clearance = env.world.clearance[0]
    assert clearance.min() >= 150.0 - 1e-9  # start is clear of every obstacle


def test_generated_field_does_not_depend_on_the_link():
    fields = []
    for drop in (0.0, 0.5):
        env = apf_marl.parallel_env("monte_carlo_5km", link={"drop": drop})
        env.reset(seed=9)
        fields.append(env.field_obstacles)
    assert fields[0] == fields[1]


# -- bad input: each case names the field ------------------------------------------------------
def _agents(*starts):
    return [{"start": list(s), "goal": [900.0, 0.0, 100.0]} for s in starts]


BAD = {
    "unknown top-level key": (scenario(dtt=0.1), "dtt: unknown key; allowed keys: name"),
    "unknown nested key": (scenario(link={"delay": 0.1, "latency": 0.2}), "link.latency: unknown key; allowed keys: delay"),
    "string for a number": (scenario(dt="0.1"), "dt: Input should be a valid number"),
    "bool for a count": (scenario(max_steps=True), "max_steps: Input should be a valid integer"),
    "NaN": (scenario(dt=math.nan), "dt: Input should be a finite number"),
    "inf in a vector": (scenario(wind={"velocity": [0.0, math.inf, 0.0]}), "wind.velocity[1]: Input should be a finite number"),
    "dt <= 0": (scenario(dt=0.0), "dt: Input should be greater than or equal to 0.001"),
    "dt too large": (scenario(dt=2.0), "dt: Input should be less than or equal to 1"),
    "max_steps <= 0": (scenario(max_steps=0), "max_steps: Input should be greater than 0"),
    "negative delay": (scenario(link={"delay": -0.1}), "link.delay: Input should be greater than or equal to 0"),
    "drop above 1": (scenario(link={"drop": 1.5}), "link.drop: Input should be less than or equal to 1"),
    "drop NaN": (scenario(link={"drop": math.nan}), "link.drop: Input should be a finite number"),
    "vmin > vmax": (scenario(uav={"speed": [30.0, 20.0]}), "uav.speed: must be [min, max] with min <= max"),
    "turn rate reversed": (scenario(uav={"turn_rate": [0.5, -0.5]}), "uav.turn_rate: must be [min, max]"),
    "radius <= 0": (scenario(uav={"radius": 0.0}), "uav.radius: Input should be greater than or equal to 0.05"),
    "bounds min >= max": (scenario(bounds={"min": [0.0, 0.0, 0.0], "max": [10.0, 0.0, 10.0]}), "bounds: min must be below max on every axis, got y"),
    "bounds not 3-D": (scenario(bounds={"min": [0.0, 0.0], "max": [10.0, 10.0, 10.0]}), "bounds.min: List should have at least 3 items"),
    "no agents": (scenario(agents=[]), "agents: List should have at least 1 item"),
    "agents missing": ({k: v for k, v in scenario().items() if k != "agents"}, "needs 'agents'"),
    "missing bounds": ({k: v for k, v in scenario().items() if k != "bounds"}, "bounds: required key is missing"),
    "start outside bounds": (scenario(agents=_agents((2000.0, 0.0, 100.0))), "agents[0].start: [2000.0, 0.0, 100.0] lies outside the bounds"),
    "goal outside bounds": (scenario(agents=[{"start": [0.0, 0.0, 100.0], "goal": [0.0, 0.0, 900.0]}]), "agents[0].goal"),
    "start inside obstacle": (
        scenario(obstacles=[{"type": "cylinder", "center": [0.0, 0.0], "radius": 20.0, "height": [0.0, 200.0]}]),
        "agents[0].start: [0.0, 0.0, 100.0] is inside or within the UAV radius (1.0 m) of obstacles[0] (cylinder #0",
    ),
    "overlapping starts": (scenario(agents=_agents((0.0, 0.0, 100.0), (0.5, 0.0, 100.0))), "agents[1].start: overlaps agents[0].start"),
    "duplicate names": (
        scenario(agents=[{"start": [0.0, 0.0, 100.0], "goal": [900.0, 0.0, 100.0], "name": "a"},
                         {"start": [0.0, 50.0, 100.0], "goal": [900.0, 50.0, 100.0], "name": "a"}]),
        "duplicate agent names ['a']",
    ),
    "unknown obstacle type": (scenario(obstacles=[{"type": "sphere", "center": [0.0, 0.0]}]), "obstacles[0]: unknown obstacle type; allowed: 'cylinder', 'box', 'u_shape'"),
    "cylinder height reversed": (
        scenario(obstacles=[{"type": "cylinder", "center": [300.0, 300.0], "radius": 20.0, "height": [200.0, 0.0]}]),
        "obstacles[0].height: must be [min, max]",
    ),
    "u_shape too thick": (
        scenario(obstacles=[{"type": "u_shape", "center": [300.0, 300.0], "width": 40.0, "depth": 30.0, "thickness": 25.0, "height": [0.0, 100.0]}]),
        "obstacles[0]: thickness (25.0) must be below width / 2 (20.0)",
    ),
    "box size not positive": (
        scenario(obstacles=[{"type": "box", "center": [300.0, 300.0, 50.0], "size": [10.0, -1.0, 10.0]}]),
        "obstacles[0].size[1]: Input should be greater than 0",
    ),
    "message size negative": (scenario(link={"message_size": -1}), "link.message_size: Input should be greater than or equal to 0"),
    "flight path angle past vertical": (scenario(uav={"flight_path_angle": [-2.0, 2.0]}), "uav: flight_path_angle must lie inside (-pi/2, pi/2)"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_scenario_is_refused_naming_the_field(case):
    data, expected = BAD[case]
    with pytest.raises(ScenarioError) as err:
        scenarios.validate(data)
    assert expected in str(err.value), str(err.value)


@pytest.mark.parametrize("bad, expected", [
    ({"link": {"drop": -0.5}}, "link.drop"),
    ({"max_steps": "many"}, "max_steps"),
    ({"uav": {"sensing_radius": 10.0}}, "uav.sensing_radius: unknown key"),
])
def test_bad_override_is_refused(bad, expected):
    with pytest.raises(ScenarioError, match=expected.replace(".", r"\.")):
        apf_marl.parallel_env("crossing_3uav", **bad)


def test_unknown_scenario_name_lists_the_known_ones():
    with pytest.raises(ScenarioError, match="unknown scenario 'crosing_3uav'.*crossing_3uav"):
        scenarios.load("crosing_3uav")


@pytest.mark.parametrize("text, expected", [
    ("", "the file is empty"),
    ("- just\n- a list\n", "top level must be a mapping"),
    ("name: [unclosed\n", "not valid YAML"),
    ("name: x\ndt: .nan\nbounds: {min: [0,0,0], max: [1,1,1]}\nagents: []\n", "dt: Input should be a finite number"),
])
def test_bad_files_are_refused(tmp_path, text, expected):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ScenarioError, match=expected):
        scenarios.load(str(path))


def test_errors_are_value_errors():
    assert issubclass(ScenarioError, ValueError)


FROZEN = {0: (27, "216d6daca430723b"), 1: (36, "0e03f9fbcb50dd6d"), 2: (25, "292623db365ea864")}


@pytest.mark.parametrize("seed", sorted(FROZEN))
def test_monte_carlo_generator_is_frozen(seed):
    """A changed generator must get a new type name; this fingerprint catches silent changes."""
    import hashlib
    import json

    env = apf_marl.parallel_env("monte_carlo_5km")
    env.reset(seed=seed)
    blob = json.dumps([frozen_dump(env.field_agents[0]), [frozen_dump(o) for o in env.field_obstacles]], sort_keys=True)
    assert (len(env.field_obstacles), hashlib.sha256(blob.encode()).hexdigest()[:16]) == FROZEN[seed]


FROZEN_V2 = {0: (14, "bb9c65307a15d0ad"), 1: (45, "d3e6dcce3bfec129"), 2: (13, "3279982e37f1a4ff")}
"""Seed 2's facing U takes its yaw from the C library's atan2.  Its first fingerprint, taken with
numpy's arctan2 on another machine, did not reproduce on an AVX2 one; numpy's arctan2 has a
CPU-dependent last bit (``apf_marl._libm``), the likely cause (not confirmed on the first machine)."""
FROZEN_SWARM = {0: (27, "8cd1edbdac949a2b"), 1: (34, "7a0f5cfd6604fa40"), 2: (25, "f0bc1dd780f1e605")}


@pytest.mark.parametrize("name, frozen", [("monte_carlo_5km_v2", FROZEN_V2), ("monte_carlo_5km_swarm", FROZEN_SWARM)])
def test_newer_generators_are_frozen_too(name, frozen):
    import hashlib
    import json

    env = apf_marl.parallel_env(name)
    for seed, expected in frozen.items():
        env.reset(seed=seed)
        blob = json.dumps([[frozen_dump(a) for a in env.field_agents], [frozen_dump(o) for o in env.field_obstacles],
                           env.field_category], sort_keys=True)
        assert (len(env.field_obstacles), hashlib.sha256(blob.encode()).hexdigest()[:16]) == expected


FROZEN_SEED001 = {0: (3, "284003962e00febf"), 1: (3, "120f1c274720362a"), 2: (3, "0dec883b6c8a3827")}


def test_the_seed001_generator_is_frozen_and_every_uav_chases_one_target():
    import hashlib
    import json

    env = apf_marl.parallel_env("seed001_moving_target")
    for seed, expected in FROZEN_SEED001.items():
        env.reset(seed=seed)
        blob = json.dumps([[a.model_dump() for a in env.field_agents], [o.model_dump() for o in env.field_obstacles],
                           env.field_category], sort_keys=True)
        assert (len(env.field_obstacles), hashlib.sha256(blob.encode()).hexdigest()[:16]) == expected
        assert len({json.dumps(a.goal_motion.model_dump()) for a in env.field_agents}) == 1  # one shared target
        assert all(o.motion.type == "random_walk" and o.motion.speed == 1.0 for o in env.field_obstacles)
    more = apf_marl.parallel_env("seed001_moving_target", generator={"type": "seed001_moving_target_v1",
                                                                     "n_obstacles": [10, 10]})
    more.reset(seed=0)
    assert len(more.field_obstacles) == 10


FROZEN_SEED004 = {"seed004_v_formation": {0: (1, "5e57505435ee8f18"), 1: (1, "dffbf57137d97471")},
                  "seed004_moving_obstacles": {0: (3, "e11566725bd9de6a"), 1: (3, "eb463f2ade438e6a")}}


@pytest.mark.parametrize("name", sorted(FROZEN_SEED004))
def test_the_seed004_generator_is_frozen_and_its_goals_are_the_v_at_the_destination(name):
    import hashlib
    import json

    env = apf_marl.parallel_env(name)
    for seed, expected in FROZEN_SEED004[name].items():
        env.reset(seed=seed)
        blob = json.dumps([[a.model_dump() for a in env.field_agents], [o.model_dump() for o in env.field_obstacles],
                           env.field_category], sort_keys=True)
        assert (len(env.field_obstacles), hashlib.sha256(blob.encode()).hexdigest()[:16]) == expected
        goals = np.array([a.goal for a in env.field_agents])
        slots = np.array(env.scenario.formation.offsets(3))
        assert np.allclose(goals - goals[0], slots)  # the followers' goals: their slots, heading east
        starts = np.array([a.start for a in env.field_agents])
        assert np.abs(starts[:, :2]).max() <= 150.0  # in the 300 m square


def test_v2_categories_describe_the_field():
    from apf_marl.evaluation import episode_seed

    env = apf_marl.parallel_env("monte_carlo_5km_v2")
    seen = set()
    for k in range(40):
        env.reset(seed=episode_seed(0, k))
        goal_axis, u_axis, density = (part.split("=")[1] for part in env.field_category.split(","))
        seen.add((goal_axis, u_axis, density))
        obstacles = scenarios.build_obstacles(env.field_obstacles)
        start, goal = np.array(env.field_agents[0].start), np.array(env.field_agents[0].goal)
        clearance, _ = obstacles.signed_distance(goal[None])
        if goal_axis == "near":
            assert 20.0 <= clearance.min() <= 60.0 + 1e-9
        else:
            assert clearance.min() >= 150.0
        kinds = [o.type for o in env.field_obstacles]
        assert kinds.count("u_shape") == (0 if u_axis == "absent" else 1)
        if u_axis == "facing":  # the straight line from the start runs into the mouth
            line = start + np.linspace(0, 1, 400)[:, None] * (goal - start)
            assert obstacles.in_u_cavity(line).any()
        n_cyl = kinds.count("cylinder") - (goal_axis == "near")
        assert (10 <= n_cyl <= 20) if density == "sparse" else (n_cyl <= 60)
    assert len(seen) >= 10  # nearly all 12 categories appear in 40 fields


@pytest.mark.parametrize("n", [1, 4, 16])
def test_swarm_generator_places_n_uavs_whose_paths_cross(n):
    env = apf_marl.parallel_env("monte_carlo_5km_swarm", generator={"n_uavs": n})
    obs, _ = env.reset(seed=5)
    assert env.possible_agents == [f"uav_{i}" for i in range(n)] and len(obs) == n
    starts = np.array([a.start for a in env.field_agents])
    goals = np.array([a.goal for a in env.field_agents])
    ends = np.concatenate([starts, goals])
    d = np.linalg.norm(ends[:, None] - ends[None], axis=-1) + np.eye(2 * n) * 1e9
    assert d.min() >= 100.0
    mid = 0.5 * (starts + goals)[:, :2]
    assert np.linalg.norm(mid - mid.mean(axis=0), axis=1).max() <= 2 * 200.0 * np.sqrt(2)
    clearance, _ = scenarios.build_obstacles(env.field_obstacles).signed_distance(ends)
    assert clearance.min() >= 150.0


def test_swarm_generator_refuses_more_uavs_than_fit():
    env = apf_marl.parallel_env("monte_carlo_5km_swarm", generator={"n_uavs": 200})
    with pytest.raises(ScenarioError, match="n_uavs=200"):
        env.reset(seed=0)


@pytest.mark.parametrize("override, message", [
    ({"generator": {"n_uav": 3}}, "generator.n_uav: unknown key; allowed keys: "),
    ({"generator": {"n_uavs": 0}}, "generator.n_uavs: Input should be greater than or equal to 1"),
    ({"generator": {"type": "nope"}}, "unknown generator type; allowed: 'monte_carlo_5km_v1'"),
])
def test_generator_errors_name_the_key(override, message):
    with pytest.raises(ScenarioError, match=message.replace("(", r"\(")):
        scenarios.load("monte_carlo_5km_swarm", **override)


def test_the_first_50_development_fields_of_v1_are_unchanged():
    """v1 is frozen byte for byte: the first 50 development fields, as every earlier release drew them."""
    import hashlib
    import json

    from apf_marl.evaluation import episode_seed

    digest = hashlib.sha256()
    env = apf_marl.parallel_env("monte_carlo_5km")
    for k in range(50):
        env.reset(seed=episode_seed(0, k))
        digest.update(json.dumps([frozen_dump(a) for a in env.field_agents] + [frozen_dump(o) for o in env.field_obstacles]).encode())
    assert digest.hexdigest()[:24] == "37d4b462e143144b9db91dd7"


def test_every_generator_module_is_in_the_scenario_union():
    """A generator is one module of scenarios/generators/: each module's specs validate as the
    scenario's ``generator`` with their own ``type``, and the type names are unique."""
    import importlib
    import pkgutil

    from apf_marl.scenarios import generators

    modules = [m.name for m in pkgutil.iter_modules(generators.__path__) if not m.name.startswith("_")]
    listed = [c for m in modules for c in importlib.import_module(f"{generators.__name__}.{m}").GENERATORS]
    assert set(listed) == set(generators.GENERATOR_SPECS) and len(listed) == len(generators.GENERATOR_SPECS)
    names = [generators.type_name(c) for c in listed]
    assert len(set(names)) == len(names) and set(names) == set(generators.GENERATORS)
    base = {k: v for k, v in apf_marl.scenarios.dump(apf_marl.scenarios.load("monte_carlo_5km")).items()
            if k != "generator"}
    for name, cls in zip(names, listed):
        s = apf_marl.scenarios.validate({**base, "generator": {"type": name}})
        assert type(s.generator) is cls


LIMITS = {
    "an obstacle's velocity of 1e30": (
        {"obstacles": [{"type": "cylinder", "center": [0.0, 300.0], "radius": 10.0, "height": [0.0, 50.0],
                        "velocity": [1e30, 0.0, 0.0]}]},
        "obstacles[0].velocity[0]: Input should be less than or equal to 343"),
    "an obstacle centred at 1e30": (
        {"obstacles": [{"type": "cylinder", "center": [1e30, 300.0], "radius": 10.0, "height": [0.0, 50.0]}]},
        "obstacles[0].center[0]: Input should be less than or equal to 1000000"),
    "a box 1e30 m long": (
        {"obstacles": [{"type": "box", "center": [0.0, 300.0, 50.0], "size": [1e30, 1.0, 1.0]}]},
        "obstacles[0].size[0]: Input should be less than or equal to 1000000"),
    "bounds of 1e300": ({"bounds": {"min": [-1e300, -10.0, 0.0], "max": [10.0, 10.0, 10.0]}},
                        "bounds.min[0]: Input should be greater than or equal to -1000000"),
    "an obstacle outside the bounds": (
        {"obstacles": [{"type": "cylinder", "center": [9e5, 300.0], "radius": 10.0, "height": [0.0, 50.0]}]},
        "obstacles[0] (cylinder): lies outside the bounds"),
    "wind faster than sound": ({"wind": {"velocity": [300.0, 300.0, 0.0]}},
                               "wind.velocity: speed 424.264 m/s exceeds the limit of 343.0 m/s"),
    "a supersonic UAV": ({"uav": {"speed": [0.0, 400.0]}}, "uav: speed: v_max must be <= 343.0 m/s"),
    "a turn rate of 100 rad/s": ({"uav": {"turn_rate": [-100.0, 100.0]}}, "turn_rate must lie in [-10.0, 10.0] rad/s"),
    "a million observation slots": ({"observation": {"obstacles": 1_000_000}},
                                    "observation.obstacles: Input should be less than or equal to 256"),
    "a link ring of 7.6e8 values": ({"dt": 0.001, "max_steps": 10_000_000, "link": {"max_age": 3600.0, "message_size": 64}},
                                    "link.max_age: the link would keep 3600002 steps x 3 UAVs x 70 values"),
    "a step of 1e-300 s": ({"dt": 1e-300}, "dt: Input should be greater than or equal to 0.001"),
    "a generator drawing 1e9 cylinders": ({"generator": {"type": "monte_carlo_5km_v1", "n_cylinders": [0, 10**9]}},
                                          "generator.n_cylinders[1]: Input should be less than or equal to 10000"),
}


@pytest.mark.parametrize("case", list(LIMITS))
def test_values_beyond_the_physical_limits_are_refused_by_name(case):
    """docs/scenarios.md "Limits": a value outside a documented range is refused with the field's
    name and the allowed range (the cases that once allocated 132 GiB or ran with overflow)."""
    patch, match = LIMITS[case]
    base = scenarios.dump(scenarios.load("monte_carlo_5km" if "generator" in patch else "crossing_3uav"))
    if "generator" in patch:
        patch = {"generator": {**base["generator"], **patch["generator"]}}
    with pytest.raises(ScenarioError, match=re.escape(match)):
        scenarios.validate({**base, **patch})


FROZEN_SWARM_FIELD = {0: (300, "f0ba4f7ce6027da7"), 1: (300, "02929db84617f236")}


def test_the_large_swarm_generator_is_frozen_and_keeps_its_clearances():
    import hashlib
    import json
    from pathlib import Path

    path = Path(__file__).parent.parent / "envs" / "swarm_1000.yaml"
    env = apf_marl.parallel_env(str(path))
    for seed, expected in FROZEN_SWARM_FIELD.items():
        env.reset(seed=seed)
        blob = json.dumps([[frozen_dump(a) for a in env.field_agents], [frozen_dump(o) for o in env.field_obstacles],
                           env.field_category], sort_keys=True)
        assert (len(env.field_obstacles), hashlib.sha256(blob.encode()).hexdigest()[:16]) == expected
    g = env.scenario.generator
    starts = np.array([a.start for a in env.field_agents])
    goals = np.array([a.goal for a in env.field_agents])
    assert len(starts) == 1000
    assert np.linalg.norm(goals[:, :2] - starts[:, :2], axis=1).min() >= g.min_leg
    assert env.world.clearance.min() >= g.clearance
    moving = sum(any(o.velocity) for o in env.field_obstacles)
    assert 70 <= moving <= 130  # a third of 300
    with pytest.raises(ScenarioError, match="could not place UAV"):
        apf_marl.parallel_env(str(path), generator={"type": "swarm_field_v1", "n_uavs": 5, "min_leg": 20_000.0}).reset(
            seed=0)
