"""Eades's relative motion from two of Altman's velocity hodographs.

Two satellites in one plane, each on its Kepler orbit, are described by Altman's
hodograph parameters ``(C, R, Psi)`` and their polar angles ``nu`` (Altman, Section 1.3):
position ``r = mu / (C (C + R cos phi))`` along ``nu`` and velocity ``V = C j_nu + R j_R``
with ``phi = nu - Psi``. The motion of one relative to the other, in the rotating frame of
the second (the *target*; Eades, Appendix A), is the difference of the two states turned
into that frame, ``x`` radial, ``y`` along-track, with the rates seen in the frame
(:func:`hodolib.relative.motion.inertial_to_rotating`). Nothing is linearised: the velocity
part traces the relative-motion hodograph of the exact motion, of which Eades's velocity
ellipse (:func:`hodolib.relative.ellipse.relative_velocity`) is the linear approximation.
"""

import numpy as np

from hodolib.hodograph.parameters import hodograph_state
from hodolib.relative.motion import inertial_to_rotating
from hodolib.twobody.validation import finite

__all__ = ["relative_state_from_hodographs"]


def _planar_to_spatial(x):
    return np.concatenate([x, np.zeros(x.shape[:-1] + (1,))], axis=-1)


def relative_state_from_hodographs(chaser, nu, target, nu_T, mu=1.0):
    """Relative state of a chaser in a target's rotating frame, from their hodographs.

    Parameters
    ----------
    chaser, target : tuple of array_like
        Altman's hodograph parameters ``(C, R, Psi)`` of each orbit (``C > 0``, ``R >= 0``;
        counterclockwise motion, as in the report).
    nu, nu_T : array_like
        Polar angles of the chaser and of the target at the same instants, radians,
        broadcast together (and against the parameters).
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray
        ``(x, y, z, x dot, y dot, z dot)``, shape ``broadcast(...) + (6,)``; ``z`` and
        ``z dot`` vanish. In canonical units with a target circle of radius 1 (``n = 1``)
        this is Eades's dimensionless state.

    Examples
    --------
    On the unit circle, a chaser 0.1 rad ahead on the same circle is at ``y = sin 0.1``,
    ``x = cos 0.1 - 1``, and does not move in the target's frame:

    >>> s = relative_state_from_hodographs((1.0, 0.0, 0.0), 0.1, (1.0, 0.0, 0.0), 0.0)
    >>> np.round(s, 12) + 0.0
    array([-0.00499583,  0.09983342,  0.        ,  0.        ,  0.        ,  0.        ])
    >>> relative_state_from_hodographs((1.0, 0.0, 0.0), np.nan, (1.0, 0.0, 0.0), 0.0)
    Traceback (most recent call last):
    ...
    ValueError: nu must be finite; got nan
    """
    nu = finite("nu", nu)
    nu_T = finite("nu_T", nu_T)
    C, R, Psi = chaser
    C_T, R_T, Psi_T = target
    r, v = hodograph_state(C, R, Psi, nu - np.asarray(Psi, dtype=float), mu)
    r_T, v_T = hodograph_state(C_T, R_T, Psi_T, nu_T - np.asarray(Psi_T, dtype=float), mu)
    r, v, r_T, v_T = np.broadcast_arrays(r, v, r_T, v_T)
    return inertial_to_rotating(
        _planar_to_spatial(r),
        _planar_to_spatial(v),
        _planar_to_spatial(r_T),
        _planar_to_spatial(v_T),
    )
