"""Kinematics, wind, bounds and swept collision detection (seed 000 §1)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import apf_marl
from apf_marl.world import UavLimits, command_from_action, integrate
from conftest import constant_action, scenario

LIMITS = UavLimits(speed=(0.0, 20.0), turn_rate=(-0.5, 0.5), climb_rate=(-0.5, 0.5),
                   flight_path_angle=(-0.5, 0.5))


def fly(env, steps, action_fn):
    obs, _ = env.reset(seed=0)
    infos_seen = []
    for _ in range(steps):
        if not env.agents:
            break
        _, _, term, trunc, infos = env.step({a: action_fn(a) for a in env.agents})
        infos_seen.append(infos)
    return infos_seen


def test_straight_flight_covers_v_t():
    env = apf_marl.parallel_env(scenario())
    fly(env, 100, lambda a: constant_action(env, a, v=0.0))  # v = 10 m/s (middle of [0, 20])
    np.testing.assert_allclose(env.world.position[0], [100.0, 0.0, 100.0], atol=1e-9)


def test_constant_turn_traces_circle_of_radius_v_over_omega():
    env = apf_marl.parallel_env(scenario(max_steps=5000, agents=[{"start": [0.0, 0.0, 100.0], "goal": [900.0, 900.0, 100.0], "heading": 0.0}]))
    env.reset(seed=0)
    v, omega = 20.0, 0.5
    pts = []
    for _ in range(200):
        env.step({"uav_0": constant_action(env, "uav_0", v=1.0, w=1.0)})
        pts.append(env.world.position[0].copy())
    pts = np.array(pts)
    centre = np.array([0.0, v / omega])  # left turn from heading +x
    radii = np.linalg.norm(pts[:, :2] - centre, axis=1)
    np.testing.assert_allclose(radii, v / omega, rtol=1e-9)
    np.testing.assert_allclose(pts[:, 2], 100.0)


def test_turn_is_exact_for_any_dt():
    p = np.zeros((1, 3))
    cmd = np.array([[20.0, 0.5, 0.0]])
    one, *_ = integrate(p, np.array([20.0]), np.zeros(1), np.zeros(1), cmd, LIMITS, np.zeros(3), 1.0)
    pos, speed, head, gam = p, np.array([20.0]), np.zeros(1), np.zeros(1)
    for _ in range(100):
        pos, speed, head, gam, _ = integrate(pos, speed, head, gam, cmd, LIMITS, np.zeros(3), 0.01)
    np.testing.assert_allclose(one, pos, atol=1e-9)


def test_commands_past_bounds_act_as_clipped_bound():
    big = command_from_action(np.array([[5.0, -7.0, 3.0]]), LIMITS)
    edge = command_from_action(np.array([[1.0, -1.0, 1.0]]), LIMITS)
    np.testing.assert_array_equal(big, edge)
    np.testing.assert_array_equal(edge, [[20.0, -0.5, 0.5]])
    runs = []
    for a in ([5.0, -7.0, 3.0], [1.0, -1.0, 1.0]):
        env = apf_marl.parallel_env(scenario())
        env.reset(seed=0)
        for _ in range(30):
            env.step({"uav_0": np.array(a + [0.0] * 4, dtype=np.float32)})
        runs.append(env.world.position.copy())
    np.testing.assert_array_equal(runs[0], runs[1])


def test_flight_path_angle_stays_in_bounds_and_climb_is_exact():
    env = apf_marl.parallel_env(scenario())
    env.reset(seed=0)
    for _ in range(50):
        env.step({"uav_0": constant_action(env, "uav_0", v=1.0, m=1.0)})
        assert env.world.gamma[0] <= 0.5 + 1e-12
    assert env.world.gamma[0] == pytest.approx(0.5)
    z0 = env.world.position[0, 2]
    env.step({"uav_0": constant_action(env, "uav_0", v=1.0, m=1.0)})
    assert env.world.position[0, 2] - z0 == pytest.approx(20.0 * math.sin(0.5) * 0.1)


def test_acceleration_limit():
    env = apf_marl.parallel_env(scenario(uav={"max_acceleration": 2.0}, agents=[{"start": [0.0, 0.0, 100.0], "goal": [900.0, 0.0, 100.0], "speed": 0.0}]))
    env.reset(seed=0)
    for k in range(1, 6):
        env.step({"uav_0": constant_action(env, "uav_0", v=1.0)})
        assert env.world.speed[0] == pytest.approx(0.2 * k)


def test_wind_adds_to_ground_velocity():
    env = apf_marl.parallel_env(scenario(wind={"velocity": [0.0, 3.0, 0.0]}))
    fly(env, 10, lambda a: constant_action(env, a, v=0.0))
    np.testing.assert_allclose(env.world.position[0], [10.0, 3.0, 100.0], atol=1e-9)
    np.testing.assert_allclose(env.world.velocity[0], [10.0, 3.0, 0.0], atol=1e-9)


def test_leaving_bounds_terminates():
    env = apf_marl.parallel_env(scenario(agents=[{"start": [991.0, 0.0, 100.0], "goal": [0.0, 0.0, 100.0], "heading": 0.0}]))
    infos = fly(env, 10, lambda a: constant_action(env, a, v=1.0))
    assert infos[-1]["uav_0"]["event"] == "out_of_bounds"
    assert len(infos) == 5  # 2 m per step from x = 991: x = 1000 is crossed during step 5


def test_swept_check_catches_max_speed_through_1m_wall_at_max_dt():
    wall = {"type": "box", "center": [10.5, 0.0, 100.0], "size": [1.0, 200.0, 200.0]}
    env = apf_marl.parallel_env(scenario(dt=1.0, obstacles=[wall], agents=[{"start": [0.0, 0.0, 100.0], "goal": [900.0, 0.0, 100.0]}]))
    infos = fly(env, 3, lambda a: constant_action(env, a, v=1.0))
    assert env.world.position[0, 0] == pytest.approx(20.0)  # the end point is 9 m past the wall
    assert len(infos) == 1
    assert infos[0]["uav_0"]["event"] == "obstacle" and infos[0]["uav_0"]["collided_with"] == 0


def test_swept_check_catches_thin_moving_cylinder():
    # A 0.2 m pole moving across the path: neither end point is near it.
    pole = {"type": "cylinder", "center": [10.0, -10.0], "radius": 0.1, "height": [0.0, 300.0], "velocity": [0.0, 20.0, 0.0]}
    env = apf_marl.parallel_env(scenario(dt=1.0, obstacles=[pole], agents=[{"start": [0.0, 0.0, 100.0], "goal": [900.0, 0.0, 100.0]}]))
    infos = fly(env, 2, lambda a: constant_action(env, a, v=1.0))
    assert infos[0]["uav_0"]["event"] == "obstacle"


def head_on(offset_y: float):
    agents = [
        {"start": [-100.0, 0.0, 100.0], "goal": [900.0, 0.0, 100.0]},
        {"start": [100.0, offset_y, 100.0], "goal": [-900.0, offset_y, 100.0]},
    ]
    env = apf_marl.parallel_env(scenario(agents=agents))
    infos = fly(env, 200, lambda a: constant_action(env, a, v=1.0))
    return env, infos


def test_head_on_collision_detected_at_predicted_step():
    env, infos = head_on(0.0)
    # Gap 200 m, contact at 2 x radius = 2 m, closing at 40 m/s: t = 4.95 s, inside step 50.
    assert len(infos) == 50
    assert infos[-1]["uav_0"]["event"] == "uav" and infos[-1]["uav_0"]["collided_with"] == "uav_1"
    assert infos[-1]["uav_1"]["event"] == "uav" and infos[-1]["uav_1"]["collided_with"] == "uav_0"
    assert all(i["uav_0"]["event"] is None for i in infos[:-1])


def test_tangential_miss_is_not_a_collision():
    env, infos = head_on(2.05)
    assert all(i.get("uav_0", {}).get("event") != "uav" for i in infos)
    assert min(i["uav_0"]["min_separation"] for i in infos if "uav_0" in i) < 3.0


def test_moving_obstacle_reflects_at_bounds():
    box = {"type": "box", "center": [900.0, 500.0, 100.0], "size": [50.0, 50.0, 50.0], "velocity": [30.0, 0.0, 0.0]}
    env = apf_marl.parallel_env(scenario(obstacles=[box]))
    env.reset(seed=0)
    for _ in range(100):
        env.step({"uav_0": constant_action(env, "uav_0", v=-1.0)})
        assert env.world.obstacles.center[0, 0] <= 1000.0 - 25.0 + 1e-9
    assert env.world.obstacles.velocity[0, 0] == -30.0


def test_trajectory_converges_as_dt_shrinks():
    ends = []
    for dt in (0.1, 0.05, 0.025):
        env = apf_marl.parallel_env(scenario(dt=dt, uav={"max_acceleration": 1.0}, agents=[{"start": [0.0, 0.0, 100.0], "goal": [900.0, 0.0, 100.0], "speed": 0.0}]))
        env.reset(seed=0)
        for _ in range(round(5.0 / dt)):
            env.step({"uav_0": constant_action(env, "uav_0", v=1.0, w=0.6, m=0.4)})
        ends.append(env.world.position[0].copy())
    e1, e2 = np.linalg.norm(ends[0] - ends[2]), np.linalg.norm(ends[1] - ends[2])
    assert e2 < e1 and e1 < 0.5


def test_an_obstacle_wider_than_the_field_does_not_jump():
    """In a field with moving obstacles, a cylinder taller than the bounds (found by the fuzz:
    the reflection at lo > hi doubled its offset every step, and the swept test's samples with it)
    stays where it is along that axis; the moving one still reflects."""
    tall = {"type": "cylinder", "center": [300.0, 300.0], "radius": 20.0, "height": [0.0, 900.0]}
    mover = {"type": "cylinder", "center": [-300.0, 300.0], "radius": 20.0, "height": [0.0, 100.0],
             "velocity": [0.0, 50.0, 0.0]}
    env = apf_marl.parallel_env(scenario(obstacles=[tall, mover], agents=[{"start": [0.0, 0.0, 100.0],
                                                                          "goal": [0.0, 900.0, 100.0]}]))
    env.reset(seed=0)
    z0 = env.world.obstacles.center[0, 2]
    for _ in range(40):
        if not env.agents:
            break
        env.step({a: constant_action(env, a, v=-1.0) for a in env.agents})
    assert env.world.obstacles.center[0, 2] == z0
    assert abs(env.world.obstacles.center[1, 1]) <= 1000.0
