"""dynamic_apf (seed 001): its reconstructed terms, and the moving-target scene."""

from __future__ import annotations

import math

import numpy as np

import apf_marl
from apf_marl import controllers, metrics
from apf_marl.controllers.dynamic_apf import ellipsoid_clearance
from apf_marl.evaluation import episode_seed
from apf_marl.rollout import run_episode


def test_the_ellipsoid_is_the_smallest_one_enclosing_the_cylinder():
    r, c = np.array([50.0]), np.array([100.0])
    rim = np.array([[50.0, 0.0, 100.0]])  # the top rim of the cylinder: on the ellipsoid (r²/(1.5r²) + c²/(3c²) = 1)
    clearance, _ = ellipsoid_clearance(rim, r, c)
    assert abs(clearance[0]) < 1e-9
    side = np.array([[math.sqrt(1.5) * 50.0 + 20.0, 0.0, 0.0]])
    clearance, away = ellipsoid_clearance(side, r, c)
    assert np.isclose(clearance[0], 20.0) and np.allclose(away[0], [1.0, 0.0, 0.0])


def fly(name: str, scen: str, seed: int = 0) -> metrics.EpisodeMetrics:
    env = apf_marl.parallel_env(scen)
    return metrics.episode_metrics(run_episode(env, controllers.make(name, env), seed=seed))


def test_every_uav_captures_the_moving_target_keeping_l_safe():
    m = fly("dynamic_apf", "seed001_moving_target", seed=episode_seed(0, 0))  # a development field
    assert m.safe_success and m.agents_succeeded == 4


def test_the_repulsion_vanishes_at_the_goal():
    """The goal 30 m in front of a cylinder: T-APF stalls (seed 000 §3.2a); the goal-weighted
    repulsion lets dynamic_apf in."""
    assert fly("dynamic_apf", "target_near_obstacle").safe_success
    assert not fly("t_apf[heading_time_constant=0,speed_time_constant=0]", "target_near_obstacle").success


def test_without_the_ellipsoid_it_still_flies():
    m = fly("dynamic_apf[ellipsoid=0]", "local_min_single")
    assert m.collisions == 0


def test_the_consensus_formation_forms_and_holds_while_it_captures_the_target():
    """Seed 001 §4: the followers keep their slots by consensus (eqs 8–13) on a development field."""
    env = apf_marl.parallel_env("seed001_formation")
    ep = run_episode(env, controllers.make("dynamic_apf", env), seed=episode_seed(0, 0))
    m = metrics.episode_metrics(ep)
    assert m.safe_success and m.agents_succeeded == 4
    err = metrics.formation_errors(ep)
    followers = np.delete(err, 0, axis=1)
    cruise = followers[1500:4500]  # the leader captures at ~550 s; formed from ~100 s on
    assert np.nanmax(cruise) < env.scenario.formation.tolerance
    off = fly("dynamic_apf[consensus_formation=0]", "seed001_formation", seed=episode_seed(0, 0))
    assert off.formation_error > 3 * m.formation_error


def test_each_uav_broadcasts_its_index_only_in_formation():
    env = apf_marl.parallel_env("seed001_formation")
    obs, _ = env.reset(seed=0)
    actions = controllers.make("dynamic_apf", env).act(obs)
    assert [round(float(actions[a][3]) * 4) - 1 for a in env.agents] == [0, 1, 2, 3]
    plain = apf_marl.parallel_env("seed001_moving_target")
    obs, _ = plain.reset(seed=0)
    assert all(a[3] == 0.0 for a in controllers.make("dynamic_apf", plain).act(obs).values())


def test_a_world_frame_formation_measures_slots_pointing_east():
    from apf_marl.scenarios.spec import FormationSpec

    env = apf_marl.parallel_env("seed001_formation")
    env.reset(seed=3)
    goals = np.array([a.goal for a in env.field_agents])
    offsets = np.array(FormationSpec(spacing=50.0, angle_deg=30.0).offsets(4))
    assert np.allclose(goals - goals[0], offsets)  # every follower's goal: the target shifted by its slot
    motions = [a.goal_motion for a in env.field_agents]
    assert np.allclose(np.array(motions[2].points) - np.array(motions[0].points), offsets[2])
