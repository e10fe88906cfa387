"""The interactive 3D replay: its figure's structure and the self-contained HTML file."""

from __future__ import annotations

import numpy as np
import pytest

import apf_marl
from conftest import scenario

pytest.importorskip("plotly")

from apf_marl.replay import html_replay, obstacle_mesh, replay_figure  # noqa: E402


def test_obstacle_meshes_lie_on_their_obstacles():
    """Every vertex of a cylinder's, a box's and a U-shape's mesh is on the obstacle (clearance 0,
    or inside where a U's boxes meet), and the triangles use every vertex."""
    obstacles = [{"type": "cylinder", "center": [-300.0, 0.0], "radius": 40.0, "height": [0.0, 150.0]},
                 {"type": "box", "center": [300.0, 200.0, 60.0], "size": [80.0, 30.0, 120.0], "yaw": 0.4},
                 {"type": "u_shape", "center": [300.0, -300.0], "width": 200.0, "depth": 150.0, "thickness": 20.0,
                  "height": [0.0, 120.0], "yaw": -0.7}]
    env = apf_marl.parallel_env(scenario(obstacles=obstacles))
    env.reset(seed=0)
    for k, spec in enumerate(env.field_obstacles):
        vertices, faces = obstacle_mesh(spec)
        assert faces.min() == 0 and faces.max() == len(vertices) - 1
        clearance = env.world.obstacles.clearance_within(vertices, 1e9)[:, k]
        assert clearance.max() < 1e-6 and np.isclose(clearance, 0.0, atol=1e-6).sum() >= 8


def test_replay_shows_every_obstacle_trail_event_and_a_time_slider(tmp_path):
    names = ["t_apf", "negotiated_apf"]
    fig = replay_figure("crossing_3uav", names, seed=0, frames=20)
    env = apf_marl.parallel_env("crossing_3uav")
    env.reset(seed=0)
    kinds = [t.type for t in fig.data]
    assert kinds.count("mesh3d") == len(env.field_obstacles)
    trails = [t for t in fig.data if t.type == "scatter3d" and t.mode == "lines"]
    assert len(trails) == len(names) * len(env.possible_agents)
    ends = [t for t in fig.data if t.name and t.name.endswith(" ends")]
    assert len(ends) == len(names) and all(" at step " in h for t in ends for h in t.hovertext)
    assert 2 <= len(fig.frames) <= 20 and len(fig.layout.sliders[0].steps) == len(fig.frames)
    out = html_replay("crossing_3uav", names, seed=0, out=tmp_path / "replay.html", frames=5)
    text = out.read_text()
    assert "Plotly.newPlot" in text and "<script src=\"http" not in text  # plotly.js embedded: opens offline


def test_replay_moves_the_obstacles_and_the_target():
    """In seed 001's scene the cylinders random-walk and the target flies its path: each frame
    redraws them where they are at that time."""
    fig = replay_figure("seed001_moving_target", ["negotiated_apf"], seed=0, frames=6, max_steps=600)
    first, last = fig.frames[0], fig.frames[-1]
    goals = [t for t in last.data if t.name == "goals"]
    assert goals and not np.allclose(goals[0].x, [t for t in first.data if t.name == "goals"][0].x)
    meshes = [t for t in last.data if t.type == "mesh3d"]
    assert len(meshes) == 3
    start = [t for t in first.data if t.type == "mesh3d"][0]
    assert 20.0 < np.abs(np.array(meshes[0].x) - np.array(start.x)).max() < 80.0  # 1 m/s for about 60 s


def test_replay_draws_the_formation_slots_where_the_followers_should_be():
    """seed004's V: each frame shows the followers' slots behind the leader, in its frame."""
    fig = replay_figure("seed004_v_formation", ["v_formation"], seed=0, frames=5, max_steps=800)
    slots = [t for t in fig.frames[-1].data if t.name == "v_formation slots"]
    assert len(slots) == 1 and len(slots[0].x) == 2  # the two followers' slots
    now = [t for t in fig.frames[-1].data if t.name == "v_formation now"][0]
    gap = np.hypot(np.array(slots[0].x) - np.array(now.x[1:]), np.array(slots[0].y) - np.array(now.y[1:]))
    assert gap.max() < 15.0  # formed by then: every follower next to its circle
    plain = replay_figure("seed001_moving_target", ["negotiated_apf"], seed=0, frames=3, max_steps=50)
    assert not [t for t in plain.frames[-1].data if (t.name or "").endswith("slots")]


def test_the_replay_plays_in_a_real_headless_browser(tmp_path):
    """Chromium (Debian's, which `make test` installs where it can) opens the file offline, runs
    plotly's JavaScript without an error and draws the 3D scene (WebGL in software), the slider
    and the play / pause buttons; the screenshot is not blank."""
    import shutil
    import subprocess

    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if browser is None:
        pytest.skip("no chromium on this machine (make test installs Debian's where it can)")
    out = html_replay("u_trap", ["t_apf", "negotiated_apf"], seed=0, out=tmp_path / "replay.html", max_steps=300,
                      frames=8)
    flags = [browser, "--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
             "--enable-unsafe-swiftshader", "--virtual-time-budget=15000", "--window-size=1000,700",
             "--enable-logging=stderr", "--v=0"]
    dom = subprocess.run([*flags, "--dump-dom", out.as_uri()], capture_output=True, text=True, timeout=120)
    assert dom.returncode == 0, dom.stderr[-2000:]
    assert "Uncaught" not in dom.stderr, dom.stderr[-2000:]
    page = dom.stdout
    assert page.count('class="slider-group"') == 1 and page.count('class="updatemenu-button"') == 2
    assert 'class="gl-container"' in page and page.count("<canvas") >= 1  # the 3D scene's WebGL canvas
    assert "legendtext" in page and ">negotiated_apf<" in page
    shot = tmp_path / "shot.png"
    subprocess.run([*flags, f"--screenshot={shot}", out.as_uri()], capture_output=True, timeout=120, check=True)
    import imageio.v3 as iio

    pixels = iio.imread(shot)
    assert pixels.shape[:2] == (700, 1000) and pixels.std() > 10.0
