"""The compiled kernels (numba, the ``fast`` extra) against the numpy code they mirror.

Bit-identical, not merely close: results must not depend on whether numba is installed.  Every
comparison is of raw bytes.
"""

from __future__ import annotations

import numpy as np
import pytest

import apf_marl
from apf_marl import _jit, _libm, controllers
from apf_marl._fast import clip, stack_last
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


@pytest.mark.parametrize("acceleration, lateral, bank_rate", [(None, None, None), (2.0, None, None),
                                                              (2.0, 6.87, None), (2.0, 6.87, 0.3)])
def test_integrate_kernel_is_bit_identical(monkeypatch, acceleration, lateral, bank_rate):
    """With and without a speed limit, and with a fixed wing's coordinated-turn and roll-rate limits."""
    rng = np.random.default_rng(0)
    n = 500
    limits = UavLimits(speed=(5.0, 25.0), turn_rate=(-1.0, 1.0), climb_rate=(-0.5, 0.5),
                       flight_path_angle=(-0.4, 0.4), max_acceleration=acceleration,
                       max_lateral_acceleration=lateral, max_bank_rate=bank_rate)
    command = np.column_stack([rng.uniform(5, 25, n), rng.uniform(-1, 1, n), rng.uniform(-0.5, 0.5, n)])
    command[:50, 1:] = rng.uniform(-1e-6, 1e-6, (50, 2))  # the small-angle branch of sinc
    command[50:60, 1:] = 0.0
    state = (rng.uniform(-1e3, 1e3, (n, 3)), rng.uniform(5, 25, n), rng.uniform(-np.pi, np.pi, n),
             rng.uniform(-0.4, 0.4, n))
    bank = rng.uniform(-0.6, 0.6, n)
    for wind in (np.zeros(3), np.array([3.0, -2.0, 0.5])):
        fast, ref = both(monkeypatch, lambda: integrate(*state, command, limits, wind, 0.1, bank))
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
    obstacles and goals: goal entries, bound exits and swept obstacle hits."""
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
    world.goal_shift = rng.uniform(-2, 2, (n, 3)) if seed % 2 else np.zeros((n, 3))  # moving goals too
    world.position = b
    world.clearance = field.clearance_within(b, 50.0)
    start = field.center - rng.uniform(-0.3, 0.3, field.center.shape) if field.moving else None
    idx = np.arange(n)

    def detect():
        e = world._detect(idx, a, b, start, world.pairwise_distance())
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
    geometry.velocity = rng.uniform(-5, 5, geometry.velocity.shape)  # moving obstacles, a predicted path
    times = np.linspace(0.0, 20.0, points.shape[1])
    fast, ref = both(monkeypatch, lambda: geometry.distance(points, times))
    assert_same_bits(fast, ref)
    assert not np.array_equal(fast, geometry.distance(points))  # the motion matters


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
    or without: every state array the step writes, the moving obstacles' too (fast enough here to
    reflect at the bounds)."""
    import copy
    import dataclasses

    moving = [  # fast enough to reflect at the bounds within the 40 steps
        {"type": "cylinder", "center": [40.0, 40.0], "radius": 10.0, "height": [0.0, 100.0], "velocity": [150.0, -90.0, 0.0]},
        {"type": "box", "center": [-80.0, 60.0, 40.0], "size": [20.0, 10.0, 30.0], "yaw": 0.4, "velocity": [-120.0, 60.0, 20.0]},
        {"type": "u_shape", "center": [0.0, -150.0], "width": 40.0, "depth": 30.0, "thickness": 4.0,
         "height": [0.0, 60.0], "yaw": 1.0, "velocity": [0.0, -100.0, 0.0]},
    ]
    env = apf_marl.parallel_env({**FOUR_WAY, "obstacles": moving}, link={"delay": 0.2, "drop": 0.3})
    env.reset(seed=2)
    env.world.limits = dataclasses.replace(env.world.limits, max_acceleration=acceleration)
    worlds = [copy.deepcopy(env.world) for _ in range(2)]
    rng = np.random.default_rng(2)
    flips = 0
    for _ in range(40):
        action = rng.uniform(-1.5, 1.5, (env.world.n, 3 + env.world.message_size))
        before = worlds[0].obstacles.velocity.copy()
        events = []
        for world, compiled_on in zip(worlds, (True, False)):
            monkeypatch.setattr(_jit, "ENABLED", compiled_on)
            ev = world.step(action)
            events.append((ev.reached, ev.obstacle_hit, ev.uav_hit, ev.out_of_bounds, ev.failed, ev.ended))
        assert_same_bits(*events)
        fast, ref = ([getattr(w, k) for k in ("position", "speed", "heading", "gamma", "velocity", "command",
                                                "message", "clearance", "separation", "active")]
                     + [getattr(w.obstacles, k) for k in ("center", "velocity", "descriptor")]
                     + [w.link._ring, w.link.last_step, np.array([w.link.sent, w.link.lost])] for w in worlds)
        assert_same_bits(tuple(fast), tuple(ref))
        flips += int((np.sign(before) != np.sign(worlds[0].obstacles.velocity)).sum())
    assert flips > 0


def spread(rng: np.random.Generator, shape, low: float = -3.0, high: float = 3.0) -> np.ndarray:
    """Normal draws over many orders of magnitude, a tenth of them exactly zero."""
    x = rng.standard_normal(shape) * 10.0 ** rng.uniform(low, high, shape)
    return np.where(rng.random(shape) < 0.1, 0.0, x)


_TINY = 1e-12


def _unit(v):
    n = np.sqrt((v * v).sum(axis=-1))
    return v / np.maximum(n, _TINY)[..., None], n


def _goal_weighted_repulsion(away, distance, to_goal, goal_distance, eta, influence, n, scale):
    """Ge & Cui's F1, F2 in numpy (the oracle of forces.goal_weighted_repulsion)."""
    rho_g = goal_distance / scale
    rho = np.maximum(distance, 1e-3) / scale
    base = np.where(distance <= influence, 1.0 / rho - 1.0 / (influence / scale), 0.0)
    f1 = eta * base * _libm.power(rho_g, n) / rho**2
    f2 = 0.5 * n * eta * base**2 * _libm.power(rho_g, n - 1.0)
    return f1[..., None] * away, f2[..., None] * to_goal


def _uav_conflicts(r, own_velocity, nb_velocity, valid, safe_distance, tau):
    v_rel = own_velocity[:, None, :] - nb_velocity
    dist = np.sqrt((r * r).sum(axis=-1))
    vv = (v_rel * v_rel).sum(axis=-1)
    rv = (r * v_rel).sum(axis=-1)
    t_c = np.maximum(np.where(vv > _TINY, rv / np.maximum(vv, _TINY), 0.0), 0.0)
    d_cpa = np.sqrt(np.maximum((r * r).sum(axis=-1) - np.where(vv > _TINY, rv**2 / np.maximum(vv, _TINY), 0.0), 0.0))
    reach = 2.0 * safe_distance
    near = dist <= reach
    conflict = valid & (near | ((rv > 0.0) & (d_cpa < reach) & (t_c < tau)))
    return conflict, np.where(near, 0.0, t_c), d_cpa


def _regulating_force(f_rep1, f_att, epsilon, side):
    u_rep, n_rep = _unit(f_rep1)
    u_att, n_att = _unit(f_att)
    opposed = (n_rep > _TINY) & (n_att > _TINY) & ((u_rep * u_att).sum(axis=-1) <= np.cos(np.pi - epsilon))
    perp, n_perp = _unit(stack_last(-u_rep[..., 1], u_rep[..., 0], np.zeros_like(u_rep[..., 0])))
    perp = np.where((n_perp > _TINY)[..., None], perp, np.array([0.0, 1.0, 0.0]))
    return np.where(opposed[..., None], (n_rep * side)[..., None] * perp, 0.0)


def _force_to_action(force, heading, gamma, low, high, gamma_bounds, response, force_saturation, turn_side):
    u, mag = _unit(force)
    horiz = np.sqrt(u[..., 0] ** 2 + u[..., 1] ** 2)
    phi_d = np.where(horiz > _TINY, _libm.arctan2(u[..., 1], u[..., 0]), heading)
    err = np.mod(phi_d - heading + np.pi, 2 * np.pi) - np.pi
    if turn_side is not None:  # a turn on the spot keeps its side
        behind = np.abs(err) > 0.5 * np.pi
        against = behind & (turn_side != 0) & (np.sign(err) != turn_side)
        err = np.where(against, err + turn_side * 2.0 * np.pi, err)
        turn_side[...] = np.where(behind, np.sign(err), 0.0)
    gamma_d = clip(_libm.arctan2(u[..., 2], np.maximum(horiz, _TINY)), *gamma_bounds)
    gamma_d = np.where(mag > _TINY, gamma_d, 0.0)
    omega = clip(err / response, low[1], high[1])
    mu = clip((gamma_d - gamma) / response, low[2], high[2])
    v = clip(high[0] * np.minimum(1.0, mag / force_saturation) * np.maximum(np.cos(err), 0.0), low[0], high[0])
    zeta = stack_last(v, omega, mu)
    span = np.where(high > low, high - low, 1.0)
    return clip(2.0 * (zeta - low) / span - 1.0, -1.0, 1.0)


def test_shared_force_kernels_match_their_formulas():
    """The building blocks of ``controllers.forces`` (kernels only) against their formulas written
    in numpy here, bit for bit, on random inputs: zero vectors, vertical and opposed forces, slots
    out of range (inf), scalar and per-slot gains, fractional exponents."""
    from apf_marl.controllers import forces

    rng = np.random.default_rng(0)
    n, k = 60, 9
    v = spread(rng, (n, k, 3))
    assert_same_bits(forces.unit(v), _unit(v))
    assert_same_bits(forces.unit(v[:, 0]), _unit(v[:, 0]))

    away, _ = forces.unit(spread(rng, (n, k, 3)))
    distance = np.where(rng.random((n, k)) < 0.2, np.inf, rng.uniform(-5, 400, (n, k)))
    to_goal, goal_distance = forces.unit(spread(rng, (n, 1, 3)))
    eta = rng.uniform(0, 100, (n, k))
    for gain in (eta, 40.0):
        for exponent in (1.0, 1.5, 2.0, 3.0):
            args = (away, distance, to_goal, goal_distance * 300.0, gain, 250.0, exponent, 100.0)
            assert_same_bits(forces.goal_weighted_repulsion(*args), _goal_weighted_repulsion(*args))

    t_c = np.where(rng.random((n, k)) < 0.2, np.inf, rng.uniform(-2, 15, (n, k)))
    conflict = rng.random((n, k)) < 0.5
    assert_same_bits(forces.conflict_coefficient(t_c, 10.0, conflict),
                     np.where(conflict, np.cos(0.5 * np.pi * clip(t_c / 10.0, 0.0, 1.0)), 0.0))

    rel, own_v, nb_v = spread(rng, (n, k, 3), -1, 3), spread(rng, (n, 3), -1, 1.5), spread(rng, (n, k, 3), -1, 1.5)
    rel[:5] = 0.0  # two UAVs at distance 0
    nb_v[5:10] = own_v[5:10, None, :]  # no relative motion
    valid = rng.random((n, k)) < 0.8
    fast = forces.uav_conflicts(rel, own_v, nb_v, valid, 30.0, 10.0)
    assert_same_bits(fast, _uav_conflicts(rel, own_v, nb_v, valid, 30.0, 10.0))
    assert fast[0].any() and not fast[0].all()

    clear = np.where(rng.random((n, 21, k)) < 0.1, np.inf, rng.uniform(-5, 200, (n, 21, k)))
    times = np.linspace(0, 10, 21)
    hit = clear <= 30.0
    assert_same_bits(forces.obstacle_conflicts(clear, times, 30.0),
                     (hit.any(axis=1), np.where(hit.any(axis=1), times[np.argmax(hit, axis=1)], np.inf)))

    f_rep = spread(rng, (n, 3))
    f_rep[:10, :2] = 0.0  # vertical repulsion: no horizontal perpendicular
    f_att = -f_rep * rng.uniform(0.1, 10, (n, 1)) + spread(rng, (n, 3), -4, -1)  # nearly opposed
    f_att[40:] = spread(rng, (20, 3))
    side = rng.choice([-1.0, 1.0], n)
    fast = forces.regulating_force(f_rep, f_att, 0.2, side)
    assert_same_bits(fast, _regulating_force(f_rep, f_att, 0.2, side))
    assert (np.abs(fast).sum(axis=1) > 0).sum() > 20

    force = spread(rng, (n, 3))
    force[:5] = 0.0
    force[5:10, :2] = 0.0  # vertical
    heading, gamma = rng.uniform(-np.pi, np.pi, n), rng.uniform(-0.5, 0.5, n)
    low, high = np.array([10.0, -0.6, -0.3]), np.array([30.0, 0.6, 0.3])
    turn = rng.choice([-1.0, 0.0, 1.0], n)
    for keep in (False, True):
        kernel_turn, formula_turn = (turn.copy(), turn.copy()) if keep else (None, None)
        assert_same_bits(forces.force_to_action(force, heading, gamma, low, high, (-0.4, 0.4), 0.1, 2.0, kernel_turn),
                         _force_to_action(force, heading, gamma, low, high, (-0.4, 0.4), 0.1, 2.0, formula_turn))
        if keep:
            assert_same_bits(kernel_turn, formula_turn)
            assert not np.array_equal(kernel_turn, turn)


def test_negotiation_kernels_are_bit_identical():
    """Criticality and the yield/resolve decision of the negotiated APF on random neighbors,
    with ties of criticality and neighbors that have not answered: the kernels of
    ``compiled_negotiated`` against the numpy functions of ``negotiated_apf``."""
    from types import SimpleNamespace

    from apf_marl.controllers import compiled_negotiated as cn
    from apf_marl.controllers.negotiated_apf import announced_plans, criticality, negotiation

    rng = np.random.default_rng(1)
    n, k = 50, 10
    message = rng.uniform(-1, 1, (n, k, 4))
    message[:, :3, 0] = 0.0  # not engaged yet
    p = SimpleNamespace(nb_position=spread(rng, (n, k, 3), -1, 3), velocity=spread(rng, (n, 3), -1, 1.5),
                        nb_velocity=spread(rng, (n, k, 3), -1, 1.5), nb_message=message,
                        nb_age=rng.uniform(0, 1, (n, k)), nb_valid=rng.random((n, k)) < 0.9)
    conflict = rng.random((n, k)) < 0.6
    for cols in (k, 3):  # the pairwise sum of numpy over 10 and over 3 neighbors
        q = SimpleNamespace(**{a: (b[:, :cols] if b.ndim > 1 and b.shape[1] == k else b) for a, b in vars(p).items()})
        fast = cn.criticality(q.nb_position, q.velocity, q.nb_velocity, conflict[:, :cols])
        assert_same_bits(fast, criticality(q, conflict[:, :cols]))
    e_msg = np.tanh(fast / 50.0)
    p.nb_message[:, 3:5, 0] = e_msg[:, None]  # ties
    t_c = rng.uniform(0, 10, (n, k))
    token = rng.uniform(-1, 1, n)
    plans = cn.announced_plans(p.nb_position, p.velocity, p.nb_velocity, p.nb_valid, p.nb_message, 20.0, 10.0, 20.0)
    assert_same_bits(plans, announced_plans(p, 20.0, 10.0, 20.0))
    has_plan, plan_clear = plans
    assert has_plan.any() and (~has_plan).any() and plan_clear.any() and (has_plan & ~plan_clear).any()
    fast = cn.negotiation(conflict, t_c, e_msg, p.nb_message, p.nb_age, token, 3.0, 0.1, plan_clear)
    assert_same_bits(fast, negotiation(conflict, t_c, e_msg, p, token, 3.0, 0.1, plan_clear))
    assert fast[0].any() and (conflict & ~fast[0]).any()  # some conflicts resolved, some yielded


def random_observations(rng: np.random.Generator, layout, n: int, position: np.ndarray) -> np.ndarray:
    """Observation rows of ``layout`` with random neighbors (some at distance 0, engaged or
    tied in criticality, stale) and random sensed cylinders, boxes and U-shapes."""
    k, m, msg = layout.n_neighbors, layout.n_obstacles, layout.message_size
    goal = spread(rng, (n, 3), 0, 2.5)
    own = np.column_stack([position, spread(rng, (n, 3), -1, 1.3), rng.uniform(0, 30, n),
                           rng.uniform(-np.pi, np.pi, n), rng.uniform(-0.4, 0.4, n), goal,
                           np.sqrt((goal * goal).sum(axis=1)), spread(rng, (n, 3), -1, 0.5)])  # goal velocity
    nb = np.zeros((n, k, layout.neighbor_size))
    nb[..., 0:3] = spread(rng, (n, k, 3), -1, 2.5)
    nb[:2, :2, 0:3] = 0.0
    nb[..., 3:6] = spread(rng, (n, k, 3), -1, 1.3)
    nb[..., 6:6 + msg] = rng.uniform(-1, 1, (n, k, msg))
    nb[:, 1, 6] = 0.0  # not engaged yet
    nb[..., 6 + msg] = rng.uniform(0, 0.6, (n, k))
    nb[..., 7 + msg] = rng.random((n, k)) < 0.8
    slots = random_slots(rng, n, m, boxes=True)
    ob = np.zeros((n, m, 16))
    ob[np.arange(n)[:, None], np.arange(m)[None, :], slots["type"]] = 1.0
    ob[..., 3:6], ob[..., 6:9] = slots["rel_center"] * 4.0, slots["size"]
    ob[..., 9], ob[..., 10] = slots["thickness"], slots["yaw"]
    ob[..., 11:14] = spread(rng, (n, m, 3), -1, 0.8) * (rng.random((n, m, 1)) < 0.5)  # some obstacles move
    ob[..., 14] = np.sqrt((ob[..., 3:6] ** 2).sum(axis=-1))
    ob[..., 15] = slots["valid"]
    ob[~slots["valid"]] = 0.0
    return np.concatenate([own, nb.reshape(n, -1), ob.reshape(n, -1)], axis=1).astype(np.float32)


@pytest.mark.parametrize("goal_exponent", [1.0, 1.5])
def test_negotiated_act_is_bit_identical_on_random_observations(monkeypatch, goal_exponent):
    """The negotiated APF's whole act (detection, negotiation, virtual targets, forces, command)
    with the kernels and with numpy, on the same random observations: actions and memory (with
    seed 000's n = 1, whose powers the kernel forms itself, and a fractional n from numpy)."""
    from apf_marl.environment.observation import ObservationLayout

    env = apf_marl.parallel_env("crossing_3uav")
    layout = ObservationLayout(n_neighbors=5, n_obstacles=6, message_size=4)
    ctrls = [controllers.make("negotiated_apf", scenario=env.scenario, layout=layout, goal_exponent=goal_exponent)
             for _ in range(2)]
    for ctrl in ctrls:
        ctrl.reset(seed=4)
    rng = np.random.default_rng(4)
    n = 12
    agents = [f"uav_{i}" for i in range(n)]
    position = rng.uniform(-200, 200, (n, 3))
    scans = 0
    for _ in range(40):  # the same positions: the stall test fires, and virtual targets are scanned
        obs = random_observations(rng, layout, n, position)
        acts = []
        for ctrl, compiled_on in zip(ctrls, (True, False)):
            monkeypatch.setattr(_jit, "ENABLED", compiled_on)
            acts.append(ctrl.act_batch(obs.astype(np.float64), agents))
        assert_same_bits(acts[0], acts[1])
        fast, ref = ctrls[0].memory.arrays, ctrls[1].memory.arrays
        assert fast.keys() == ref.keys()
        for key in fast:
            assert_same_bits(fast[key], ref[key])
        scans += int(fast["active"].sum())
    assert scans > 0


@pytest.mark.parametrize("subset", [False, True])
def test_uav_contact_kernels_are_bit_identical(monkeypatch, subset):
    """Pairwise distances, separations and the events of a step among 150 UAVs in a small box
    (enough for the kernels' grid walk): many UAV–UAV contacts, UAVs on top of each other, exact
    ties of s, goal entries, and (``subset``) some UAVs ended."""
    rng = np.random.default_rng(int(subset))
    env = apf_marl.parallel_env("crossing_3uav")
    env.reset(seed=0)
    world = env.world
    n = 150
    a = rng.uniform(0, 40, (n, 3))
    b = a + rng.uniform(-6, 6, (n, 3))
    a[10:20], b[10:20] = a[0:10], b[0:10]  # duplicates: equal s for different pairs
    world.n, world.radius, world.position = n, 1.5, b
    world.goal = b + rng.uniform(-8, 8, (n, 3))
    world.goal_shift = np.zeros((n, 3))
    world.clearance = world.obstacles.clearance_within(b, 50.0)
    fast, ref = both(monkeypatch, world.pairwise_distance)
    assert_same_bits(fast, ref)
    idx = np.flatnonzero(rng.random(n) < 0.7) if subset else np.arange(n)
    fast_sep, ref_sep = both(monkeypatch, lambda: world._separation(idx))
    assert_same_bits(fast_sep, ref_sep)

    def detect():
        e = world._detect(idx, a[idx], b[idx], None, ref)
        return e.reached, e.obstacle_hit, e.uav_hit, e.out_of_bounds

    fast, ref = both(monkeypatch, detect)
    assert_same_bits(fast, ref)
    assert (fast[2] >= 0).sum() > 20 and fast[0].sum() > 5


@pytest.mark.parametrize("n", [40, 160])  # 160: the kernel's grid walk
@pytest.mark.parametrize(("delay", "drop", "comm_range"), [(0.0, 0.0, None), (0.25, 0.3, 60.0)])
def test_neighbor_block_kernel_is_bit_identical(monkeypatch, delay, drop, comm_range, n):
    """The observation's neighbor slots over 30 steps of a link with latency, loss and range
    (stale, missing and out-of-range senders), for more and fewer slots than senders."""
    from apf_marl.world.link import DataLink

    rng = np.random.default_rng(5)
    link = DataLink(n, 10, 0.1, delay, drop, comm_range, max_age=0.5)
    position = rng.uniform(-100, 100, (n, 3))
    for step in range(30):
        position = position + rng.uniform(-3, 3, (n, 3))
        payload = np.concatenate([position, rng.uniform(-5, 5, (n, 7))], axis=1)
        link.broadcast(step, payload, rng.random(n) < 0.9, rng)
        link.deliver(step)
        for k in (3, n + 2):
            fast, ref = both(monkeypatch, lambda: link.neighbor_block(step, position, k))
            assert_same_bits(fast, ref)
    assert (fast[..., -1] == 0).any() and (fast[..., -1] == 1).any()


FOUR_WAY = {  # UAVs crossing within 200 m, at different distances from their goals
    "name": "four_way", "dt": 0.1, "max_steps": 400,
    "bounds": {"min": [-300.0, -300.0, 0.0], "max": [300.0, 300.0, 200.0]},
    "uav": {"speed": [0.0, 20.0], "turn_rate": [-0.5, 0.5], "climb_rate": [-0.5, 0.5]},
    "agents": [{"start": [-100.0, 0.0, 50.0], "goal": [100.0, 0.0, 50.0]},
               {"start": [120.0, 5.0, 50.0], "goal": [-60.0, 5.0, 50.0]},
               {"start": [0.0, -90.0, 52.0], "goal": [0.0, 140.0, 52.0]},
               {"start": [3.0, 110.0, 48.0], "goal": [3.0, -50.0, 48.0]},
               {"start": [-100.0, 4.0, 50.0], "goal": [40.0, 4.0, 50.0]}],  # beside the first: too close
    "obstacles": [{"type": "cylinder", "center": [40.0, 40.0], "radius": 10.0, "height": [0.0, 100.0]}],
}


@pytest.mark.parametrize("rewards", [{"clearance": -2.0}, {"clearance": -2.0, "buffer": 25.0, "intrusion": -5.0},
                                     {"overspeed": -2.0}])
def test_env_steps_do_not_depend_on_the_kernels(monkeypatch, rewards):
    """What ``UavSwarmEnv.step`` returns — observations, rewards, terminations, truncations and
    infos — with the kernels and with numpy, the same actions in both (noisy negotiated APF
    commands: close encounters, separation penalties, agents ending), with the charged zone at
    L_safe and with a buffer and an inner tier."""
    envs = [apf_marl.parallel_env(FOUR_WAY, link={"delay": 0.2, "drop": 0.2}, rewards=rewards) for _ in range(2)]
    ctrl = controllers.make("negotiated_apf", envs[0])
    out = [env.reset(seed=7)[0] for env in envs]
    rng = np.random.default_rng(7)
    penalties = 0
    ended = 0
    while envs[0].agents:
        actions = ctrl.act({a: out[0][a] for a in envs[0].agents})
        actions = {a: np.clip(v + rng.normal(0, 0.3, v.shape), -1, 1).astype(np.float32) for a, v in actions.items()}
        steps = []
        for env, compiled_on in zip(envs, (True, False)):
            monkeypatch.setattr(_jit, "ENABLED", compiled_on)
            steps.append(env.step(actions))
        (obs_f, rew_f, term_f, trunc_f, info_f), (obs_r, rew_r, term_r, trunc_r, info_r) = steps
        assert obs_f.keys() == obs_r.keys() and term_f == term_r and trunc_f == trunc_r and info_f == info_r
        for a in obs_f:
            assert_same_bits(obs_f[a], obs_r[a])
            assert_same_bits(np.float64(rew_f[a]), np.float64(rew_r[a]))
        penalties += sum(info["min_separation"] < envs[0].scenario.uav.safe_distance for info in info_f.values())
        out[0] = obs_f
        ended += sum(term_f.values())
    assert ended > 0 and penalties > 0


@pytest.mark.parametrize("compensate", [True, False])
def test_perception_does_not_depend_on_the_kernels(monkeypatch, compensate):
    """``Perception.from_batch`` on random observations: every decoded and dead-reckoned field,
    and the obstacle slots' types (a one-hot with ties and a nan too)."""
    from apf_marl.controllers.perception import Perception
    from apf_marl.environment.observation import ObservationLayout

    layout = ObservationLayout(n_neighbors=4, n_obstacles=5, message_size=3)
    rng = np.random.default_rng(int(compensate))
    obs = random_observations(rng, layout, 30, rng.uniform(-100, 100, (30, 3))).astype(np.float64)
    start = layout.obstacle_slice.start
    obs[0, start:start + 3] = [1.0, 1.0, 0.0]  # a tie
    obs[1, start:start + 3] = [0.0, np.nan, 1.0]
    obs[1, start + 15] = 1.0

    def perceive():
        p = Perception.from_batch(obs, layout, compensate=compensate)
        return (p.position, p.velocity, p.speed, p.heading, p.gamma, p.goal, p.goal_distance, p.nb_position,
                p.nb_velocity, p.nb_message, p.nb_age, p.nb_valid, p.obstacles.kind, p.obstacles.valid)

    fast, ref = both(monkeypatch, perceive)
    assert_same_bits(fast, ref)


def test_negotiated_kernel_perception_equals_perception(monkeypatch):
    """The negotiated APF's kernel reads its observations itself (``compiled.perception``): the
    same fields as numpy's ``Perception.from_batch``, and slot tables that answer every obstacle
    query (distances of random points, closest points) as ``SlotGeometry`` does."""
    from apf_marl.controllers import compiled as cc
    from apf_marl.controllers.perception import Perception
    from apf_marl.environment.observation import ObservationLayout

    layout = ObservationLayout(n_neighbors=4, n_obstacles=6, message_size=3)
    rng = np.random.default_rng(7)
    obs = random_observations(rng, layout, 40, rng.uniform(-100, 100, (40, 3))).astype(np.float64)
    monkeypatch.setattr(_jit, "ENABLED", False)
    p = Perception.from_batch(obs, layout, compensate=True)
    g = p.obstacles
    assert g.has_box and g.is_cyl.any() and (g.kind == 2).any()
    (heading, gamma, velocity, speed, position, goal, goal_distance, nb_position, nb_velocity, nb_valid, nb_message,
     nb_age, tables, kind, has_box) = cc.perception(obs, layout.neighbor_slice.start, layout.n_neighbors,
                                                    layout.obstacle_slice.start, layout.n_obstacles,
                                                    layout.message_size, True)
    assert has_box
    assert_same_bits((heading, gamma, velocity, speed, position, goal, goal_distance, nb_position, nb_velocity,
                      nb_valid, nb_message, nb_age, kind),
                     (p.heading, p.gamma, p.velocity, p.speed, p.position, p.goal, p.goal_distance, p.nb_position,
                      p.nb_velocity, p.nb_valid, p.nb_message, p.nb_age, g.kind))
    points = rng.uniform(-150, 150, (40, 30, 3))
    assert_same_bits(cc.slot_distance(points, tables), g.distance(points))
    times = np.linspace(0.0, 20.0, points.shape[1])
    assert_same_bits(cc.slot_distance_moving(points, times, tables), g.distance(points, times))
    assert_same_bits(cc.slot_distance_moving_threads(points, times, tables), g.distance(points, times))
    assert_same_bits(cc.slot_closest(tables), g.closest())


def test_the_kernels_reward_weights_are_every_reward_field_by_name():
    """A weight added to ``RewardSpec`` must reach the compiled step: the kernel's named tuple
    holds exactly the spec's fields, and the tuple it is given reads each by name."""
    from apf_marl.environment.compiled import RewardWeights, reward_weights
    from apf_marl.scenarios.spec import RewardSpec

    assert set(RewardWeights._fields) == set(RewardSpec.model_fields) - {"buffer"}  # buffer: a distance
    spec = RewardSpec(progress=2.0, goal=50.0, collision=-7.0, separation=-0.5, clearance=-3.0, control=-0.25,
                      intrusion=-4.0)
    assert RewardWeights(*reward_weights(spec))._asdict() == spec.model_dump(exclude={"buffer"})


@pytest.mark.parametrize("scenario, switches", [("monte_carlo_5km_swarm", {"bounds": True, "surface": True}),
                                                ("monte_carlo_5km_swarm", {"n_neighbors": 9, "extra": 3}),
                                                ("complex_u_clutter", {"bounds": True, "n_neighbors": 6})])
def test_policy_features_kernel_is_bit_identical(monkeypatch, scenario, switches):
    """A learned policy's inputs (apf_marl.training.compiled_features): a flown field's first
    observations and random ones with nan slots and headings past ±π, plus residual RL's extra
    slots. Every number has the same bits; a nan input gives nan in both, its sign bit unspecified
    (the compiler may negate a product rather than a factor; so may numpy's SIMD loops)."""
    from apf_marl import slots as S
    from apf_marl.training.features import PolicyFeatures

    env = apf_marl.parallel_env(scenario)
    features = PolicyFeatures(env.layout, env.scenario, **switches)
    obs, _ = env.reset(seed=1)
    rng = np.random.default_rng(2)
    flown = np.stack([obs[a] for a in env.possible_agents])
    noise = rng.normal(0.0, 300.0, (64, env.layout.size))
    noise[rng.random(noise.shape) < 0.05] = np.nan
    noise[:, S.HEADING] = rng.uniform(-7.0, 7.0, 64)
    for raw in (flown, noise):
        if switches.get("extra"):
            raw = np.concatenate([raw, rng.uniform(-1.0, 1.0, (len(raw), switches["extra"]))], axis=1)
        fast, reference = both(monkeypatch, lambda: features(raw))
        assert (np.isnan(fast) == np.isnan(reference)).all()
        assert_same_bits(np.where(np.isnan(fast), 0.0, fast), np.where(np.isnan(reference), 0.0, reference))
