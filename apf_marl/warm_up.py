"""``python -m apf_marl.warm_up``: compile the numba kernels into numba's on-disk cache.

``make`` runs it once after installing, so that later processes (the demo's workers, the tests)
load the kernels instead of compiling them (~15 s).  Without numba it does nothing.
"""

from __future__ import annotations

import time

from apf_marl import _jit

__all__ = ["warm_up"]


def warm_up() -> float:
    """Fly a few steps through scenes that use every kernel (boxes and U-shapes, moving
    obstacles, several UAVs) and compute a learned policy's inputs once (its range rays
    included); returns the seconds spent."""
    from apf_marl import parallel_env, policies
    from apf_marl.rollout import run_episode

    t0 = time.perf_counter()
    if _jit.ENABLED:
        for scenario, controller in (("complex_u_clutter", "a_apf"), ("complex_u_clutter", "negotiated_apf"),
                                     ("crossing_3uav", "negotiated_apf"), ("monte_carlo_5km", "t_apf")):
            env = parallel_env(scenario)
            run_episode(env, policies.make(controller, env), seed=0, max_steps=5)
        from apf_marl.training.features import PolicyFeatures  # a learned policy's inputs, range rays included

        env = parallel_env("complex_u_clutter")
        obs, _ = env.reset(seed=0)
        PolicyFeatures(env.layout, env.scenario, bounds=True, surface=True)(obs[env.possible_agents[0]][None])
    return time.perf_counter() - t0


if __name__ == "__main__":
    if _jit.ENABLED:
        print(f"apf_marl: compiled kernels ready in the numba cache ({warm_up():.1f} s)")
    else:
        print("apf_marl: numba not installed or APF_MARL_JIT=0; the numpy code runs, nothing to compile")
