"""Altman, Section 2.5.1: a minimum-fuel intermediate-thrust point with its multipliers.

The report works the minimum-fuel transfer with free central angle and free time
analytically and prints no numbers: along an intermediate-thrust subarc (I.T.S.) the
transversality conditions give ``tau_5F = 1``, ``K_4 = 0``, ``K = 0``; then ``tau_3 = 0``
(2-79), ``tau_1 = K_6 sin(gamma)/sin(phi)`` (2-80), ``tau_2`` from (2-81),
``tau_5 = K_6 V_e / m`` (2-83), and the thrust angle from (2-85). This example builds such
a point on Altman's reference ellipse O1, with ``K_6 = m_F / V_e`` (from ``tau_5F = 1``),
maps its multipliers to Cartesian costates (:func:`hodolib.hodograph.primer.cartesian_costates`)
and recomputes, by Lawden's Cartesian theory, the values the report states exactly: the
switching function and the Hamiltonian vanish, the primer points along the thrust, and
``tau_3`` stays zero (its rate, by central differences of an integration of the Cartesian
costates, vanishes at the roots of (2-84)). Both roots of (2-84) are computed:
``tan gamma = tan phi (1 +- sqrt(C / (C + R cos phi)))``; the report prints the ``+`` one.
"""

import numpy as np

from hodolib.examples.registry import comparison, register
from hodolib.hodograph.primer import cartesian_costates, hodographic_adjoints, integrate_primer
from hodolib.numerics.differences import central_difference

__all__ = ["MIN_FUEL_CASE", "its_point", "min_fuel_example"]

#: The case, O1 (C = 1, R = 0.5) at phi = 1, nu = 1.3, mass 0.8, final mass 0.5, V_e = 1.5,
#: mass flow 0.02.
MIN_FUEL_CASE = dict(R=0.5, C=1.0, phi=1.0, nu=1.3, m=0.8, m_F=0.5, V_e=1.5, epsilon=0.02)


def its_point(R, C, phi, nu, m, m_F, V_e, epsilon, root=+1, gamma=None, step=1e-3):
    """An I.T.S. point of the minimum-fuel problem and Lawden's checks of it.

    Parameters
    ----------
    R, C, phi, nu, m : float
        The state.
    m_F : float
        Final mass (``K_6 = m_F / V_e``).
    V_e, epsilon : float
        Exhaust speed and mass flow.
    root : {+1, -1}
        Which root of (2-84): ``tan gamma = tan phi (1 + root sqrt(C / (C + R cos phi)))``.
    gamma : float, optional
        A thrust angle to use instead of the root (to show that the checks can fail).
    step : float
        Step of the central difference of ``tau_3``.

    Returns
    -------
    dict
        ``gamma``, ``tau`` (tau_1..tau_5), ``K_6``, and Lawden's values: ``switching``
        (``|lambda_v| V_e / m - lambda_m``), ``hamiltonian``, ``primer_angle`` (of
        ``lambda_v`` above the local horizon), ``tau3_rate`` (central difference).

    Examples
    --------
    >>> p = its_point(**MIN_FUEL_CASE)
    >>> abs(p["switching"]) < 1e-12 and abs(p["hamiltonian"]) < 1e-12
    True
    >>> abs(p["tau3_rate"]) < 1e-9
    True
    >>> abs(its_point(**MIN_FUEL_CASE, gamma=0.3)["tau3_rate"]) > 1e-4
    True
    """
    W = C + R * np.cos(phi)
    if gamma is None:
        t = np.tan(phi) * (1.0 + root * np.sqrt(C / W))
        gamma = float(np.arctan(t))
    K6 = m_F / V_e
    tau1 = K6 * np.sin(gamma) / np.sin(phi)
    tau2 = K6 * (C * np.cos(phi) * np.sin(gamma) - W * np.sin(phi - gamma)) / (C * np.sin(phi))
    tau = np.array([tau1, tau2, 0.0, 0.0, K6 * V_e / m])
    x = np.array([R, C, phi, nu, m])
    cart, lam = cartesian_costates(x, tau)
    lv = lam[2:4]
    j_r = np.array([np.cos(nu), np.sin(nu)])
    j_nu = np.array([-np.sin(nu), np.cos(nu)])
    r, v = cart[:2], cart[2:4]
    rn = np.linalg.norm(r)
    H = lam[:2] @ v - lv @ r / rn**3 + epsilon * V_e / m * np.linalg.norm(lv) - lam[4] * epsilon

    def tau3_at(t):
        if t == 0.0:
            return 0.0  # tau_3 = 0 at the point (its weight in the first difference is 0)
        arc = integrate_primer(
            r, v, m, lam[:2], lv, lam[4], [0.0, t], epsilon=epsilon, V_e=V_e, rtol=1e-13, atol=1e-13
        )
        return float(hodographic_adjoints(arc)[1][-1, 2])

    rate = float(
        central_difference(
            lambda t: np.array([tau3_at(float(tk)) for tk in t]), np.array([0.0]), step
        )[0]
    )
    return {
        "gamma": gamma,
        "tau": tau.tolist(),
        "K_6": K6,
        "switching": float(np.linalg.norm(lv) * V_e / m - lam[4]),
        "hamiltonian": float(H),
        "primer_angle": float(np.arctan2(lv @ j_r, lv @ j_nu)),
        "tau3_rate": rate,
    }


def min_fuel_example():
    """The worked example: both roots of (2-84) at the case :data:`MIN_FUEL_CASE`."""
    computed, printed, tol = {}, {}, {}
    for name, root in (("plus", +1), ("minus", -1)):
        p = its_point(**MIN_FUEL_CASE, root=root)
        computed[f"{name}_gamma"] = p["gamma"]
        computed[f"{name}_switching"] = p["switching"]
        computed[f"{name}_hamiltonian"] = p["hamiltonian"]
        computed[f"{name}_tau3_rate"] = p["tau3_rate"]
        computed[f"{name}_primer_minus_gamma"] = float(
            np.angle(np.exp(1j * (p["primer_angle"] - p["gamma"])))
        )
        for k in ("switching", "hamiltonian", "tau3_rate", "primer_minus_gamma"):
            printed[f"{name}_{k}"] = 0.0
            tol[f"{name}_{k}"] = 1e-8
    # tau_5 = K_6 V_e / m at the final mass, with K_6 = m_F / V_e
    final = its_point(**dict(MIN_FUEL_CASE, m=MIN_FUEL_CASE["m_F"]))
    computed["tau_5F"] = final["tau"][4]
    printed["tau_5F"], tol["tau_5F"] = 1.0, 1e-12
    return comparison(
        "altman:example:min-fuel-free-angle-free-time",
        computed,
        printed,
        tol,
        "the report's values are exact (zero switching function and Hamiltonian on the I.T.S., "
        "thrust along the primer, tau_3 constant, tau_5F = 1); Lawden's Cartesian values are "
        "computed to rounding (1e-15) and the rate of tau_3 by central differences of an "
        "integration at 1e-13 (error 1e-10)",
    )


register(
    "altman:example:min-fuel-free-angle-free-time",
    "Altman 2.5.1: an intermediate-thrust point of the minimum-fuel problem, both roots of "
    "(2-84), checked against Lawden's primer",
    1726,
    min_fuel_example,
)
