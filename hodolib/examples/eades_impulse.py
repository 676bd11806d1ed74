"""Eades (1972), III.4: the worked examples of objects ejected from the target, recomputed.

Examples I-V give the target's neighbour a unit impulse of one or two components and
describe the traces of its linear motion in words and formulas: centres, axis ratios,
slopes, drifts. Each is data here (the impulse, and the printed values with the line of the
report where they are stated); one function measures the traces of any impulse on the
sampled motion of :func:`hodolib.relative.intercept.ejected_object_state`
(:mod:`hodolib.numerics.traces`, no formula of the report). Two examples are of other kinds:
Eades's numerical check of Example III, and Example VI (Example I stopped at 3π/2 and
released).
"""

import functools
from typing import NamedTuple

import numpy as np

from hodolib.examples.registry import comparison, register
from hodolib.numerics.traces import line_through_origin, trace_ellipse
from hodolib.relative import intercept as ic
from hodolib.relative import motion as rm

__all__ = [
    "EJECTED_IMPULSE_EXAMPLES",
    "EjectedImpulse",
    "ejected_impulse_traces",
    "numerical_check",
    "stop_and_release",
]

#: One revolution, finely enough sampled for the extremes of min_xi.
_PHI = np.linspace(0.0, 2.0 * np.pi, 20001)
_COLUMNS = {"xi": 0, "eta": 1, "zeta": 2, "xi'": 3, "eta'": 4, "zeta'": 5}
_ELLIPSES = {
    "trajectory": ("xi", "eta"),
    "hodograph": ("xi'", "eta'"),
    "eta_zeta": ("eta", "zeta"),
    "xi_zeta": ("xi", "zeta"),
}
_ELLIPSE_KEYS = ("centre_u", "centre_v", "semi_axis_u", "semi_axis_v", "axis_ratio", "eccentricity")

#: The tolerance of every compared value, and why.
TOLERANCE = 1e-9
TOLERANCE_REASON = (
    "the traces are measured by least squares on 1, phi, phi^2, cos, sin, the functions the "
    "linear motion is made of, which is exact to rounding (conditioning of the fit over a "
    "revolution about 1e3, so below 1e-12); the printed values are exact numbers for the "
    "report's unit impulse, so no printing precision enters; 1e-9 leaves room for that"
)


class EjectedImpulse(NamedTuple):
    """An example of III.4: a unit impulse from the target and what the report prints."""

    #: Seed line (``002_5286e9ca87a33dde.txt``) where the example starts.
    line: int
    #: One-line description.
    description: str
    #: ``(xi'_0, eta'_0, zeta'_0)``.
    impulse: tuple
    #: Measured quantity to ``(printed value, seed line where it is stated)``.
    printed: dict
    #: Quantities measured and shown but not printed.
    shown: tuple = ()


_R3 = float(np.sqrt(3.0) / 2.0)

#: The examples I-V of III.4 as data.
EJECTED_IMPULSE_EXAMPLES = {
    "eades:example:III.4-ex-I": EjectedImpulse(
        758,
        "Eades III.4 Example I: a unit radial impulse; trajectory and hodograph ellipses",
        (1.0, 0.0, 0.0),
        {
            "trajectory_centre_u": (0.0, 782),
            "trajectory_centre_v": (-2.0, 782),
            "trajectory_axis_ratio": (2.0, 782),
            "trajectory_eccentricity": (_R3, 782),
            "hodograph_centre_u": (0.0, 794),
            "hodograph_centre_v": (0.0, 794),
            "hodograph_axis_ratio": (2.0, 794),
            "hodograph_eccentricity": (_R3, 794),
            "return_distance_2pi": (0.0, 790),
        },
    ),
    "eades:example:III.4-ex-II": EjectedImpulse(
        813,
        "Eades III.4 Example II: a unit along-track impulse; drifting trajectory, hodograph",
        (0.0, 1.0, 0.0),
        {
            "drift_per_revolution": (float(-6.0 * np.pi), 840),
            "hodograph_centre_v": (-3.0, 842),
            "hodograph_axis_ratio": (2.0, 842),
            "hodograph_eccentricity": (_R3, 842),
            "min_xi": (0.0, 857),
        },
        ("eta_sign_change_phi",),
    ),
    "eades:example:III.4-ex-III": EjectedImpulse(
        859,
        "Eades III.4 Example III: unit radial and along-track impulses; the hodograph (III.10)",
        (1.0, 1.0, 0.0),
        {
            "hodograph_semi_axis_u": (float(np.sqrt(5.0)), 880),
            "hodograph_semi_axis_v": (float(2.0 * np.sqrt(5.0)), 880),
            "hodograph_centre_v": (-3.0, 880),
        },
        ("min_xi", "hodograph_axis_ratio", "hodograph_eccentricity"),
    ),
    "eades:example:III.4-ex-IV": EjectedImpulse(
        895,
        "Eades III.4 Example IV: unit radial and out-of-plane impulses; a line and an ellipse",
        (1.0, 0.0, 1.0),
        {
            "xi_zeta_slope": (1.0, 917),
            "eta_zeta_axis_ratio": (2.0, 923),
            "origin_to_major_axis_end": (0.0, 923),
        },
    ),
    "eades:example:III.4-ex-V": EjectedImpulse(
        951,
        "Eades III.4 Example V: unit along-track and out-of-plane impulses; ellipse and line",
        (0.0, 1.0, 1.0),
        {
            "xi_zeta_centre_u": (2.0, 975),
            "line_slope": (4.0, 1019),
            "line_crossing_eta_p": (-3.0, 1003),
        },
    ),
}


def _eta_sign_change(impulse):
    # The first zero of eta after the start, 3 phi = 4 sin phi for Example II, bracketed
    # on (1, 1.5) and bisected to the last bit.
    lo, hi = 1.0, 1.5
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ic.ejected_object_state(impulse, mid)[1] > 0 else (lo, mid)
    return 0.5 * (lo + hi)


@functools.cache
def _traces(impulse):
    s = ic.ejected_object_state(list(impulse), _PHI)
    out = {
        "drift_per_revolution": float(s[-1, 1] - s[0, 1]),
        "return_distance_2pi": float(np.linalg.norm(s[-1, :3])),
        "min_xi": float(s[:, 0].min()),
    }
    for name, (u, v) in _ELLIPSES.items():
        cu, cv = s[:, _COLUMNS[u]], s[:, _COLUMNS[v]]
        if np.ptp(cu) > 0 and np.ptp(cv) > 0:
            e = trace_ellipse(_PHI, cu, cv)
            out.update({f"{name}_{k}": e[k] for k in _ELLIPSE_KEYS})
    if impulse[2] != 0.0:
        out["xi_zeta_slope"] = line_through_origin(s[:, 2], s[:, 0])[0]
        slope, crossing = np.polyfit(s[:, 5], s[:, 4], 1)
        out["line_slope"], out["line_crossing_eta_p"] = float(slope), float(crossing)
    if "eta_zeta_centre_u" in out:
        out["origin_to_major_axis_end"] = (
            abs(out["eta_zeta_centre_u"]) - out["eta_zeta_semi_axis_u"]
        )
    if impulse == (0.0, 1.0, 0.0):
        out["eta_sign_change_phi"] = _eta_sign_change(list(impulse))
    return out


def ejected_impulse_traces(impulse):
    """Geometry of the traces of an object ejected from the target with an impulse.

    The motion (:func:`hodolib.relative.intercept.ejected_object_state`) is sampled at 20001
    points of one revolution; each pair of coordinates that oscillates is measured as an
    ellipse (:func:`hodolib.numerics.traces.trace_ellipse`): ``trajectory`` (xi, eta),
    ``hodograph`` (xi', eta'), ``eta_zeta``, ``xi_zeta``, with the keys ``centre_u``,
    ``centre_v``, ``semi_axis_u``, ``semi_axis_v``, ``axis_ratio``, ``eccentricity``
    appended. Also: ``drift_per_revolution`` (of eta), ``return_distance_2pi``, ``min_xi``;
    with an out-of-plane impulse, ``xi_zeta_slope`` (xi against zeta),
    ``line_slope`` and ``line_crossing_eta_p`` (eta' against zeta') and
    ``origin_to_major_axis_end`` (of the (eta, zeta) ellipse); for a unit along-track
    impulse, ``eta_sign_change_phi``.

    Parameters
    ----------
    impulse : tuple of float
        ``(xi'_0, eta'_0, zeta'_0)``.

    Returns
    -------
    dict
        Name to value.

    Examples
    --------
    >>> t = ejected_impulse_traces((1.0, 0.0, 0.0))
    >>> round(t["trajectory_centre_v"], 12), round(t["hodograph_axis_ratio"], 12)
    (-2.0, 2.0)
    """
    return dict(_traces(tuple(float(x) for x in impulse)))


def _ejected_example(item_id):
    ex = EJECTED_IMPULSE_EXAMPLES[item_id]
    measured = ejected_impulse_traces(ex.impulse)
    keys = list(ex.printed) + list(ex.shown)
    return comparison(
        item_id,
        {k: measured[k] for k in keys},
        {k: value for k, (value, _) in ex.printed.items()},
        {k: TOLERANCE for k in ex.printed},
        TOLERANCE_REASON,
        impulse=list(ex.impulse),
        printed_lines={k: line for k, (_, line) in ex.printed.items()},
    )


def numerical_check(scales=(1e-4, 5e-5, 2.5e-5)):
    """Eades's numerical check of Example III (``eades:example:III.4-ex-III-numerical-check``).

    Eades integrated the case ``xi'_0 = eta'_0 = 1e-4`` (fourth-order Runge-Kutta) and found
    the agreement with the linear solution "more than close", printing no number. Here the
    exact motion of both particles (DOP853) over one revolution is compared with the
    linear solution at the report's impulse and at half and a quarter of it: the largest
    position error relative to the largest separation is of first order in the impulse
    (the neglected terms are quadratic), which its observed order shows.

    Returns
    -------
    dict
        The :func:`hodolib.examples.registry.comparison` of the printed impulse, with the
        relative errors at each scale, their observed orders and the largest separation in
        ``computed``.

    Examples
    --------
    >>> c = numerical_check()["computed"]
    >>> [round(p, 2) for p in (c["observed_order_1"], c["observed_order_2"])]
    [1.0, 1.0]
    """
    phi = np.linspace(0.0, 2.0 * np.pi, 201)
    relative, separation = [], []
    for scale in scales:
        state0 = np.array([0.0, 0.0, 0.0, scale, scale, 0.0])
        exact = rm.exact_relative_motion(state0, phi, 1.0, 1.0)
        linear = rm.cw_propagate(state0, phi, 1.0)
        size = np.linalg.norm(linear[:, :3], axis=-1).max()
        relative.append(np.linalg.norm(exact[:, :3] - linear[:, :3], axis=-1).max() / size)
        separation.append(size)
    relative = np.array(relative)
    orders = np.log(relative[:-1] / relative[1:]) / np.log(np.asarray(scales[:-1]) / scales[1:])
    computed = {
        "impulse": scales[0],
        "relative_position_error": float(relative[0]),
        "largest_separation": float(separation[0]),
        **{f"relative_position_error_{k}": float(r) for k, r in enumerate(relative)},
        **{f"observed_order_{k + 1}": float(p) for k, p in enumerate(orders)},
    }
    return comparison(
        "eades:example:III.4-ex-III-numerical-check",
        computed,
        {"impulse": 1e-4},
        {"impulse": 0.0},
        "the only printed number is the impulse, 1e-4, taken as printed; the report's "
        "'more than close' is tested as the first order of the relative error",
        scales=list(scales),
    )


def stop_and_release():
    """Example VI (``eades:example:III.4-ex-VI``): Example I stopped at phi_T = 3 pi/2.

    Printed: the particle is at ``(xi, eta) = (1, -2)`` at ``phi_T = 3 pi/2`` (the report's
    next line has ``xi_0 = -1``, which is what (III.3) gives: the printed ``xi = 1`` is the
    erratum of the example); the impulse that nulls the relative velocity is printed
    illegibly ("-(xi' = -1)"). Computed: position and velocity at 3 pi/2 from (III.3),
    the largest xi of the subsequent revolution and its drift.

    Examples
    --------
    >>> out = stop_and_release()
    >>> out["difference"]["xi_at_3pi_2"], out["within_tolerance"]["eta_at_3pi_2"]
    (-2.0, True)
    """
    stop = ic.ejected_object_state([1.0, 0.0, 0.0], 1.5 * np.pi)
    after = ic.ejected_object_state([0.0, 0.0, 0.0], _PHI, position=stop[:3])
    computed = {
        "xi_at_3pi_2": float(stop[0]),
        "eta_at_3pi_2": float(stop[1]),
        "xi_prime_at_3pi_2": float(stop[3]),
        "eta_prime_at_3pi_2": float(stop[4]),
        "max_xi_after": float(after[:, 0].max()),
        "drift_per_revolution_after": float(after[-1, 1] - after[0, 1]),
    }
    return comparison(
        "eades:example:III.4-ex-VI",
        computed,
        {"xi_at_3pi_2": 1.0, "eta_at_3pi_2": -2.0},
        {"xi_at_3pi_2": 1e-12, "eta_at_3pi_2": 1e-12},
        "the state of (III.3) at 3 pi/2 is exact to rounding (1e-15); the printed position "
        "is exact",
        errata={
            "xi_at_3pi_2": "erratum eades:example:III.4-ex-VI: the printed xi = 1 at 3 pi/2 "
            "is -1 by (III.3), as the report's next line (xi_0 = -1) has it",
        },
        printed_lines={"xi_at_3pi_2": 1027, "eta_at_3pi_2": 1027},
    )


for _id, _ex in EJECTED_IMPULSE_EXAMPLES.items():
    register(_id, _ex.description, _ex.line, functools.partial(_ejected_example, _id))
register(
    "eades:example:III.4-ex-III-numerical-check",
    "Eades III.4: Example III at impulses of 1e-4 against the exact motion of both particles",
    893,
    numerical_check,
)
register(
    "eades:example:III.4-ex-VI",
    "Eades III.4 Example VI: Example I stopped at 3 pi/2 and released from rest",
    1021,
    stop_and_release,
)
