"""3D frames of UAVs, their trails, goals and obstacles (matplotlib; the ``viz`` extra)."""

from __future__ import annotations

from typing import Any

import numpy as np

from apf_marl.scenarios.spec import Scenario
from apf_marl.world.geometry import rotate_z
from apf_marl.world.obstacles import u_shape_boxes

__all__ = ["Renderer"]

_FACES = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 3, 7, 4)]


def _box_faces(center: np.ndarray, half: np.ndarray, yaw: float) -> list[np.ndarray]:
    signs = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                      [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], dtype=float)
    corners = rotate_z(signs * half, np.float64(yaw)) + center
    return [corners[list(f)] for f in _FACES]


class Renderer:
    """Draws one frame per call; ``human`` shows it in a window, otherwise returns RGB arrays."""

    def __init__(self, scenario: Scenario, human: bool = False, size: tuple[int, int] = (640, 480)) -> None:
        try:
            import matplotlib

            if not human:
                matplotlib.use("Agg", force=False)
            import matplotlib.pyplot as plt
            from mpl_toolkits.mplot3d.art3d import Poly3DCollection
        except ImportError as e:  # pragma: no cover - depends on the install
            raise ImportError(
                "rendering needs matplotlib: pip install 'apf-marl[viz]'"
            ) from e
        self._plt = plt
        self._poly = Poly3DCollection
        self.human = human
        self.scenario = scenario
        dpi = 100
        if human:
            plt.ion()
            self.fig = plt.figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
        else:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure

            self.fig = Figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
            FigureCanvasAgg(self.fig)
        self.ax = self.fig.add_subplot(111, projection="3d")

    def _draw_obstacles(self, specs: list[Any]) -> None:
        ax = self.ax
        for s in specs:
            if s.type == "cylinder":
                theta = np.linspace(0, 2 * np.pi, 24)
                z = np.array(s.height)
                tt, zz = np.meshgrid(theta, z)
                ax.plot_surface(s.center[0] + s.radius * np.cos(tt), s.center[1] + s.radius * np.sin(tt),
                                zz, color="tab:gray", alpha=0.35, linewidth=0)
                continue
            if s.type == "box":
                faces = _box_faces(np.array(s.center), np.array(s.size) / 2, s.yaw)
            else:
                z0, z1 = s.height
                centers, halves = u_shape_boxes(s.width, s.depth, s.thickness, z1 - z0)
                origin = np.array([s.center[0], s.center[1], (z0 + z1) / 2])
                faces = []
                for c, h in zip(rotate_z(centers, np.float64(s.yaw)), halves):
                    faces += _box_faces(origin + c, h, s.yaw)
            ax.add_collection3d(self._poly(faces, facecolor="tab:brown", alpha=0.35, edgecolor="k", linewidth=0.2))

    def draw(self, world: Any, trails: list[np.ndarray], obstacle_specs: list[Any]) -> np.ndarray:
        ax = self.ax
        ax.cla()
        lo, hi = self.scenario.bounds.min, self.scenario.bounds.max
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_zlim(lo[2], hi[2])
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
        moved = obstacle_specs
        if world.obstacles.moving:  # draw moving obstacles where they are now
            moved = [s.model_copy(update={"center": list(world.obstacles.center[i][: len(s.center)])})
                     if s.type != "cylinder" else
                     s.model_copy(update={"center": list(world.obstacles.center[i][:2])})
                     for i, s in enumerate(obstacle_specs)]
        self._draw_obstacles(moved)
        path = np.stack(trails)  # (T, N, 3)
        colors = self._plt.cm.tab10(np.arange(world.n) % 10)
        for i in range(world.n):
            ax.plot(path[:, i, 0], path[:, i, 1], path[:, i, 2], color=colors[i], linewidth=1.0)
        ax.scatter(*world.position.T, c=colors, s=20, depthshade=False)
        ax.scatter(*world.goal.T, c=colors, marker="*", s=60, depthshade=False)
        ax.set_title(f"{self.scenario.name}  t = {world.time:.1f} s")
        self.fig.canvas.draw()
        frame = np.asarray(self.fig.canvas.buffer_rgba())[..., :3].copy()
        if self.human:
            self._plt.pause(1.0 / 30)
        return frame

    def close(self) -> None:
        if self.human:
            self._plt.close(self.fig)
        self.fig.clear()
