"""v_formation: seed 004's fixed-wing V formation — leader–follower with a virtual V structure,
σ-norm inter-agent repulsion and minimum-turn-radius obstacle avoidance.

Seed 004's equations are images that did not survive the conversion; the construction follows
what its text says and the sources it cites (docs/controllers/v_formation.md):

- **Roles and the virtual structure** (seed 004 §2–3): the scenario's ``formation`` names the
  leader and each follower's slot in the leader's frame.  The leader broadcasts message slot 0 =
  +1 (followers −1), so a follower finds the leader among its neighbors over the link; the slot is
  p_L + R(ψ_L)·offset with the leader's dead-reckoned position and its ground track ψ_L.
- **Leader**: toward its goal.  **Follower**: velocity command v_d = v_L + k_slot·(slot − p)
  (the attraction between the virtual and the real member, seed 004 eq. 7), its correction capped
  at ``slot_speed``; without the leader in sight, toward its own goal.
- **Inter-agent repulsion** (seed 004 eq. 10, after Olfati-Saber 2006): with the σ-norm
  ‖z‖_σ = (√(1 + ε‖z‖²) − 1)/ε, a neighbor closer than ``repulsion_reach`` critical distances pushes with
  k_rep_agents · csch(‖z‖_σ / ‖d_c‖_σ) (d_c the critical distance, L_safe), along z away from it.
- **Obstacle avoidance with minimum-turn-radius circles** (seed 004 §3.3, static and moving
  obstacles): in the frame moving with the obstacle, if the straight relative path within the
  look-ahead enters its safety circle (radius + L_safe + margin), the UAV turns as hard as it can
  — toward the side whose minimum-turn-radius circle (R_min = v²/(g tan φ_max), centred R_min to
  the left or right of the UAV) lies farther from the obstacle — and keeps that side until the
  path is clear.  The world's coordinated-turn limit flies that turn at exactly R_min.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from apf_marl.controllers import forces
from apf_marl.controllers.base import Controller
from apf_marl.controllers.formation import FormationRoles
from apf_marl.controllers.params import ApfParams, ControllerError
from apf_marl.controllers.perception import Perception

__all__ = ["VFormation", "VFormationParams", "sigma_norm", "sigma_repulsion"]

G = 9.81


@dataclass(frozen=True)
class VFormationParams(ApfParams):
    """configs/apf_seed000.yaml ``v_formation`` (seed 004's Table 2 is an image: values ours)."""

    slot_gain: float
    slot_speed: float
    agent_repulsion: float
    sigma_epsilon: float
    look_ahead: float
    avoidance_margin: float
    cruise_speed: float
    repulsion_reach: float
    orbit_rule: float = 1.0
    pass_behind: float = 1.0
    slow_final_approach: float = 1.0


def sigma_norm(z: np.ndarray, epsilon: float) -> np.ndarray:
    """‖z‖_σ = (√(1 + ε‖z‖²) − 1)/ε (Olfati-Saber 2006, eq. 8), over the last axis."""
    return (np.sqrt(1.0 + epsilon * (z * z).sum(axis=-1)) - 1.0) / epsilon


def sigma_repulsion(rel: np.ndarray, critical: float, reach: float, gain: float, epsilon: float) -> np.ndarray:
    """The push on a UAV from neighbors at ``rel (..., K, 3)`` (neighbor − UAV): gain ·
    csch(‖z‖_σ/‖d_c‖_σ) away from each one closer than ``reach``; ``(..., 3)``."""
    d = np.sqrt((rel * rel).sum(axis=-1))
    scale = sigma_norm(np.array([critical, 0.0, 0.0]), epsilon)
    x = np.maximum(sigma_norm(rel, epsilon) / scale, 1e-6)
    mag = np.where(d < reach, gain / np.sinh(x), 0.0)
    away = -rel / np.maximum(d, 1e-9)[..., None]
    return (mag[..., None] * away).sum(axis=-2)


class VFormation(Controller):
    """Seed 004's V formation (module doc); needs a scenario ``formation`` and one message slot."""

    name = "v_formation"
    Params = VFormationParams

    def __init__(self, env=None, **kwargs) -> None:
        super().__init__(env, **kwargs)
        f = self.scenario.formation
        if f is None:
            raise ControllerError("v_formation: the scenario has no formation section (docs/scenarios.md)")
        if self.layout.message_size < 1:
            raise ControllerError("v_formation: needs link.message_size >= 1 (the leader's flag)")
        self.roles = FormationRoles(self.scenario, f)
        self.tan_bank = math.tan(self.scenario.uav.max_bank) if self.scenario.uav.max_bank else None

    def _leader_of(self, p: Perception, i: int) -> tuple[np.ndarray, np.ndarray] | None:
        """The leader's dead-reckoned position (relative) and velocity, from the neighbor whose
        message flag says leader; None when it is not among the received packets."""
        if not p.nb_position.shape[1]:
            return None
        flags = p.nb_message[i, :, 0]
        rows = np.flatnonzero(p.nb_valid[i] & (flags > 0.5))
        if not rows.size:
            return None
        k = rows[0]
        return p.nb_position[i, k], p.nb_velocity[i, k]

    def _avoidance(self, p: Perception, i: int, mem: dict) -> np.ndarray | None:
        """A hard-turn direction (unit, horizontal) when the path meets an obstacle, else None."""
        c = self.params
        g = p.obstacles
        if not g.any:
            mem["side"] = 0.0
            return None
        valid = g.valid[i]
        centers = g.center[i, valid, :2]
        radius = g.horizontal_radius()[i, valid] + c.safe_distance + c.avoidance_margin
        velocity = g.velocity[i, valid, :2]
        v = p.velocity[i, :2]
        rel_v = v[None, :] - velocity  # UAV relative to each obstacle
        speed = np.maximum(np.hypot(rel_v[:, 0], rel_v[:, 1]), 1e-9)
        along, across2, entry = forces.ray_circle_entry(centers, radius, rel_v, speed)
        inside = np.hypot(centers[:, 0], centers[:, 1]) < radius
        hits = inside | ((along > 0) & (across2 < radius**2) & (entry < speed * c.look_ahead))
        if not hits.any():
            mem["side"] = 0.0
            return None
        k = int(np.argmin(np.where(hits, np.hypot(centers[:, 0], centers[:, 1]) - radius, np.inf)))
        heading = float(p.heading[i])
        left = np.array([-math.sin(heading), math.cos(heading)])
        side = mem.get("side", 0.0)
        if side == 0.0:
            static = float(np.hypot(*velocity[k])) < 1e-6
            if static or not c.pass_behind:  # static: the turning circle farther from it (seed 004 §3.3)
                v_now = max(float(p.speed[i]), 1e-3)
                r_min = v_now**2 / (G * self.tan_bank) if self.tan_bank else 0.0
                left_far = np.hypot(*(r_min * left - centers[k]))
                right_far = np.hypot(*(-r_min * left - centers[k]))
                side = 1.0 if left_far >= right_far else -1.0
            else:  # moving: turn the relative velocity away from it, so the UAV passes behind it (ours)
                cross = rel_v[k, 0] * centers[k, 1] - rel_v[k, 1] * centers[k, 0]
                side = -1.0 if cross > 0 else 1.0
            mem["side"] = side
        return np.array([*(side * left), 0.0])

    def _out_of_orbit(self, p: Perception, i: int) -> np.ndarray | None:
        """A fixed wing cannot reach a goal inside one of its two minimum-turn-radius circles
        (centred R_min to its left and right): turning at R_min it would orbit the goal for ever.
        There it flies straight on until the goal lies outside both (ours; Dubins' criterion)."""
        if not self.tan_bank or not self.params.orbit_rule:
            return None
        v = max(float(p.speed[i]), 1e-3)
        r_min = v * v / (G * self.tan_bank)
        goal = p.goal[i, :2]
        heading = np.array([math.cos(p.heading[i]), math.sin(p.heading[i])])
        left = np.array([-heading[1], heading[0]])
        inside = min(np.hypot(*(goal - r_min * left)), np.hypot(*(goal + r_min * left))) < r_min
        return np.array([*heading, 0.0]) if inside else None

    def _plan(self, p: Perception, i: int, agent: str, mem: dict) -> tuple[np.ndarray, float]:
        """Agent ``i``'s force (direction and size for the command law) and its role flag."""
        c = self.params
        v_max = float(self.high[0])
        me = self.roles.index.get(agent, i)
        role = 1.0 if me == self.roles.leader else -1.0
        desired = None
        if role < 0:
            leader = self._leader_of(p, i)
            if leader is not None:
                rel_l, v_l = leader
                psi = math.atan2(v_l[1], v_l[0])
                slot = rel_l + FormationRoles.turned(self.roles.offsets[me], psi)
                correction = c.slot_gain * slot
                size = float(np.linalg.norm(correction))
                if size > c.slot_speed:
                    correction *= c.slot_speed / size
                desired = v_l + correction
        if desired is None:  # the leader, or a follower without it: toward the goal at cruise
            goal, distance = forces.unit(p.goal[i][None])
            speed = c.cruise_speed
            v_min = float(self.low[0])
            near = self.tan_bank and float(distance[0]) < 4.0 * v_min**2 / (G * self.tan_bank)
            if c.slow_final_approach and role < 0 and near:
                speed = v_min  # the last approach at the tightest turn radius (ours)
            desired = goal[0] * speed
            orbit = self._out_of_orbit(p, i)
            if orbit is not None:
                desired = orbit * speed
        if p.nb_position.shape[1]:
            nb = p.nb_position[i][p.nb_valid[i]]
            if len(nb):
                critical = self.scenario.uav.safe_distance
                desired = desired + sigma_repulsion(nb[None], critical, c.repulsion_reach * critical,
                                                    c.agent_repulsion, c.sigma_epsilon)[0]
        turn = self._avoidance(p, i, mem)
        if turn is not None:
            return turn * c.force_saturation, role
        size = float(np.linalg.norm(desired))
        direction = desired / max(size, 1e-9)
        return direction * c.force_saturation * min(1.0, size / v_max), role

    def act_batch(self, observations: np.ndarray, agents: list[str]) -> np.ndarray:
        c = self.params
        p = Perception.from_batch(observations, self.layout, compensate=True)
        n = observations.shape[0]
        force, role = np.zeros((n, 3)), np.zeros(n)
        for i, a in enumerate(agents):
            mem = self.memory.setdefault(a, {})
            force[i], role[i] = self._plan(p, i, a, mem)
        turn = np.array([self.memory[a].get("turn", 0.0) if c.turn_memory else 0.0 for a in agents])
        out = np.zeros((n, self.action_size), dtype=np.float32)
        out[:, :3] = forces.force_to_action(force, p.heading, p.gamma, self.low, self.high, self.gamma_bounds,
                                            self.response_time, c.force_saturation, turn, p.speed, self.speed_gain)
        out[:, 3] = role
        for a, side in zip(agents, turn.tolist()):
            self.memory[a]["turn"] = side
        return out
