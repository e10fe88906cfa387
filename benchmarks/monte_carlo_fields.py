"""Statistics of the frozen ``monte_carlo_5km`` fields, as documented in docs/scenarios.md.

    python benchmarks/monte_carlo_fields.py [--seeds 300]

For reset seeds 0 .. N-1: obstacle counts, start-goal distance, how often the straight
start-goal segment meets an obstacle (comes within the UAV radius of one) and how often it
enters the U-shape's cavity (the region enclosed by its three walls), and how often it does
so through the open mouth, flying into the U's pocket (the trap of seed 000 §3.4).
"""

from __future__ import annotations

import argparse

import numpy as np

import apf_marl
from apf_marl.world.geometry import rotate_z


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, default=300)
    args = parser.parse_args()
    env = apf_marl.parallel_env("monte_carlo_5km")
    meets = enters = mouth = 0
    n_cyl, dist = [], []
    for seed in range(args.seeds):
        env.reset(seed=seed)
        a = env.field_agents[0]
        start, goal = np.array(a.start), np.array(a.goal)
        dist.append(np.linalg.norm(goal - start))
        line = start + np.linspace(0, 1, int(dist[-1]) + 1)[:, None] * (goal - start)
        clearance, _ = env.world.obstacles.signed_distance(line)
        meets += bool((clearance < env.scenario.uav.radius).any())
        u = next(o for o in env.field_obstacles if o.type == "u_shape")
        local = rotate_z(line - [u.center[0], u.center[1], 0.0], np.float64(-u.yaw))
        in_cavity = ((local[:, 0] > -u.depth / 2 + u.thickness) & (local[:, 0] < u.depth / 2)
                     & (np.abs(local[:, 1]) < u.width / 2 - u.thickness)
                     & (line[:, 2] >= u.height[0]) & (line[:, 2] <= u.height[1]))
        enters += bool(in_cavity.any())
        if in_cavity.any():
            first = int(np.argmax(in_cavity))
            mouth += bool(first > 0 and local[first - 1, 0] >= u.depth / 2 - 1.0)
        n_cyl.append(sum(o.type == "cylinder" for o in env.field_obstacles))
    n = args.seeds
    print(f"monte_carlo_5km (monte_carlo_5km_v1), seeds 0..{n - 1}")
    print(f"  cylinders per field: mean {np.mean(n_cyl):.1f}, min {min(n_cyl)}, max {max(n_cyl)}")
    print(f"  start-goal distance: mean {np.mean(dist):.0f} m, min {min(dist):.0f}, max {max(dist):.0f}")
    print(f"  straight line meets an obstacle: {meets}/{n} = {100 * meets / n:.1f} %")
    print(f"  straight line enters the U cavity: {enters}/{n} = {100 * enters / n:.1f} %")
    print(f"  ... of which through its open mouth (a trap for plain APF): {mouth}/{n} = {100 * mouth / n:.1f} %")


if __name__ == "__main__":
    main()
