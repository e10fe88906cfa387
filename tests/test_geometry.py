"""Clearance queries against brute-force surface sampling (hypothesis property tests)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from apf_marl.scenarios import build_obstacles
from apf_marl.scenarios.spec import BoxSpec, CylinderSpec, UShapeSpec
from apf_marl.world.geometry import rotate_z
from apf_marl.world.obstacles import u_shape_boxes

coord = st.floats(-60.0, 60.0, allow_nan=False)
point = st.tuples(coord, coord, st.floats(-20.0, 80.0, allow_nan=False))
size = st.floats(2.0, 30.0, allow_nan=False)
yaw = st.floats(-np.pi, np.pi, allow_nan=False)
GRID = 41


def box_surface(center, half, yaw_):
    u = np.linspace(-1.0, 1.0, GRID)
    a, b = np.meshgrid(u, u)
    a, b = a.ravel(), b.ravel()
    faces = []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            f = np.zeros((a.size, 3))
            others = [k for k in range(3) if k != axis]
            f[:, axis] = sign
            f[:, others[0]], f[:, others[1]] = a, b
            faces.append(f)
    local = np.concatenate(faces) * half
    return rotate_z(local, np.float64(yaw_)) + center, 2.0 * half.max() / (GRID - 1)


def cylinder_surface(cx, cy, r, z0, z1):
    th = np.linspace(0, 2 * np.pi, 4 * GRID)
    zz = np.linspace(z0, z1, GRID)
    T, Z = np.meshgrid(th, zz)
    side = np.stack([cx + r * np.cos(T.ravel()), cy + r * np.sin(T.ravel()), Z.ravel()], axis=1)
    rr = np.linspace(0, r, GRID)
    R, T2 = np.meshgrid(rr, th)
    disc = np.stack([cx + R.ravel() * np.cos(T2.ravel()), cy + R.ravel() * np.sin(T2.ravel())], axis=1)
    caps = [np.column_stack([disc, np.full(len(disc), z)]) for z in (z0, z1)]
    h = max(2 * np.pi * r / (4 * GRID), (z1 - z0) / (GRID - 1), r / (GRID - 1))
    return np.concatenate([side, *caps]), h


def check(field, surface, spacing, p, outside_only=False):
    p = np.array([p], dtype=float)
    d, q = field.signed_distance(p, with_closest=True)
    d, q = d[0, 0], q[0, 0]
    d_only, _ = field.signed_distance(p)
    assert abs(d_only[0, 0] - d) < 1e-9
    brute = np.linalg.norm(surface - p, axis=1).min()
    if outside_only and d <= 0:
        return
    assert abs(abs(d) - brute) <= spacing + 1e-6
    # the closest point lies on the surface, at the reported distance
    dq, _ = field.signed_distance(q[None, :])
    assert abs(dq[0, 0]) < 1e-6
    assert abs(np.linalg.norm(p[0] - q) - abs(d)) < 1e-6


@settings(max_examples=150, deadline=None)
@given(point, st.floats(2.0, 25.0), st.floats(0.0, 20.0), st.floats(5.0, 40.0))
def test_cylinder_clearance_matches_surface_sampling(p, r, z0, h):
    field = build_obstacles([CylinderSpec(type="cylinder", center=[3.0, -2.0], radius=r, height=[z0, z0 + h])])
    surface, spacing = cylinder_surface(3.0, -2.0, r, z0, z0 + h)
    check(field, surface, spacing, p)


@settings(max_examples=150, deadline=None)
@given(point, size, size, size, yaw)
def test_box_clearance_matches_surface_sampling(p, sx, sy, sz, yw):
    center = np.array([5.0, 1.0, 30.0])
    field = build_obstacles([BoxSpec(type="box", center=center.tolist(), size=[sx, sy, sz], yaw=yw)])
    surface, spacing = box_surface(center, np.array([sx, sy, sz]) / 2, yw)
    check(field, surface, spacing, p)


@settings(max_examples=150, deadline=None)
@given(point, st.floats(20.0, 60.0), st.floats(15.0, 50.0), st.floats(1.0, 5.0), yaw)
def test_u_shape_clearance_matches_surface_sampling(p, width, depth, thickness, yw):
    spec = UShapeSpec(type="u_shape", center=[0.0, 0.0], width=width, depth=depth,
                      thickness=thickness, height=[0.0, 40.0], yaw=yw)
    field = build_obstacles([spec])
    centers, halves = u_shape_boxes(width, depth, thickness, 40.0)
    parts = [box_surface(rotate_z(c, np.float64(yw)) + [0.0, 0.0, 20.0], h, yw) for c, h in zip(centers, halves)]
    surface = np.concatenate([s for s, _ in parts])
    spacing = max(h for _, h in parts)
    check(field, surface, spacing, p, outside_only=True)


def test_u_shape_opens_toward_plus_x_at_yaw_zero():
    spec = UShapeSpec(type="u_shape", center=[0.0, 0.0], width=40.0, depth=30.0, thickness=2.0, height=[0.0, 10.0])
    field = build_obstacles([spec])
    pts = np.array([[14.0, 0.0, 5.0],    # in the mouth (open side, +x)
                    [0.0, 0.0, 5.0],     # inside the cavity
                    [-14.0, 0.0, 5.0],   # inside the base wall (x in [-15, -13])
                    [0.0, 19.0, 5.0]])   # inside the +y arm
    d, _ = field.signed_distance(pts)
    assert d[0, 0] > 0 and d[1, 0] > 0
    assert d[2, 0] < 0 and d[3, 0] < 0
    assert d[1, 0] == np.float64(13.0)  # cavity centre: 13 m to the base's inner face


def test_queries_are_vectorised_over_points_and_obstacles():
    specs = [CylinderSpec(type="cylinder", center=[0.0, 0.0], radius=5.0, height=[0.0, 10.0]),
             UShapeSpec(type="u_shape", center=[50.0, 0.0], width=20.0, depth=20.0, thickness=2.0, height=[0.0, 10.0]),
             BoxSpec(type="box", center=[-50.0, 0.0, 5.0], size=[4.0, 4.0, 4.0])]
    field = build_obstacles(specs)
    rng = np.random.default_rng(0)
    pts = rng.uniform(-80, 80, (64, 3))
    d, q = field.signed_distance(pts, with_closest=True)
    assert d.shape == (64, 3) and q.shape == (64, 3, 3)
    for k, s in enumerate(specs):
        single = build_obstacles([s]).signed_distance(pts)[0][:, 0]
        np.testing.assert_allclose(d[:, k], single)


def test_pair_and_horizon_queries_agree_with_the_full_query():
    specs = [CylinderSpec(type="cylinder", center=[0.0, 0.0], radius=5.0, height=[0.0, 10.0]),
             UShapeSpec(type="u_shape", center=[50.0, 0.0], width=20.0, depth=20.0, thickness=2.0, height=[0.0, 10.0], yaw=0.7),
             BoxSpec(type="box", center=[-50.0, 0.0, 5.0], size=[4.0, 4.0, 4.0], yaw=-0.3)]
    field = build_obstacles(specs)
    rng = np.random.default_rng(1)
    pts = rng.uniform(-120, 120, (200, 3))
    full, _ = field.signed_distance(pts)
    ids = rng.integers(0, 3, 200)
    np.testing.assert_allclose(field.pair_distance(pts, ids), full[np.arange(200), ids])
    horizon = 30.0
    within = field.clearance_within(pts, horizon)
    exact = full <= horizon
    np.testing.assert_allclose(within[exact], full[exact])
    assert np.all(within[~exact] > horizon) and np.all(within <= full + 1e-9)
