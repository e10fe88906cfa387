"""Typed scenario specification, validated from YAML or a dict (see docs/scenarios.md).

Every section is a frozen pydantic model in strict mode: unknown keys, wrong types (``"10"`` for
a number, ``true`` for a count), NaN and infinite literals are rejected with an error that names
the field.  Units are SI; angles in radians; world frame x east, y north, z up.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal, Union

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, model_validator

from apf_marl.world.wind import TURBULENCE_CLIP

__all__ = [
    "AgentSpec",
    "BoundsSpec",
    "BoxSpec",
    "CylinderSpec",
    "CountRange",
    "Interval",
    "NonNegative",
    "Positive",
    "Spec",
    "bind_generators",
    "LinkSpec",
    "ObservationSpec",
    "ObstacleSpec",
    "RewardSpec",
    "Scenario",
    "UShapeSpec",
    "UavSpec",
    "WindSpec",
    "FormationSpec",
    "Motion",
    "RandomWalkMotion",
    "WaypointMotion",
    "GustSpec",
    "TurbulenceSpec",
    "MAX_DT",
]

MAX_DT = 1.0  # s; the largest step the swept collision checks are documented for
MIN_DT = 1.0e-3  # s

# Physical limits (docs/scenarios.md, "Limits"): generous for any real scenario, finite so that no
# step allocates memory or loops in proportion to a value of the spec beyond them.
MAX_COORDINATE = 1.0e6
"""m: every coordinate (bounds, starts, goals, centres) lies in [−1e6, 1e6], every length below 1e6."""
MAX_SPEED = 343.0
"""m/s, the speed of sound: UAV airspeed, each obstacle's and the wind's speed."""
MAX_RATE = 10.0
"""rad/s: turn and climb rates."""
MAX_ACCELERATION = 100.0
"""m/s² (about 10 g)."""
MIN_RADIUS = 0.05
"""m: the smallest UAV radius (the swept obstacle test samples the path every radius/2)."""
MAX_DURATION = 3600.0
"""s: link delay and packet age."""
MAX_STEPS = 10_000_000
MAX_AGENTS = 10_000
MAX_OBSTACLES = 100_000
MAX_SLOTS = 256
"""Neighbor and obstacle slots of the observation."""
MAX_WEIGHT = 1.0e6
"""|reward weight|."""
MAX_LINK_VALUES = 250_000_000
"""Values the link's packet ring may hold (steps kept × UAVs × (6 + message size); 2 GB)."""


def _ordered(pair: list[float]) -> list[float]:
    if pair[0] > pair[1]:
        raise ValueError(f"must be [min, max] with min <= max, got {pair}")
    return pair


def _slower_than_sound(v: list[float]) -> list[float]:
    speed = math.sqrt(sum(x * x for x in v))
    if speed > MAX_SPEED:
        raise ValueError(f"speed {speed:.6g} m/s exceeds the limit of {MAX_SPEED} m/s")
    return v


Coordinate = Annotated[float, Field(ge=-MAX_COORDINATE, le=MAX_COORDINATE)]
Vec2 = Annotated[list[Coordinate], Field(min_length=2, max_length=2)]
Vec3 = Annotated[list[Coordinate], Field(min_length=3, max_length=3)]
Interval = Annotated[list[Coordinate], Field(min_length=2, max_length=2), AfterValidator(_ordered)]
Positive = Annotated[float, Field(gt=0, le=MAX_COORDINATE)]
NonNegative = Annotated[float, Field(ge=0, le=MAX_COORDINATE)]
Velocity = Annotated[list[Annotated[float, Field(ge=-MAX_SPEED, le=MAX_SPEED)]], Field(min_length=3, max_length=3),
                     AfterValidator(_slower_than_sound)]
Duration = Annotated[float, Field(ge=0, le=MAX_DURATION)]
Yaw = Annotated[float, Field(ge=-2 * math.pi, le=2 * math.pi)]
Weight = Annotated[float, Field(ge=-MAX_WEIGHT, le=MAX_WEIGHT)]
CountRange = Annotated[list[Annotated[int, Field(ge=0, le=10_000)]], Field(min_length=2, max_length=2),
                       AfterValidator(_ordered)]
"""[min, max] of a generator's random count (up to 10,000)."""


class Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)


class BoundsSpec(Spec):
    """Axis-aligned world box; leaving it is a failure event."""

    min: Vec3
    max: Vec3

    @model_validator(mode="after")
    def _check(self) -> "BoundsSpec":
        for axis, lo, hi in zip("xyz", self.min, self.max):
            if lo >= hi:
                raise ValueError(f"min must be below max on every axis, got {axis}: {lo} >= {hi}")
        return self


class UavSpec(Spec):
    """One UAV type: control bounds (seed 000 §1) and geometry."""

    speed: Interval = [0.0, 20.0]
    """[v_min, v_max] airspeed, m/s (seed 000 §3: v_max = 20 m/s)."""
    turn_rate: Interval = [-0.5, 0.5]
    """[ω_min, ω_max] heading rate, rad/s."""
    climb_rate: Interval = [-0.5, 0.5]
    """[μ_min, μ_max] flight-path-angle rate, rad/s."""
    flight_path_angle: Interval = [-0.5, 0.5]
    """[γ_min, γ_max], rad, inside (−π/2, π/2)."""
    max_acceleration: Annotated[float, Field(gt=0, le=MAX_ACCELERATION)] | None = None
    """Speed change limit, m/s²; null: the commanded speed is reached within the step."""
    radius: Annotated[float, Field(ge=MIN_RADIUS, le=MAX_COORDINATE)] = 1.0
    """Collision radius, m: UAV–UAV collision below 2·radius, UAV–obstacle below radius."""
    safe_distance: Positive = 10.0
    """L_safe, m: separation below it is a violation (seed 000 §3: 10 m)."""
    goal_radius: Positive = 10.0
    """A UAV within this distance of its goal has reached it, m."""
    sensing_range: Positive = 400.0
    """Obstacles whose clearance is within this range are observed, m (seed 000: ρ0 = 400 m)."""
    kind: Literal["rotary", "fixed_wing"] = "rotary"
    """Airframe: the energy model, and for ``fixed_wing`` the coordinated-turn limit."""
    max_bank: Annotated[float, Field(gt=0, lt=math.pi / 2)] | None = None
    """φ_max, rad (fixed wing, required there): |ω| ≤ g·tan(φ_max)/v, the turn radius never below
    R_min = v²/(g·tan φ_max)."""
    max_bank_rate: Annotated[float, Field(gt=0, le=MAX_RATE)] | None = None
    """A fixed wing's roll-rate limit, rad/s (optional): the bank angle φ_b (tan φ_b = ω v / g)
    changes by at most this · dt per step, from wings level at the start.  None: at once."""

    @model_validator(mode="after")
    def _check(self) -> "UavSpec":
        if self.kind == "fixed_wing":
            if self.max_bank is None:
                raise ValueError("max_bank: a fixed-wing UAV needs its bank-angle limit (rad, in (0, pi/2))")
            if self.speed[0] <= 0:
                raise ValueError(f"speed: a fixed-wing UAV needs v_min > 0 (it cannot hover), got {self.speed[0]}")
        elif self.max_bank is not None:
            raise ValueError("max_bank: only a fixed_wing UAV has a bank-angle limit (kind is rotary)")
        if self.max_bank_rate is not None and self.kind != "fixed_wing":
            raise ValueError("max_bank_rate: only a fixed_wing UAV has a roll-rate limit (kind is rotary)")
        if self.speed[0] < 0:
            raise ValueError(f"speed: v_min must be >= 0, got {self.speed[0]}")
        if self.speed[1] <= 0:
            raise ValueError(f"speed: v_max must be > 0, got {self.speed[1]}")
        if self.speed[1] > MAX_SPEED:
            raise ValueError(f"speed: v_max must be <= {MAX_SPEED} m/s (the speed of sound), got {self.speed[1]}")
        for name in ("turn_rate", "climb_rate"):
            rates = getattr(self, name)
            if max(abs(rates[0]), abs(rates[1])) > MAX_RATE:
                raise ValueError(f"{name} must lie in [-{MAX_RATE}, {MAX_RATE}] rad/s, got {rates}")
        lo, hi = self.flight_path_angle
        if lo <= -math.pi / 2 or hi >= math.pi / 2:
            raise ValueError(f"flight_path_angle must lie inside (-pi/2, pi/2), got {[lo, hi]}")
        if self.safe_distance < self.radius:
            raise ValueError(
                f"safe_distance ({self.safe_distance}) must be >= radius ({self.radius})"
            )
        return self


class WaypointMotion(Spec):
    """Fly through ``points`` in turn at a constant ``speed``; after the last, start again
    (``loop``) or stop there."""

    type: Literal["waypoints"]
    points: Annotated[list[Vec3], Field(min_length=1, max_length=10_000)]
    speed: Annotated[float, Field(gt=0, le=MAX_SPEED)]
    loop: bool = True


class RandomWalkMotion(Spec):
    """Move at a constant ``speed`` in the horizontal plane with a heading that random-walks:
    ψ ← ψ + ``turn_sigma``·√dt·N(0, 1) each step (rad/√s), from a uniform initial heading, both
    drawn from the reset seed; reflected at the world bounds."""

    type: Literal["random_walk"]
    speed: Annotated[float, Field(gt=0, le=MAX_SPEED)]
    turn_sigma: Annotated[float, Field(ge=0, le=100.0)] = 0.1


Motion = Annotated[Union[WaypointMotion, RandomWalkMotion], Field(discriminator="type")]
"""A seeded motion law for a goal or an obstacle (``world.motion``)."""


class _Moving(Spec):
    velocity: Velocity = [0.0, 0.0, 0.0]
    """Constant velocity, m/s, reflected at the world bounds."""
    motion: Motion | None = None
    """Waypoints or a random walk instead of the constant velocity."""

    @model_validator(mode="after")
    def _one_motion(self) -> "_Moving":
        if self.motion is not None and any(self.velocity):
            raise ValueError("give either velocity (constant) or motion, not both")
        return self


class AgentSpec(Spec):
    """One UAV's mission."""

    start: Vec3
    goal: Vec3
    goal_velocity: Velocity = [0.0, 0.0, 0.0]
    """The goal's constant velocity, m/s, reflected at the world bounds (a moving target)."""
    goal_motion: Motion | None = None
    """Waypoints or a random walk of the goal instead of a constant velocity."""
    heading: Annotated[float, Field(ge=-math.pi, le=math.pi)] | None = None
    """Initial heading φ, rad, in [−π, π]; null: pointing at the goal."""
    speed: NonNegative | None = None
    """Initial airspeed, m/s; null: v_max."""
    name: str | None = None
    """Agent id; null: ``uav_<index>``."""

    @model_validator(mode="after")
    def _one_goal_motion(self) -> "AgentSpec":
        if self.goal_motion is not None and any(self.goal_velocity):
            raise ValueError("give either goal_velocity (constant) or goal_motion, not both")
        return self

    @property
    def goal_moves(self) -> bool:
        return self.goal_motion is not None or any(self.goal_velocity)


class _ObstacleBase(_Moving):
    pass


class CylinderSpec(_ObstacleBase):
    """Vertical cylinder of finite height (seed 000 terrain obstacles)."""

    type: Literal["cylinder"]
    center: Vec2
    radius: Positive
    height: Interval
    """[z0, z1], m."""

    @model_validator(mode="after")
    def _check(self) -> "CylinderSpec":
        if self.height[0] >= self.height[1]:
            raise ValueError(f"height must be [z0, z1] with z0 < z1, got {self.height}")
        return self


class BoxSpec(_ObstacleBase):
    """Box yawed about +z."""

    type: Literal["box"]
    center: Vec3
    size: Annotated[list[Positive], Field(min_length=3, max_length=3)]
    yaw: Yaw = 0.0


class UShapeSpec(_ObstacleBase):
    """U-shaped obstacle: three walls kept as one obstacle.

    ``center`` is the centre of its bounding box (``depth`` along the local x, ``width`` along
    the local y); at yaw 0 the U opens toward +x and its base lies at the −x end.
    """

    type: Literal["u_shape"]
    center: Vec2
    width: Positive
    depth: Positive
    thickness: Positive
    height: Interval
    yaw: Yaw = 0.0

    @model_validator(mode="after")
    def _check(self) -> "UShapeSpec":
        if self.height[0] >= self.height[1]:
            raise ValueError(f"height must be [z0, z1] with z0 < z1, got {self.height}")
        if 2 * self.thickness >= self.width:
            raise ValueError(
                f"thickness ({self.thickness}) must be below width / 2 ({self.width / 2})"
            )
        if self.thickness >= self.depth:
            raise ValueError(f"thickness ({self.thickness}) must be below depth ({self.depth})")
        return self


ObstacleSpec = Annotated[Union[CylinderSpec, BoxSpec, UShapeSpec], Field(discriminator="type")]


class LinkSpec(Spec):
    """Inter-UAV data link (seed 000 §2.1)."""

    delay: Duration = 0.1
    """Latency, s (seed 000: 100 ms); any non-negative value."""
    drop: Annotated[float, Field(ge=0, le=1)] = 0.0
    """Independent packet-loss probability."""
    range: Positive | None = None
    """Communication range, m; null: unlimited."""
    message_size: Annotated[int, Field(ge=0, le=64)] = 4
    """Message slots appended to each action and broadcast with the state."""
    max_age: Annotated[float, Field(gt=0, le=MAX_DURATION)] = 5.0
    """A neighbor's last packet older than this is reported invalid, s (>= delay)."""

    @model_validator(mode="after")
    def _check(self) -> "LinkSpec":
        if self.max_age < self.delay:
            raise ValueError(f"max_age ({self.max_age}) must be >= delay ({self.delay})")
        return self


Speed = Annotated[float, Field(ge=0, le=MAX_SPEED)]
Length = Annotated[float, Field(gt=0, le=MAX_COORDINATE)]


class GustSpec(Spec):
    """1 − cos discrete gusts (MIL-F-8785C §3.7.3), per UAV, seeded by the reset seed."""

    rate: Annotated[float, Field(ge=0, le=100.0)] = 0.0
    """Gust onsets per second (mean; 0: no gusts)."""
    amplitude: Speed = 0.0
    """V_m, the gust's peak speed, m/s."""
    length: Length = 100.0
    """d_m, the gust gradient length, m: a gust lasts 2 d_m / ``airspeed``."""


class TurbulenceSpec(Spec):
    """Dryden turbulence (MIL-F-8785C), per UAV, seeded by the reset seed."""

    intensity: Annotated[list[Speed], Field(min_length=3, max_length=3)] = [0.0, 0.0, 0.0]
    """[σ_u, σ_v, σ_w], m/s: longitudinal (along the heading), lateral, vertical (0: none)."""
    scale: Annotated[list[Length], Field(min_length=3, max_length=3)] = [200.0, 200.0, 200.0]
    """[L_u, L_v, L_w], the scale lengths, m."""


class WindSpec(Spec):
    """The wind added to every UAV's ground velocity: a constant, gusts and turbulence
    (apf_marl/world/wind.py; docs/scenarios.md, "Wind")."""

    velocity: Velocity = [0.0, 0.0, 0.0]
    """The constant part, m/s."""
    gusts: GustSpec = GustSpec()
    turbulence: TurbulenceSpec = TurbulenceSpec()
    airspeed: Annotated[float, Field(gt=0, le=MAX_SPEED)] | None = None
    """V at which the turbulence filters and gusts are met, m/s; default the UAV's v_max."""

    def max_speed(self) -> float:
        """A bound on the wind speed any UAV meets: ‖velocity‖ + gusts.amplitude + 5‖intensity‖
        (turbulence is clipped at 5σ)."""
        return (math.sqrt(sum(v * v for v in self.velocity)) + self.gusts.amplitude
                + TURBULENCE_CLIP * math.sqrt(sum(x * x for x in self.turbulence.intensity)))

    @model_validator(mode="after")
    def _check(self) -> "WindSpec":
        bound = self.max_speed()
        if bound > MAX_SPEED:
            raise ValueError(f"the wind's bound |velocity| + gusts.amplitude + {TURBULENCE_CLIP:g}·|intensity| = "
                             f"{bound:.6g} m/s exceeds the limit of {MAX_SPEED} m/s")
        return self


class ObservationSpec(Spec):
    """Observation slot counts."""

    neighbors: Annotated[int, Field(ge=0, le=MAX_SLOTS)] | None = None
    """K nearest neighbors reported; null: min(n_agents − 1, 6)."""
    obstacles: Annotated[int, Field(ge=0, le=MAX_SLOTS)] = 8
    """M nearest sensed obstacles reported."""


class RewardSpec(Spec):
    """Per-step reward weights (see docs/env.md)."""

    progress: Weight = 1.0
    """Times the reduction of goal distance, in units of v_max·dt."""
    goal: Weight = 100.0
    """On reaching the goal."""
    collision: Weight = -100.0
    """On a collision or leaving the bounds."""
    separation: Weight = -1.0
    """Per step with a neighbor closer than ``buffer`` (L_safe unless set)."""
    clearance: Weight = 0.0
    """Per step with an obstacle closer than ``buffer`` (L_safe unless set; off by default: the
    training fields of learned policies turn it on)."""
    buffer: Positive | None = None
    """The distance, m, within which ``separation`` and ``clearance`` charge a step (None: the
    UAV's ``safe_distance``, L_safe).  Wider than L_safe, it charges a policy before it breaks
    the safety distance; scoring always keeps L_safe."""
    intrusion: Weight = 0.0
    """Per step with an obstacle or a neighbor closer than L_safe (``uav.safe_distance``), on top
    of ``separation`` and ``clearance`` (off by default): with a ``buffer``, a dearer inner tier."""
    control: Weight = -0.01
    """Times the mean square of the normalised turn and climb commands."""
    time: Weight = 0.0
    """Per step of a UAV still flying, whatever it does (off by default): a cost of time, so that
    hovering short of the goal costs more than the discount alone charges."""
    heading: Weight = 0.0
    """Times the heading change of the step, |Δψ| in radians (off by default): over a mission it
    charges the ``heading_change`` metric itself, small turns as much as large ones (``control``
    squares the command, so it barely sees a weave of small turns)."""
    overspeed: Weight = 0.0
    """Times the airspeed beyond the one whose tightest turn fits in the clearance left outside
    L_safe, max(0, v − ω_max·(d − L_safe)) / v_max with d the nearest obstacle surface (off by
    default): a charge on flying into a corner faster than the turn-rate limit can turn away,
    which the UAV stops paying by slowing, not by staying out of the zone."""


GeneratorSpec: Any  # declared only: bound by bind_generators, so Scenario waits for it
"""A random-field generator drawing agents and obstacles at every reset: the union, on ``type``,
of every generator's spec (``apf_marl.scenarios.generators``; bound by :func:`bind_generators`)."""


def bind_generators(specs: tuple[type, ...]) -> None:
    """Make ``Scenario.generator`` the discriminated union of ``specs`` (called once, by
    ``apf_marl.scenarios``, after the generator modules are imported: they build on this module)."""
    globals()["GeneratorSpec"] = Annotated[Union[specs], Field(discriminator="type")]
    Scenario.model_rebuild(force=True)


class FormationSpec(Spec):
    """A V formation in the leader's frame (seed 004): follower k (1, 2, ... in agent order,
    the leader left out) flies at rank r = ⌈k/2⌉ behind the leader, on its left for odd k, at
    (−r·spacing·cos(angle), ±r·spacing·sin(angle), 0) in the frame of the leader's heading."""

    leader: Annotated[int, Field(ge=0, le=MAX_AGENTS)] = 0
    """Index of the leader in the agent list."""
    spacing: Annotated[float, Field(gt=0, le=MAX_COORDINATE)] = 50.0
    """Distance between neighbouring slots along a wing, m (seed 004: formation distance 50 m)."""
    angle_deg: Annotated[float, Field(gt=0, lt=90)] = 30.0
    """Half-angle of the V from the leader's tail, degrees (ours)."""
    tolerance: Annotated[float, Field(gt=0, le=MAX_COORDINATE)] = 10.0
    """A follower within this of its slot is in formation, m (``formation_time``)."""
    frame: Literal["leader", "world"] = "leader"
    """``leader``: the V turns with the leader's heading (seed 004); ``world``: it keeps pointing
    east (+x), the fixed relative positions r_ij of consensus formation control (seed 001 eq. 10)."""

    def offsets(self, n_agents: int) -> list[list[float]]:
        """Each agent's slot in the leader's frame (the leader's is 0)."""
        out, k = [], 0
        a = math.radians(self.angle_deg)
        for i in range(n_agents):
            if i == self.leader:
                out.append([0.0, 0.0, 0.0])
                continue
            k += 1
            rank, side = (k + 1) // 2, (1.0 if k % 2 else -1.0)
            out.append([-rank * self.spacing * math.cos(a), side * rank * self.spacing * math.sin(a), 0.0])
        return out


class Scenario(Spec):
    """A complete scenario: world, UAV type, missions, link, wind and env settings."""

    name: str
    description: str = ""
    dt: Annotated[float, Field(ge=MIN_DT, le=MAX_DT)] = 0.1
    max_steps: Annotated[int, Field(gt=0, le=MAX_STEPS)] = 6000
    bounds: BoundsSpec
    uav: UavSpec = UavSpec()
    agents: Annotated[list[AgentSpec], Field(min_length=1, max_length=MAX_AGENTS)] | None = None
    obstacles: Annotated[list[ObstacleSpec], Field(max_length=MAX_OBSTACLES)] = []
    link: LinkSpec = LinkSpec()
    wind: WindSpec = WindSpec()
    observation: ObservationSpec = ObservationSpec()
    rewards: RewardSpec = RewardSpec()
    generator: GeneratorSpec | None = None  # noqa: F821 (bound by bind_generators)
    formation: FormationSpec | None = None
    """A V formation the agents are to fly (seed 004; the formation metrics read it)."""

    @model_validator(mode="after")
    def _check(self) -> "Scenario":
        if self.formation is not None and self.formation.leader >= self.n_agents:
            raise ValueError(f"formation.leader: {self.formation.leader} is not an agent index "
                             f"(0..{self.n_agents - 1})")
        if self.agents is None and self.generator is None:
            raise ValueError("a scenario needs 'agents' (at least one) or a 'generator'")
        if self.agents is not None and self.generator is not None:
            raise ValueError("give either 'agents' or a 'generator', not both")
        kept = min(math.floor(self.link.max_age / self.dt), self.max_steps) + 2
        values = kept * self.n_agents * (6 + self.link.message_size)
        if values > MAX_LINK_VALUES:
            raise ValueError(f"link.max_age: the link would keep {kept} steps x {self.n_agents} UAVs x "
                             f"{6 + self.link.message_size} values ({values:.3g}, over {MAX_LINK_VALUES:.3g}); "
                             "shorten link.max_age or max_steps, or lengthen dt")
        return self

    @property
    def n_agents(self) -> int:
        return len(self.agents) if self.agents is not None else getattr(self.generator, "n_uavs", 1)

    @property
    def agent_names(self) -> list[str]:
        if self.agents is None:
            return [f"uav_{i}" for i in range(self.n_agents)]
        return [a.name or f"uav_{i}" for i, a in enumerate(self.agents)]
