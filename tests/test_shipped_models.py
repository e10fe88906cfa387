"""The checkpoints shipped in ``baselines/rl`` reproduce their committed test rows."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

pytest.importorskip("stable_baselines3")

from apf_marl import evaluation  # noqa: E402

RL = Path(__file__).resolve().parent.parent / "baselines" / "rl"


def shipped_model_and_rows(run: str, seed: int, scored: str) -> tuple[Path, dict[int, dict[str, str]]]:
    """``baselines/rl/<run>/model.zip``, checked to be seed ``seed``'s (its folder under
    ``baselines/rl`` or, for seeds 3-5 of a replicated recipe, ``baselines/rl/replication``), and
    that seed's committed rows in ``<scored>/episodes.csv`` by episode."""
    model = RL / run / "model.zip"
    folder = model.resolve().parent.relative_to(RL.resolve())
    assert folder.name == f"{run}_seed{seed}"
    with (RL / scored / "episodes.csv").open(newline="") as f:
        committed = {int(r["episode"]): r for r in csv.DictReader(f)
                     if r["controller"] == f"ppo:baselines/rl/{folder.as_posix()}/model.zip"}
    assert committed, f"no rows of {folder} in {scored}"
    return model, committed


@pytest.mark.parametrize("run, seed", [("ppo_mc5km_rays_geodesic_overspeed", 5), ("ppo_mc5km_rays_geodesic_stage9_more", 4),
                                       ("ppo_mc5km_rays_geodesic_stage8_fields5km", 2),
                                       ("ppo_mc5km_rays_geodesic_stage7_more", 2),
                                       ("ppo_mc5km_rays_geodesic_stage6_buffer15_more", 2),
                                       ("ppo_mc5km_rays_geodesic_stage5_buffer15", 2),
                                       ("ppo_mc5km_rays_geodesic_stage4_clearance30_devsel", 2),
                                       ("ppo_mc5km_rays_geodesic_stage3_clearance10_devsel", 2),
                                       ("ppo_mc5km_rays_geodesic_then_clearance3_lrdecay_devsel", 1),
                                       ("ppo_mc5km_rays_geodesic_devsel", 1), ("ppo_mc5km_rays_geodesic", 1), ("ppo_mc5km_rays_devsel", 0), ("ppo_mc5km_rays", 1), ("ppo_mc5km", 1)])
def test_a_shipped_single_uav_policy_flies_its_first_test_fields_as_committed(run, seed):
    """``ppo:baselines/rl/<run>/model.zip`` (the best seed) on the first two test fields: the same
    outcome, step count and path length as that seed's rows in ``<run>_test/episodes.csv``."""
    model, committed = shipped_model_and_rows(run, seed, f"{run}_test")
    rows = evaluation.evaluate([f"ppo:{model}"], "monte_carlo_5km", 2, seed=evaluation.SPLITS["test"])
    for row in rows:
        want = committed[row["episode"]]
        assert str(row["success"]) == want["success"] and str(row["safe_success"]) == want["safe_success"]
        assert row["steps"] == int(want["steps"])
        assert row["path_length"] == pytest.approx(float(want["path_length"]), rel=1e-9)


@pytest.mark.parametrize("run, seed", [("ppo_swarm_mc5km_rays_course20_stage4_buffer15", 2),
                                       ("ppo_swarm_mc5km_rays_course20_stage3_separation10", 2),
                                       ("ppo_swarm_mc5km_rays_stage3_separation10", 0),
                                       ("ppo_swarm_mc5km_rays_stage2_clearance3", 2), ("ppo_swarm_mc5km_rays", 2)])
def test_a_shipped_swarm_policy_flies_its_first_test_field_as_committed(run, seed):
    """``ppo:baselines/rl/<run>/model.zip`` (the best seed) on the first N = 8 test field of
    ``monte_carlo_5km_swarm``: the same UAVs at their goal, UAV–UAV collisions, step count and
    path length as that seed's row in ``<run>_test_n8/episodes.csv``."""
    model, committed = shipped_model_and_rows(run, seed, f"{run}_test_n8")
    (row,) = evaluation.evaluate([f"ppo:{model}"], "monte_carlo_5km_swarm", 1, seed=evaluation.SPLITS["test"])
    want = committed[row["episode"]]
    assert row["agents_succeeded"] == int(want["agents_succeeded"]) and row["collisions_uav"] == int(want["collisions_uav"])
    assert row["steps"] == int(want["steps"])
    assert row["path_length"] == pytest.approx(float(want["path_length"]), rel=1e-9)


def test_the_shipped_residual_ensemble_flies_its_first_test_fields_as_committed():
    """The shipped speed-residual ensemble (seeds 3, 4, 5 of the wider-gate relative recipe, the
    three models committed) on the first two test fields: the same outcome, step count, path
    length and energy as its rows in ``residual_mc5km_speed_relative_gate40_ensemble_test``."""
    run = "residual_mc5km_speed_relative_gate40_energy"
    spec = (f"residual:baselines/rl/{run}_seed3/model.zip"
            f"[ensemble=baselines/rl/{run}_seed4/model.zip+baselines/rl/{run}_seed5/model.zip]")
    with (RL / "residual_mc5km_speed_relative_gate40_ensemble_test" / "episodes.csv").open(newline="") as f:
        committed = {int(r["episode"]): r for r in csv.DictReader(f) if r["controller"] == spec}
    assert len(committed) == 300
    local = spec.replace("baselines/rl/", f"{RL}/")
    rows = evaluation.evaluate([local], "monte_carlo_5km", 2, seed=evaluation.SPLITS["test"])
    for row in rows:
        want = committed[row["episode"]]
        assert str(row["success"]) == want["success"] and str(row["safe_success"]) == want["safe_success"]
        assert row["steps"] == int(want["steps"])
        assert row["path_length"] == pytest.approx(float(want["path_length"]), rel=1e-9)
        assert row["energy"] == pytest.approx(float(want["energy"]), rel=1e-9)


def test_the_shipped_sampled_flight_flies_its_first_test_fields_as_committed():
    """``ppo:baselines/rl/ppo_mc5km_rays_geodesic_overspeed_sampled/model.zip[deterministic=false]``
    (the best seed of the overspeed recipe flown with sampled actions, seed 4) on the first two test
    fields: the draws are seeded by the episode, so outcome, steps and path repeat the committed rows."""
    model = RL / "ppo_mc5km_rays_geodesic_overspeed_sampled" / "model.zip"
    assert model.resolve().parent.name == "ppo_mc5km_rays_geodesic_overspeed_seed4"
    spec = "ppo:baselines/rl/replication/ppo_mc5km_rays_geodesic_overspeed_seed4/model.zip[deterministic=false]"
    with (RL / "ppo_mc5km_rays_geodesic_overspeed_sampled_test" / "episodes.csv").open(newline="") as f:
        committed = {int(r["episode"]): r for r in csv.DictReader(f) if r["controller"] == spec}
    rows = evaluation.evaluate([f"ppo:{model}[deterministic=false]"], "monte_carlo_5km", 2,
                               seed=evaluation.SPLITS["test"])
    for row in rows:
        want = committed[row["episode"]]
        assert str(row["safe_success"]) == want["safe_success"] and row["steps"] == int(want["steps"])
        assert row["path_length"] == pytest.approx(float(want["path_length"]), rel=1e-9)
