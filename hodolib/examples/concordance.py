"""The book's concordance example: one orbit and one maneuver in the three reports' pictures.

None of the reports treats this case; it is the book's. A satellite on the circular orbit
of radius 1 (canonical units, ``mu = 1``, circular speed 1, mean motion 1) receives, at
the point ``(1, 0)``, an impulse of 3 per cent of the circular speed, radial, tangential
or mixed (:data:`CONCORDANCE_CASE`); the circle and the orbit after the impulse are then
seen

- in Altman's velocity and acceleration hodographs (:func:`altman_concordance`);
- as two points of Busemann's configuration space joined by the impulse's path, whose
  length in Culp's measure is the impulse's magnitude (:func:`culp_concordance`);
- as the motion of the maneuvered satellite relative to an unmaneuvered one left on the
  circle, in Eades's rotating frame, with his relative-motion ellipse and hodograph
  (:func:`eades_concordance`).

Each function returns the one form of :func:`hodolib.examples.registry.comparison` with
``printed`` empty, the closed forms of its picture and, beside them, the references from
the orbits integrated by DOP853 at ``rtol = atol = 1e-13``. Impulse components are
``(radial, along-track)``; at the point ``(1, 0)`` they are ``(dX, dY)``.
"""

import functools

import numpy as np

from hodolib.busemann import configuration_space as cs
from hodolib.busemann.maneuver_cost import first_order_cost, impulse_magnitude
from hodolib.busemann.orbit_curves import fitted_focus
from hodolib.examples.registry import comparison, register
from hodolib.hodograph.acceleration import acceleration_hodograph_points
from hodolib.hodograph.parameters import hodograph_parameters
from hodolib.hodograph.velocity import fit_circle, inertial_hodograph_circle
from hodolib.relative.ellipse import relative_ellipse_position, relative_velocity
from hodolib.relative.hodograph_difference import relative_state_from_hodographs
from hodolib.relative.motion import cw_propagate, inertial_to_rotating
from hodolib.twobody.conics import period
from hodolib.twobody.integrator import integrate_two_body

__all__ = [
    "CONCORDANCE_CASE",
    "altman_concordance",
    "culp_concordance",
    "eades_concordance",
    "impulses",
    "integrated_orbits",
]

#: The book's case, with the circle of radius 1 (mu = 1), the impulse point, the magnitude
#: ``dv`` of the figures and of the precise checks, the unit impulse directions as
#: (radial, along-track), the smaller magnitudes of the order tests, the samples per
#: revolution and the integrator tolerance.
CONCORDANCE_CASE = dict(
    mu=1.0,
    radius=1.0,
    point=(1.0, 0.0),
    dv=0.03,
    directions={"radial": (1.0, 0.0), "tangential": (0.0, 1.0), "mixed": (0.6, 0.8)},
    order_scales=(4e-3, 2e-3, 1e-3, 5e-4),
    samples=721,
    tol=1e-13,
)


def impulses(dv=None):
    """The impulses of the case, shape (3, 2) as (radial, along-track), and Culp's ψ.

    Culp's ψ is the impulse's angle from the velocity towards the outer normal, which on a
    counterclockwise circle is the radial direction: ``ψ = atan2(radial, along-track)``.

    Examples
    --------
    >>> dvs, psi = impulses(0.01)
    >>> dvs.round(12).tolist(), np.degrees(psi).round(6).tolist()
    ([[0.01, 0.0], [0.0, 0.01], [0.006, 0.008]], [90.0, 0.0, 36.869898])
    """
    dv = CONCORDANCE_CASE["dv"] if dv is None else dv
    units = np.array(list(CONCORDANCE_CASE["directions"].values()))
    return dv * units, np.arctan2(units[:, 0], units[:, 1])


@functools.cache
def integrated_orbits(dv=None):
    """The circle and the orbits after the impulses, integrated over one revolution each.

    Returns
    -------
    dict
        ``r0``, ``v0`` (the state on the circle at the impulse), ``v1`` (3, 2) the
        velocities after the impulses, ``periods`` (3,), and ``r``, ``v`` (3, samples, 2)
        each orbit over its own period; ``t`` (samples,) one revolution of the circle and
        ``r_T``, ``v_T`` the circle over it, ``r_I``, ``v_I`` (samples, 3, 2) the
        maneuvered satellites over that time. Arrays are read-only (the result is cached).
    """
    c = CONCORDANCE_CASE
    dvs, _ = impulses(dv)
    r0 = np.array(c["point"]) * c["radius"]
    v0 = np.array([0.0, np.sqrt(c["mu"] / c["radius"])])
    v1 = v0 + dvs
    periods = np.asarray(period(np.broadcast_to(r0, v1.shape), v1, c["mu"]))
    tol = dict(rtol=c["tol"], atol=c["tol"])
    own = [
        integrate_two_body(r0, w, np.linspace(0.0, T, c["samples"]), c["mu"], **tol)
        for w, T in zip(v1, periods, strict=True)
    ]
    t = np.linspace(0.0, 2 * np.pi * np.sqrt(c["radius"] ** 3 / c["mu"]), c["samples"])
    r_T, v_T = integrate_two_body(r0, v0, t, c["mu"], **tol)
    r_I, v_I = integrate_two_body(np.broadcast_to(r0, v1.shape), v1, t, c["mu"], **tol)
    out = dict(
        r0=r0,
        v0=v0,
        v1=v1,
        periods=periods,
        r=np.stack([o[0] for o in own]),
        v=np.stack([o[1] for o in own]),
        t=t,
        r_T=r_T,
        v_T=v_T,
        r_I=r_I,
        v_I=v_I,
    )
    for a in out.values():
        a.flags.writeable = False
    return out


def _jsonable(x):
    """Arrays to nested lists, so that the output prints as JSON."""
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    return x


def _per_case(**named):
    """Name and impulse direction to one float each: the flat ``computed`` of an output."""
    return {
        f"{k}_{case}": float(value)
        for k, values in named.items()
        for case, value in zip(
            CONCORDANCE_CASE["directions"], np.asarray(values, dtype=float), strict=True
        )
    }


def _spatial(x):
    return np.concatenate([x, np.zeros(x.shape[:-1] + (1,))], axis=-1)


def altman_concordance():
    """Altman's hodographs of the circle and of the orbits after the impulses.

    ``computed`` holds, per case, the closed forms ``C = mu / (r V_nu)`` and ``R_vec = V -
    C j_nu`` of the orbit after the impulse (eqs. 1-14, 1-24A), set beside the circles fitted
    to the integrated velocities; the impulse read off the two fitted hodographs as the
    chord between their points at the impulse's polar angle; the acceleration hodograph
    (1-64) at the integrated polar angles against ``-mu r / r**3`` of the integrated
    positions.

    Examples
    --------
    >>> out = altman_concordance()
    >>> out["agreement"] < 1e-10, np.round(out["hodograph"]["C"], 6).tolist()
    (True, [1.0, 0.970874, 0.976562])
    """
    c, o = CONCORDANCE_CASE, integrated_orbits()
    mu, r0, v1 = c["mu"], o["r0"], o["v1"]
    j_nu = np.array([-r0[1], r0[0]]) / np.linalg.norm(r0)
    C = mu / (r0 @ np.array([[0.0, 1.0], [-1.0, 0.0]]) @ v1.T)  # mu / (X Ydot - Y Xdot)
    R_vec = v1 - C[:, None] * j_nu
    hp = hodograph_parameters(r0, v1, mu)
    centre, radius = inertial_hodograph_circle(hp.C, hp.R, hp.Psi)
    fits = [fit_circle(v) for v in o["v"]]
    fit_centre = np.array([f[0] for f in fits])
    fit_radius = np.array([f[1] for f in fits])
    circle_fit = fit_circle(o["v_T"])
    # the impulse as the chord between the fitted hodographs' points at nu of the impulse
    chord = (fit_radius - circle_fit[1])[:, None] * j_nu + (fit_centre - circle_fit[0])
    phi = np.arctan2(o["r"][..., 1], o["r"][..., 0]) - hp.Psi[:, None]
    acc = acceleration_hodograph_points(hp.C[:, None], hp.R[:, None], phi, hp.Psi[:, None], mu)
    acc_integrated = -mu * o["r"] / np.linalg.norm(o["r"], axis=-1, keepdims=True) ** 3
    hodograph = dict(C=C, R_vec=R_vec, R=hp.R, Psi=hp.Psi, centre=centre, radius=radius)
    differences = dict(
        C=float(np.abs(C - fit_radius).max()),
        R_vec=float(np.abs(R_vec - fit_centre).max()),
        library=float(np.abs(centre - R_vec).max() + np.abs(radius - C).max()),
        chord=float(np.abs(chord - (v1 - o["v0"])).max()),
        acceleration=float(np.abs(acc - acc_integrated).max()),
        # the return to the impulse state after one period: the integration's global error
        closure=float(max(np.abs(o["r"][:, -1] - r0).max(), np.abs(o["v"][:, -1] - v1).max())),
    )
    return _jsonable(
        comparison(
            "altman:example:concordance",
            _per_case(C=C, R=hp.R, Psi=hp.Psi),
            {},
            {},
            "the book's own example prints nothing; the orbits integrated (DOP853, 1e-13) give "
            "the references (fitted hodographs, accelerations) in 'differences'",
            agreement=max(differences.values()),
            differences=differences,
            hodograph=hodograph,
            fits=dict(
                centre=fit_centre,
                radius=fit_radius,
                circle_centre=circle_fit[0],
                circle_radius=circle_fit[1],
            ),
            chord=chord,
            acceleration=dict(closed_form=acc, integrated=acc_integrated),
        )
    )


def culp_concordance():
    """The circle and the orbits after the impulses as points of the configuration space.

    ``computed`` holds Culp's point ``(f_x, f_y, ell)`` of each orbit from its state
    (:func:`hodolib.busemann.configuration_space.orbit_point`), beside the point fitted to
    the integrated trajectory by the focal property; the tangency margin of inequality (3)
    between the circle and each orbit; the impulse magnitude read off the configuration
    space exactly (:func:`hodolib.busemann.maneuver_cost.impulse_magnitude`, from the fitted
    points) and to first order by the metric body at each magnitude of ``order_scales``.

    Examples
    --------
    >>> out = culp_concordance()
    >>> out["agreement"] < 1e-10, np.round(np.array(out["points"]["after"])[:, 2], 6).tolist()
    (True, [2.001802, 2.129699, 2.102828])
    """
    c, o = CONCORDANCE_CASE, integrated_orbits()
    mu, r0, v1 = c["mu"], o["r0"], o["v1"]
    dvs, psi = impulses()
    before = cs.orbit_point(r0, o["v0"], mu)
    after = cs.orbit_point(np.broadcast_to(r0, v1.shape), v1, mu)
    fitted = np.array([fitted_focus(r) for r in o["r"]])
    fitted_circle = fitted_focus(o["r_T"])
    dv = np.linalg.norm(dvs, axis=-1)
    read = [
        impulse_magnitude(before, b, 0.0, p, bracket=(0.5 * d, 2.0 * d), mu=mu)
        for b, p, d in zip(fitted, psi, dv, strict=True)
    ]
    scales = np.array(c["order_scales"])
    small = [
        first_order_cost(
            before,
            cs.orbit_point(np.broadcast_to(r0, v1.shape), o["v0"] + s * dvs / dv[:, None]),
            0.0,
            psi,
            mu,
        )
        for s in scales
    ]
    first_order_error = np.abs(np.array(small) - scales[:, None])
    differences = dict(
        points=float(np.abs(after - fitted).max()),
        circle=float(np.abs(before - fitted_circle).max()),
        magnitude=float(np.abs(np.array([s for s, _ in read]) - dv).max()),
        miss=float(max(m for _, m in read)),
    )
    return _jsonable(
        comparison(
            "culp:example:concordance",
            _per_case(
                f_x=after[:, 0], f_y=after[:, 1], ell=after[:, 2], magnitude=[s for s, _ in read]
            ),
            {},
            {},
            "the book's own example prints nothing; the trajectories integrated (DOP853, 1e-13) "
            "and fitted by the focal property give the references in 'differences'",
            agreement=max(differences.values()),
            differences=differences,
            points=dict(before=before, after=after, fitted=fitted, fitted_circle=fitted_circle),
            tangency=cs.tangency_residual(before, after),
            magnitude=dict(read=np.array([s for s, _ in read]), impulse=dv),
            first_order=dict(scales=scales, error=first_order_error, psi=psi),
        )
    )


def eades_concordance():
    """The maneuvered satellites relative to the one left on the circle, in Eades's frame.

    The exact relative motion (the integrated orbits differenced and turned into the
    rotating frame) against the linear solution (A.33) over one revolution, at the
    magnitudes ``order_scales``: the largest position error of each impulse direction; the
    relative state from the difference of the two Altman hodographs
    (:func:`hodolib.relative.hodograph_difference.relative_state_from_hodographs`) against
    the exact one; Eades's velocity ellipse (A.34a) against the relative velocity from the
    hodographs, at the same magnitudes. At ``dv`` of the case, the exact and linear paths
    and hodographs for the figures.

    Examples
    --------
    >>> out = eades_concordance()
    >>> out["agreement"] < 1e-10, np.shape(out["position_error"])
    (True, (4, 3))
    """
    c = CONCORDANCE_CASE
    mu = c["mu"]

    def relative(dv):
        o = integrated_orbits(dv)
        exact = inertial_to_rotating(
            _spatial(o["r_I"]),
            _spatial(o["v_I"]),
            _spatial(o["r_T"])[:, None],
            _spatial(o["v_T"])[:, None],
        )
        hp = hodograph_parameters(np.broadcast_to(o["r0"], o["v1"].shape), o["v1"], mu)
        nu = np.arctan2(o["r_I"][..., 1], o["r_I"][..., 0])
        nu_T = np.arctan2(o["r_T"][:, 1], o["r_T"][:, 0])[:, None]
        from_hodographs = relative_state_from_hodographs(
            (hp.C, hp.R, hp.Psi), nu, (1.0, 0.0, 0.0), nu_T, mu
        )
        state0 = np.zeros((len(o["v1"]), 6))
        state0[:, 3:5] = o["v1"] - o["v0"]
        linear = cw_propagate(state0, o["t"][:, None], 1.0)
        return o["t"], exact, from_hodographs, linear, state0

    position_error, velocity_error, hodograph_gap = [], [], 0.0
    for s in c["order_scales"]:
        t, exact, from_hodographs, linear, state0 = relative(s)
        position_error.append(np.abs(exact[..., :2] - linear[..., :2]).max(axis=(0, 2)))
        ellipse_velocity = relative_velocity(state0, t[:, None])
        velocity_error.append(np.abs(from_hodographs[..., 3:5] - ellipse_velocity).max(axis=(0, 2)))
        hodograph_gap = max(hodograph_gap, float(np.abs(from_hodographs - exact).max()))
    t, exact, from_hodographs, linear, state0 = relative(c["dv"])
    hodograph_gap = max(hodograph_gap, float(np.abs(from_hodographs - exact).max()))
    figure = dict(
        t=t,
        exact=exact,
        linear=linear,
        ellipse=relative_ellipse_position(state0, t[:, None]),
        ellipse_velocity=relative_velocity(state0, t[:, None]),
        from_hodographs=from_hodographs,
        state0=state0,
    )
    return _jsonable(
        comparison(
            "eades:example:concordance",
            {"hodograph_gap": hodograph_gap},
            {},
            {},
            "the book's own example prints nothing; the linear solution differs from the exact "
            "motion by a term of second order in the impulse ('position_error', "
            "'velocity_error'); the hodographs' difference equals the exact motion ('agreement')",
            agreement=hodograph_gap,
            scales=np.array(c["order_scales"]),
            position_error=np.array(position_error),
            velocity_error=np.array(velocity_error),
            figure=figure,
        )
    )


register(
    "altman:example:concordance",
    "Concordance: Altman's velocity and acceleration hodographs of a circle and a 3% impulse",
    466,
    altman_concordance,
)
register(
    "culp:example:concordance",
    "Concordance: the circle and the orbit after the impulse in Busemann's configuration space",
    162,
    culp_concordance,
)
register(
    "eades:example:concordance",
    "Concordance: the maneuvered satellite relative to the unmaneuvered one, ellipse and hodograph",
    489,
    eades_concordance,
)
