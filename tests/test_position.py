"""Tests for course_lib.position: the rigid-body condition (T1) and point coordinates (T2).

Convention (ISO / physics): spherical (r, theta, phi) with theta the polar angle from +Z and phi
the azimuth from +X; cylindrical (rho, phi, z).
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from course_lib import (
    cartesian_from_cylindrical,
    cartesian_from_spherical,
    cylindrical_from_cartesian,
    pairwise_distances,
    spherical_from_cartesian,
)

SQ2 = np.sqrt(2.0)


@pytest.mark.parametrize(
    ("q", "p"),
    [
        ((2.0, np.pi / 2, 0.0), (2.0, 0.0, 0.0)),  # on +X
        ((2.0, np.pi / 2, np.pi / 2), (0.0, 2.0, 0.0)),  # on +Y
        ((3.0, 0.0, 1.234), (0.0, 0.0, 3.0)),  # +Z: the azimuth does not matter
        ((3.0, np.pi, 0.0), (0.0, 0.0, -3.0)),  # -Z
        ((SQ2, np.pi / 4, np.pi / 2), (0.0, 1.0, 1.0)),
        ((1.0, np.pi / 2, -3 * np.pi / 4), (-1 / SQ2, -1 / SQ2, 0.0)),
    ],
)
def test_cartesian_from_spherical_known_points(q, p):
    np.testing.assert_allclose(cartesian_from_spherical(q), p, atol=1e-15)


def test_cartesian_from_spherical_theta_is_polar_angle_from_z_phi_azimuth_from_x():
    r, theta, phi = 2.0, 0.3, 1.1
    x, y, z = cartesian_from_spherical([r, theta, phi])
    # theta is the angle between p and +Z, phi the angle of the projection from +X
    assert np.isclose(np.arccos(z / r), theta, atol=1e-15)
    assert np.isclose(np.arctan2(y, x), phi, atol=1e-15)
    assert np.isclose(np.hypot(x, y), r * np.sin(theta), atol=1e-15)


def test_spherical_from_cartesian_known_point():
    r, theta, phi = spherical_from_cartesian([0.0, 1.0, 1.0])
    assert np.isclose(r, SQ2, atol=1e-15)
    assert np.isclose(np.degrees(theta), 45.0, atol=1e-12)
    assert np.isclose(np.degrees(phi), 90.0, atol=1e-12)


@pytest.mark.parametrize(
    ("p", "theta"),
    [((0.0, 0.0, 2.0), 0.0), ((0.0, 0.0, -2.0), np.pi), ((0.0, 0.0, 0.0), 0.0)],
)
def test_spherical_from_cartesian_on_the_z_axis_returns_phi_zero(p, theta):
    r, th, ph = spherical_from_cartesian(p)
    assert r == pytest.approx(np.linalg.norm(p))
    assert th == pytest.approx(theta)
    assert ph == 0.0


@given(
    r=st.floats(1e-3, 1e3),
    theta=st.floats(1e-6, np.pi - 1e-6),
    phi=st.floats(-np.pi + 1e-9, np.pi),
)
def test_spherical_round_trip_recovers_the_coordinates(r, theta, phi):
    r2, theta2, phi2 = spherical_from_cartesian(cartesian_from_spherical([r, theta, phi]))
    assert r2 == pytest.approx(r, rel=1e-13)
    assert theta2 == pytest.approx(theta, abs=1e-12)
    assert phi2 == pytest.approx(phi, abs=1e-9 / max(np.sin(theta), 1e-3))


@given(
    rho=st.floats(1e-3, 1e3),
    phi=st.floats(-np.pi + 1e-9, np.pi),
    z=st.floats(-1e3, 1e3),
)
def test_cylindrical_round_trip_recovers_the_coordinates(rho, phi, z):
    p = cartesian_from_cylindrical([rho, phi, z])
    np.testing.assert_allclose(p, [rho * np.cos(phi), rho * np.sin(phi), z], rtol=0, atol=1e-12)
    rho2, phi2, z2 = cylindrical_from_cartesian(p)
    assert rho2 == pytest.approx(rho, rel=1e-13)
    assert phi2 == pytest.approx(phi, abs=1e-12)
    assert z2 == z


def test_cartesian_round_trips_and_output_ranges_on_many_points(rng):
    p = rng.normal(size=(1000, 3)) * rng.uniform(0.01, 100, size=(1000, 1))
    s = spherical_from_cartesian(p)
    assert np.all(s[:, 0] >= 0)
    assert np.all((s[:, 1] >= 0) & (s[:, 1] <= np.pi))
    assert np.all((s[:, 2] > -np.pi) & (s[:, 2] <= np.pi))
    np.testing.assert_allclose(s[:, 0], np.linalg.norm(p, axis=1), rtol=1e-14)
    np.testing.assert_allclose(cartesian_from_spherical(s), p, rtol=0, atol=1e-12)
    c = cylindrical_from_cartesian(p)
    assert np.all(c[:, 0] >= 0)
    np.testing.assert_allclose(cartesian_from_cylindrical(c), p, rtol=0, atol=1e-12)


def test_cylindrical_and_spherical_share_the_azimuth(rng):
    p = rng.normal(size=(50, 3))
    np.testing.assert_allclose(
        cylindrical_from_cartesian(p)[:, 1], spherical_from_cartesian(p)[:, 2], atol=1e-15
    )


@pytest.mark.parametrize(
    "func",
    [
        cartesian_from_spherical,
        spherical_from_cartesian,
        cartesian_from_cylindrical,
        cylindrical_from_cartesian,
    ],
)
def test_coordinate_conversions_accept_batch_dimensions(func, rng):
    q = np.abs(rng.normal(size=(2, 5, 3))) + 0.1
    out = func(q)
    assert out.shape == (2, 5, 3)
    for i in range(2):
        for j in range(5):
            np.testing.assert_allclose(out[i, j], func(q[i, j]), atol=1e-15)


@pytest.mark.parametrize(
    "func",
    [
        cartesian_from_spherical,
        spherical_from_cartesian,
        cartesian_from_cylindrical,
        cylindrical_from_cartesian,
    ],
)
def test_coordinate_conversions_reject_a_wrong_shape(func):
    with pytest.raises(ValueError, match=r"\(4,\)"):
        func([1.0, 2.0, 3.0, 4.0])


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("func", [cartesian_from_spherical, spherical_from_cartesian])
def test_coordinate_conversions_reject_nan_and_inf(func, bad):
    with pytest.raises(ValueError, match="NaN or infinite"):
        func([1.0, bad, 0.5])


# ---------------------------------------------------------------- T1: the rigid-body condition


def test_pairwise_distances_matches_scipy_cdist(rng):
    from scipy.spatial.distance import cdist

    pts = rng.normal(size=(7, 3))
    np.testing.assert_allclose(pairwise_distances(pts), cdist(pts, pts), rtol=1e-14, atol=1e-15)


def test_pairwise_distances_is_symmetric_with_zero_diagonal(rng):
    d = pairwise_distances(rng.normal(size=(6, 3)))
    assert d.shape == (6, 6)
    np.testing.assert_array_equal(np.diag(d), 0.0)
    np.testing.assert_array_equal(d, d.T)


def test_pairwise_distances_known_value():
    np.testing.assert_allclose(pairwise_distances([[0, 0, 0], [3, 4, 0]]), [[0, 5], [5, 0]])


def test_pairwise_distances_unchanged_by_a_rigid_motion(rng, scipy_rotation):
    """T1: a rotation plus a translation keeps every d_ij (the die of the lecture)."""
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    R = scipy_rotation.random(rng=rng).as_matrix()
    moved = corners @ R.T + np.array([0.3, -2.0, 5.0])
    d0, d1 = pairwise_distances(corners), pairwise_distances(moved)
    np.testing.assert_allclose(d1, d0, atol=1e-14)


def test_pairwise_distances_change_when_the_body_deforms():
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    stretched = corners * np.array([1.0, 1.0, 1.1])
    assert np.max(np.abs(pairwise_distances(stretched) - pairwise_distances(corners))) > 0.09


def test_pairwise_distances_accepts_batch_dimensions(rng):
    pts = rng.normal(size=(2, 5, 4, 3))
    d = pairwise_distances(pts)
    assert d.shape == (2, 5, 4, 4)
    np.testing.assert_allclose(d[1, 3], pairwise_distances(pts[1, 3]), atol=1e-15)


@pytest.mark.parametrize(
    ("bad", "shape"), [([1.0, 2.0, 3.0], r"\(3,\)"), (np.zeros((4, 2)), r"\(4, 2\)")]
)
def test_pairwise_distances_rejects_a_wrong_shape(bad, shape):
    with pytest.raises(ValueError, match=r"points must have shape .*got shape " + shape):
        pairwise_distances(bad)
