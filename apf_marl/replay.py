"""An interactive 3D replay in one self-contained HTML file (plotly; the ``viz`` extra).

    >>> from apf_marl.replay import html_replay
    >>> html_replay("complex_u_clutter", ["t_apf", "negotiated_apf"], seed=0, out="replay.html")

Every controller flies the same field (the same reset seed); the page shows the obstacles
(cylinders, boxes, U-shapes) as solids, each UAV's trail per controller (a legend entry per
controller toggles it), a time slider with play and pause, and each agent's end event at the
point where its episode ended (hover for the controller, agent, step and event); with a
formation, the followers' slots as open circles in every frame.  plotly's own
JavaScript is embedded, so the file opens offline.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["html_replay", "obstacle_mesh", "replay_figure"]

_COLORS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf")
_TRAIL_POINTS = 400  # per agent: a trail drawn from at most this many of its positions
_MARKERS = {"goal": "circle", "obstacle": "x", "uav": "diamond", "out_of_bounds": "square", None: "circle-open"}


def _box(center: np.ndarray, half: np.ndarray, yaw: float) -> tuple[np.ndarray, np.ndarray]:
    """Vertices ``(8, 3)`` and triangles ``(12, 3)`` of a box yawed about +z."""
    from apf_marl.world.geometry import rotate_z

    signs = np.array([[sx, sy, sz] for sz in (-1, 1) for sy in (-1, 1) for sx in (-1, 1)], dtype=float)
    vertices = rotate_z(signs * half, np.float64(yaw)) + center
    faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return vertices, faces


def obstacle_mesh(spec: Any, sides: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """Vertices and triangles of one obstacle spec (cylinder, box or U-shape), world frame."""
    from apf_marl.world.geometry import rotate_z
    from apf_marl.world.obstacles import u_shape_boxes

    if spec.type == "cylinder":
        angle = np.linspace(0.0, 2 * np.pi, sides, endpoint=False)
        ring = np.stack([spec.center[0] + spec.radius * np.cos(angle), spec.center[1] + spec.radius * np.sin(angle)], 1)
        z0, z1 = spec.height
        vertices = np.vstack([np.column_stack([ring, np.full(sides, z0)]), np.column_stack([ring, np.full(sides, z1)]),
                              [[*spec.center, z0], [*spec.center, z1]]])
        k, nxt = np.arange(sides), (np.arange(sides) + 1) % sides
        faces = np.vstack([np.column_stack([k, nxt, k + sides]), np.column_stack([nxt, nxt + sides, k + sides]),
                           np.column_stack([np.full(sides, 2 * sides), nxt, k]),
                           np.column_stack([np.full(sides, 2 * sides + 1), k + sides, nxt + sides])])
        return vertices, faces
    if spec.type == "box":
        return _box(np.array(spec.center, dtype=float), np.array(spec.size, dtype=float) / 2, spec.yaw)
    z0, z1 = spec.height
    centers, halves = u_shape_boxes(spec.width, spec.depth, spec.thickness, z1 - z0)
    origin = np.array([*spec.center, (z0 + z1) / 2])
    parts = [_box(c + origin, h, spec.yaw) for c, h in zip(rotate_z(centers, np.float64(spec.yaw)), halves)]
    vertices = np.vstack([v for v, _ in parts])
    faces = np.vstack([f + 8 * i for i, (_, f) in enumerate(parts)])
    return vertices, faces


def _now(go: Any, ep: Any, t: int, color: str, label: str) -> Any:
    """The UAVs of one episode at step ``t`` (where each one ended, once it has)."""
    last = ep.positions.shape[0] - 1
    p = ep.positions[np.minimum(np.minimum(t, [ep.end_step[a] for a in ep.agents]), last), np.arange(len(ep.agents))]
    return go.Scatter3d(x=p[:, 0], y=p[:, 1], z=p[:, 2], mode="markers", legendgroup=label, showlegend=False,
                        marker={"color": color, "size": 4}, hovertext=[f"{label} {a}" for a in ep.agents],
                        hoverinfo="text", name=f"{label} now")


def _slots(go: Any, ep: Any, t: int, color: str, label: str) -> Any:
    """The formation's slots at step ``t`` (open circles; at the leader's last position once it has
    ended), so a follower off its slot shows as a gap between its marker and its circle."""
    from apf_marl.metrics import formation_slots

    slots = formation_slots(ep)
    lead_end = min(ep.end_step[ep.agents[ep.formation_leader]], slots.shape[0] - 1)
    s = np.delete(slots[min(t, lead_end)], ep.formation_leader, axis=0)
    return go.Scatter3d(x=s[:, 0], y=s[:, 1], z=s[:, 2], mode="markers", legendgroup=label, showlegend=False,
                        marker={"color": color, "size": 7, "symbol": "circle-open"}, name=f"{label} slots",
                        hovertext=f"{label}: formation slots", hoverinfo="text")


def _episodes(scenario: Any, specs: list[str], seed: int, max_steps: int | None) -> tuple[Any, list[Any]]:
    import apf_marl
    from apf_marl import policies
    from apf_marl.rollout import run_episode

    episodes, env = [], None
    for spec in specs:
        env = apf_marl.parallel_env(scenario, **({} if max_steps is None else {"max_steps": max_steps}))
        episodes.append(run_episode(env, policies.make(spec, env), seed=seed))
    return env, episodes


def html_replay(scenario: Any, controllers: list[str], seed: int = 0, out: str | Path = "replay.html",
                max_steps: int | None = None, frames: int = 80) -> Path:
    """Fly ``controllers`` (specs, as ``apf-marl eval`` takes them) on one field of ``scenario``
    and write the replay to ``out``; ``frames`` slider positions over the longest episode."""
    out = Path(out)
    replay_figure(scenario, controllers, seed, max_steps, frames).write_html(out, include_plotlyjs=True,
                                                                            full_html=True, auto_play=False)
    return out


def replay_figure(scenario: Any, controllers: list[str], seed: int = 0, max_steps: int | None = None,
                  frames: int = 80) -> Any:
    """The plotly figure of :func:`html_replay`."""
    try:
        import plotly.graph_objects as go
    except ImportError as e:  # pragma: no cover
        raise ImportError("the HTML replay needs plotly: pip install 'apf-marl[viz]'") from e
    from apf_marl.controllers import display_name

    if not controllers:
        raise ValueError("controllers: give at least one")
    env, episodes = _episodes(scenario, controllers, seed, max_steps)
    ep0 = episodes[0]  # goals and obstacles move the same way in every controller's episode (same seed)
    longest = max(ep.positions.shape[0] for ep in episodes)
    steps = np.unique(np.linspace(0, longest - 1, min(frames, longest)).astype(int))
    data, meshes = [], []

    def shift_at(t: int) -> np.ndarray:
        """Each obstacle's displacement from its start at step ``t`` (zeros when they stand still)."""
        track = ep0.obstacle_track
        if track is None:
            return np.zeros((len(env.field_obstacles), 3))
        t = min(t, track.shape[0] - 1)
        return track[t] - track[0]

    def goals_at(t: int) -> np.ndarray:
        track = ep0.goal_track
        return ep0.goals if track is None else track[min(t, track.shape[0] - 1)]

    def obstacle_trace(k: int, v: np.ndarray, f: np.ndarray, shift: np.ndarray, name: str) -> Any:
        w = v + shift
        return go.Mesh3d(x=w[:, 0], y=w[:, 1], z=w[:, 2], i=f[:, 0], j=f[:, 1], k=f[:, 2], color="#9a9a9a",
                         opacity=0.55, flatshading=True, name=name, hoverinfo="name", showlegend=False)

    def goal_trace(t: int) -> Any:
        g = goals_at(t)
        return go.Scatter3d(x=g[:, 0], y=g[:, 1], z=g[:, 2], mode="markers", name="goals",
                            marker={"symbol": "diamond-open", "size": 5, "color": "black"})

    last = int(steps[-1])
    for k, spec in enumerate(env.field_obstacles):
        v, f = obstacle_mesh(spec)
        meshes.append((len(data), v, f, f"{spec.type} #{k}"))
        data.append(obstacle_trace(k, v, f, shift_at(last)[k], f"{spec.type} #{k}"))
    goal_index = len(data)
    data.append(goal_trace(last))
    world_moves = ep0.obstacle_track is not None or ep0.goal_track is not None
    moving = []  # the trace of each controller's current positions, which the frames update
    for c, (spec, ep) in enumerate(zip(controllers, episodes)):
        color, label = _COLORS[c % len(_COLORS)], display_name(spec)
        n_pos = ep.positions.shape[0]
        keep = np.unique(np.linspace(0, n_pos - 1, min(_TRAIL_POINTS, n_pos)).astype(int))
        for i, agent in enumerate(ep.agents):
            p = ep.positions[keep, i]
            data.append(go.Scatter3d(x=p[:, 0], y=p[:, 1], z=p[:, 2], mode="lines", line={"color": color, "width": 4},
                                     name=label, legendgroup=label, showlegend=i == 0,
                                     hovertext=f"{label} {agent}", hoverinfo="text"))
        ends = np.array([ep.positions[min(ep.end_step[a], n_pos - 1), i] for i, a in enumerate(ep.agents)])
        text = [f"{label} {a}: {ep.events[a] or 'flying'} at step {ep.end_step[a]}" for a in ep.agents]
        data.append(go.Scatter3d(x=ends[:, 0], y=ends[:, 1], z=ends[:, 2], mode="markers", legendgroup=label,
                                 marker={"color": color, "size": 6, "symbol": [_MARKERS.get(ep.events[a], "circle")
                                                                               for a in ep.agents]},
                                 name=f"{label} ends", showlegend=False, hovertext=text, hoverinfo="text"))
        moving.append(len(data))
        data.append(_now(go, ep, int(steps[-1]), color, label))
        if ep.formation_offsets is not None:
            moving.append(len(data))
            data.append(_slots(go, ep, int(steps[-1]), color, label))
    figure_frames = []
    for t in steps:
        frame_data = []
        for c, (spec, ep) in enumerate(zip(controllers, episodes)):
            color, label = _COLORS[c % len(_COLORS)], display_name(spec)
            frame_data.append(_now(go, ep, int(t), color, label))
            if ep.formation_offsets is not None:
                frame_data.append(_slots(go, ep, int(t), color, label))
        traces = list(moving)
        if world_moves:  # moving obstacles and targets are redrawn in every frame
            shift = shift_at(int(t))
            frame_data += [obstacle_trace(k, v, f, shift[k], name) for k, (_, v, f, name) in enumerate(meshes)]
            frame_data.append(goal_trace(int(t)))
            traces += [i for i, *_ in meshes] + [goal_index]
        figure_frames.append(go.Frame(data=frame_data, traces=traces, name=str(int(t))))
    slider = {"steps": [{"method": "animate", "label": f"{t * ep0.dt:.0f} s",
                         "args": [[str(int(t))], {"mode": "immediate", "frame": {"duration": 0, "redraw": True}}]}
                        for t in steps], "currentvalue": {"prefix": "t = "}, "active": len(steps) - 1}
    play = {"type": "buttons", "showactive": False, "buttons": [
        {"label": "play", "method": "animate", "args": [None, {"frame": {"duration": 60, "redraw": True},
                                                               "fromcurrent": True}]},
        {"label": "pause", "method": "animate", "args": [[None], {"mode": "immediate", "frame": {"duration": 0}}]}]}
    fig = go.Figure(data=data, frames=figure_frames)
    lo, hi = env.scenario.bounds.min, env.scenario.bounds.max
    fig.update_layout(
        title=f"{env.scenario.name}, seed {seed}: " + ", ".join(display_name(c) for c in controllers),
        scene={"xaxis": {"range": [lo[0], hi[0]], "title": "x [m]"},
               "yaxis": {"range": [lo[1], hi[1]], "title": "y [m]"},
               "zaxis": {"range": [lo[2], hi[2]], "title": "z [m]"}, "aspectmode": "data"},
        sliders=[slider], updatemenus=[play], margin={"l": 0, "r": 0, "t": 40, "b": 0},
    )
    return fig
