"""The development-rule table: totals, per-seed pairs against the ablation, failure counts."""

from __future__ import annotations

import pytest

from apf_marl.rule_table import main, recipe_of, rule_table, seed_of


def row(recipe: str, seed: int, field: int, safe: bool, mode: str = "none", success: bool | None = None,
        options: str = "") -> dict:
    return {"controller": f"ppo:runs/{recipe}_seed{seed}/model.zip{options}", "scenario": "mc", "seed": 0,
            "episode": field,
            "safe_success": safe, "success": safe if success is None else success, "failure_mode": mode}


def test_recipes_and_seeds_are_read_from_the_run_folders_with_their_flight_options():
    spec = "ppo:baselines/rl/replication/ppo_a_seed4/model.zip[deterministic=false]"
    assert recipe_of(spec) == "ppo_a[deterministic=false]" and seed_of(spec) == 4


def test_the_table_counts_each_seeds_fields_gained_and_lost_against_the_same_seed_of_the_ablation():
    rows = [row("a", 0, 0, True), row("a", 0, 1, True), row("a", 0, 2, False, "stall_near_goal"),
            row("a", 1, 0, False, "collision_obstacle"), row("a", 1, 1, True), row("a", 1, 2, False, "none", True),
            row("b", 0, 0, False, "out_of_bounds"), row("b", 0, 1, True), row("b", 0, 2, True),
            row("b", 1, 0, True), row("b", 1, 1, False, "stall_near_goal"), row("b", 1, 2, False, "none", True)]
    lines = rule_table(rows, "a", "b").splitlines()
    assert lines[0].startswith("| recipe | safe successes of 6 (95 % CI, Wilson) | per seed 0, 1 |")
    candidate = [c.strip() for c in lines[2].split("|")[1:-1]]
    assert candidate[0] == "a" and candidate[1].startswith("3 (50.0 % [")
    assert candidate[2:] == ["2, 1", "+1/−1, +1/−1", "1", "1", "0", "1"]
    ablation = [c.strip() for c in lines[3].split("|")[1:-1]]
    assert ablation[0] == "(ablation: b)" and ablation[2] == "2, 1" and ablation[3] == ""
    assert ablation[4:] == ["1", "0", "1", "1"]


def test_sampled_flight_is_its_own_recipe_and_unequal_fields_are_refused():
    rows = [row("a", 0, 0, True), row("a", 0, 0, False, "stall_near_goal", options="[deterministic=false]")]
    assert "| a[deterministic=false] | 0 (0.0 %" in rule_table(rows, "a[deterministic=false]", "a")
    with pytest.raises(ValueError, match="recipe 'c': no rows; the rows hold a, a\\[deterministic=false\\]"):
        rule_table(rows, "c", "a")
    with pytest.raises(ValueError, match="did not all fly the same fields"):
        rule_table(rows + [row("a", 0, 1, True)], "a[deterministic=false]", "a")


def test_the_command_names_a_folder_without_rows(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main([str(tmp_path), "--candidate", "a", "--ablation", "b"])
    assert exit_info.value.code == 2 and "no episodes.csv" in capsys.readouterr().err
