"""Eades (1972), V.5: particles ejected from the target under a constant thrust, recomputed.

Each case of V.5.2 to V.5.7 starts from a zero relative state with unit (unscaled)
dimensionless thrusts. The report prints no table, only the trace geometry in words and
formulas (centres, semi-axes, drift rates, slopes): those are the printed values, data
here with the line where each is stated. One function measures the traces of any thrust on
the library's solution (:func:`hodolib.relative.thrusting.thrusting_propagate`) by least
squares (:mod:`hodolib.numerics.traces`), not by Eades's formulas.
"""

import functools
from typing import NamedTuple

import numpy as np

from hodolib.examples.registry import comparison, register
from hodolib.numerics.traces import line_through_origin, secular_decomposition, trace_ellipse
from hodolib.relative import thrusting as th

__all__ = ["THRUST_EXAMPLES", "ThrustExample", "thrust_traces"]

#: Two revolutions sampled finely enough for the fits and the maximum search below.
_PHI = np.linspace(0.0, 4.0 * np.pi, 4001)

TOLERANCE = 1e-9
TOLERANCE_REASON = (
    "the traces are measured by least squares on 1, phi, phi^2, cos, sin, the functions the "
    "motion is made of (exact to rounding; the conditioning of the fit over two revolutions "
    "loses about four digits), and tan beta at the maximum of xi' located by a parabola "
    "through three samples (error ~h^3 ~ 1e-10 in phi, second order at a maximum); the "
    "printed values are exact numbers for unit thrusts, so no printing precision enters"
)


class ThrustExample(NamedTuple):
    """A case of V.5: the thrust, and the printed values of its traces."""

    #: Seed line (``002_5286e9ca87a33dde.txt``) where the case starts.
    line: int
    #: One-line description.
    description: str
    #: ``(tau_xi, tau_eta, tau_zeta)``.
    tau: tuple
    #: Measured quantity to its printed value.
    printed: dict
    #: Measured quantity to the erratum or open question that explains its difference.
    errata: dict
    #: Quantities measured and shown but not printed.
    shown: tuple = ()


_R5 = float(np.sqrt(5.0))
_TAN_BETA = float(1.0 / (2.0 * _R5 + 5.0))

#: The cases of V.5 as data.
THRUST_EXAMPLES = {
    "eades:example:V.5.2-tau-xi": ThrustExample(
        1571,
        "Eades V.5.2: radial thrust tau_xi = 1 from a zero state; trajectory and hodograph",
        (1.0, 0.0, 0.0),
        {
            "trajectory_centre_xi": 1.0,
            "trajectory_centre_eta": 0.0,
            "trajectory_semi_major": 2.0,
            "trajectory_semi_minor": 1.0,
            "eta_drift_rate": 2.0,
            "hodograph_centre_xi": 0.0,
            "hodograph_centre_eta": -2.0,
            "hodograph_semi_major": 2.0,
            "hodograph_semi_minor": 1.0,
            "hodograph_drift": 0.0,
        },
        {},
    ),
    "eades:example:V.5.3-tau-eta": ThrustExample(
        1591,
        "Eades V.5.3: along-track thrust tau_eta = 1 from a zero state; the hodograph (V.6)",
        (0.0, 1.0, 0.0),
        {
            "trajectory_axis_ratio": 2.0,
            "hodograph_centre_xi": 2.0,
            "hodograph_centre_eta": 0.0,
            "hodograph_semi_major": 4.0,
            "hodograph_semi_minor": 2.0,
        },
        {},
    ),
    "eades:example:V.5.4-tau-xi-eta": ThrustExample(
        1610,
        "Eades V.5.4: thrusts tau_xi = tau_eta = 1 from a zero state; ellipses (V.7), drifts",
        (1.0, 1.0, 0.0),
        {
            "trajectory_centre_xi": 1.0,
            "trajectory_centre_eta": 4.0,
            "trajectory_semi_major": 2.0 * _R5,
            "trajectory_semi_minor": _R5,
            "xi_drift": 2.0,
            "eta_drift": 6.0,
            "hodograph_centre_xi": 2.0,
            "hodograph_centre_eta": -2.0,
            "hodograph_semi_major": 2.0 * _R5,
            "hodograph_semi_minor": _R5,
            "hodograph_eta_drift": 3.0,
        },
        {
            "eta_drift": "open question: the secular eta accelerates at 3 |tau_eta| (its rate is "
            "not constant); no reading of the printed |eta|_drift = 6 |tau_eta| has been found",
        },
    ),
    "eades:example:V.5.5-tau-xi-zeta": ThrustExample(
        1633,
        "Eades V.5.5: thrusts tau_xi = tau_zeta = 1 from a zero state; straight traces (V.8a)",
        (1.0, 0.0, 1.0),
        {
            "zeta_over_xi": 1.0,
            "distance_from_line": 0.0,
            "zeta_rate_over_xi_rate": 1.0,
            "hodograph_distance_from_line": 0.0,
        },
        {},
    ),
    "eades:example:V.5.6-tau-eta-zeta": ThrustExample(
        1658,
        "Eades V.5.6: thrusts tau_eta = tau_zeta = 1 from a zero state; line (V.9b), (V.9c)",
        (0.0, 1.0, 1.0),
        {
            "zeta_rate_over_eta_rate": 0.25,
            "eta_rate_distance_from_line": 0.0,
            "xz_hodograph_centre_xi": 2.0,
            "xz_hodograph_centre_zeta": 0.0,
            "xz_hodograph_semi_major": 2.0,
            "xz_hodograph_semi_minor": 1.0,
        },
        {},
    ),
    "eades:example:V.5.7-tau-all": ThrustExample(
        1676,
        "Eades V.5.7: thrusts tau_xi = tau_eta = tau_zeta = 1; tan beta (V.11), (V.10)",
        (1.0, 1.0, 1.0),
        {
            "tan_beta": _TAN_BETA,
            "major_axis_angle_deg": float(np.degrees(np.arctan(_TAN_BETA))),
            "axis_ratio": 2.0,
            "v10_residual": 0.0,
            "v10_corrected_residual": 0.0,
        },
        {
            "major_axis_angle_deg": "erratum eades:sec:V.5.7: beta of (V.11) is the slope, "
            "from the origin, of the point of largest xi', not the inclination of the major axis",
            "axis_ratio": "erratum eades:sec:V.5.7: the hodograph's axes are in the ratio "
            "(3 + sqrt 5)/2, not two to one",
            "v10_residual": "erratum eades:eq:V.10: 2 tau_eta (1 - cos phi_T) stands for "
            "2 tau_eta (phi_T - sin phi_T)",
        },
    ),
}


def _prefixed(prefix, ellipse, names):
    return {f"{prefix}_{name}": ellipse[key] for name, key in names.items()}


def _tan_beta(tau, s):
    # Refine the sampled maximum of xi' over the first revolution by the parabola through
    # the three samples around it.
    first = _PHI <= 2.0 * np.pi
    i = int(np.argmax(s[first, 3]))
    h = _PHI[1] - _PHI[0]
    y0, y1, y2 = s[i - 1, 3], s[i, 3], s[i + 1, 3]
    phi_max = _PHI[i] + 0.5 * h * (y0 - y2) / (y0 - 2.0 * y1 + y2)
    at_max = th.thrusting_propagate(np.zeros(6), list(tau), phi_max, 1.0)
    return float(at_max[5] / at_max[3])


@functools.cache
def _traces(tau):
    tx, te, tz = tau
    s = th.thrusting_propagate(np.zeros(6), list(tau), _PHI, 1.0)
    out = {}
    trajectory = trace_ellipse(_PHI, s[:, 0], s[:, 1])
    hodograph = trace_ellipse(_PHI, s[:, 3], s[:, 4])
    plane = {
        "centre_xi": "centre_u",
        "centre_eta": "centre_v",
        "semi_major": "semi_major",
        "semi_minor": "semi_minor",
        "axis_ratio": "axis_ratio",
    }
    out.update(_prefixed("trajectory", trajectory, plane))
    out.update(_prefixed("hodograph", hodograph, plane))
    out["xi_drift"] = abs(trajectory["drift_u"])
    out["eta_drift_rate"] = abs(trajectory["drift_v"])
    out["eta_drift"] = abs(trajectory["acceleration_v"])
    out["hodograph_eta_drift"] = abs(hodograph["drift_v"])
    secular = [hodograph["drift_u"], hodograph["drift_v"]]
    secular += [0.5 * hodograph["acceleration_u"], 0.5 * hodograph["acceleration_v"]]
    out["hodograph_drift"] = float(np.linalg.norm(secular))
    if tz != 0.0:
        out["zeta_over_xi"], out["distance_from_line"] = line_through_origin(s[:, 0], s[:, 2])
        slope, off = line_through_origin(s[:, 3], s[:, 5])
        out["zeta_rate_over_xi_rate"], out["hodograph_distance_from_line"] = slope, off
        c = secular_decomposition(_PHI, s[:, 4])
        oscillation = s[:, 4] - c[0] - c[1] * _PHI - c[2] * _PHI**2
        slope, off = line_through_origin(oscillation, s[:, 5])
        out["zeta_rate_over_eta_rate"], out["eta_rate_distance_from_line"] = slope, off
        xz = trace_ellipse(_PHI, s[:, 3], s[:, 5])
        out.update(
            {
                "xz_hodograph_centre_xi": xz["centre_u"],
                "xz_hodograph_centre_zeta": xz["centre_v"],
                "xz_hodograph_semi_major": xz["semi_major"],
                "xz_hodograph_semi_minor": xz["semi_minor"],
                "major_axis_angle_deg": xz["major_axis_angle_deg"],
                "axis_ratio": xz["axis_ratio"],
            }
        )
        phi = _PHI
        rest = s[:, 0] - tx / tz * s[:, 2]
        out["v10_residual"] = float(np.abs(rest - 2.0 * te * (1.0 - np.cos(phi))).max())
        out["v10_corrected_residual"] = float(np.abs(rest - 2.0 * te * (phi - np.sin(phi))).max())
        if tx != 0.0:
            out["tan_beta"] = _tan_beta(tau, s)
    return out


def thrust_traces(tau):
    """Geometry of the traces of a particle ejected from the target with a constant thrust.

    The zero-state motion (:func:`hodolib.relative.thrusting.thrusting_propagate`, n = 1)
    is sampled at 4001 points of two revolutions and measured by least squares
    (:func:`hodolib.numerics.traces.trace_ellipse`): the (xi, eta) ``trajectory`` and the
    (xi', eta') ``hodograph`` ellipses without their drift (``centre_xi``,
    ``centre_eta``, ``semi_major``, ``semi_minor``, ``axis_ratio``), the drifts
    ``xi_drift``, ``eta_drift_rate`` (coefficients of phi), ``eta_drift`` (the
    acceleration of the secular eta), ``hodograph_eta_drift`` and ``hodograph_drift`` (all
    secular coefficients of the hodograph). With an out-of-plane thrust: the lines through
    the origin of (xi, zeta), (xi', zeta') and of the oscillating eta' against zeta' (slopes
    and largest distances), the (xi', zeta') hodograph ellipse (``xz_hodograph_*``,
    ``major_axis_angle_deg``, ``axis_ratio``), the residuals of (V.10) as printed and
    corrected, and, with a radial thrust too, ``tan_beta``: zeta'/xi' at the maximum of
    xi' of the first revolution.

    Parameters
    ----------
    tau : tuple of float
        ``(tau_xi, tau_eta, tau_zeta)``.

    Examples
    --------
    >>> t = thrust_traces((1.0, 0.0, 0.0))
    >>> round(t["trajectory_centre_xi"], 9), round(t["eta_drift_rate"], 9)
    (1.0, 2.0)
    """
    return dict(_traces(tuple(float(x) for x in tau)))


def _thrust_example(item_id):
    ex = THRUST_EXAMPLES[item_id]
    measured = thrust_traces(ex.tau)
    keys = list(ex.printed) + list(ex.shown)
    return comparison(
        item_id,
        {k: measured[k] for k in keys},
        ex.printed,
        {k: TOLERANCE for k in ex.printed},
        TOLERANCE_REASON,
        errata=ex.errata,
        tau=list(ex.tau),
    )


for _id, _ex in THRUST_EXAMPLES.items():
    register(_id, _ex.description, _ex.line, functools.partial(_thrust_example, _id))
