"""Linear time-invariant systems driven by a constant input.

For ``x' = A x + B u`` with a constant input ``u`` the state reached from rest is
``Gamma(t) u`` with ``Gamma(t) = int_0^t exp(A (t - s)) B ds``. Van Loan's method computes
``Gamma`` as a block of one matrix exponential of the augmented system, with no closed
form of the solution and no quadrature: an independent reference for a closed-form forced
response (C. F. Van Loan, *Computing integrals involving the matrix exponential*, IEEE
Trans. Automat. Control 23, 1978).
"""

import numpy as np
from scipy.linalg import expm

from hodolib.twobody.validation import finite

__all__ = ["constant_input_response"]


def constant_input_response(system, inputs, t):
    """Forced response ``Gamma(t) = int_0^t exp(A (t - s)) B ds`` of ``x' = A x + B u``.

    ``Gamma`` is the upper-right block of ``exp(M t)`` for the augmented matrix
    ``M = [[A, B], [0, 0]]`` (Van Loan's method).

    Parameters
    ----------
    system : array_like
        ``A``, shape ``(n, n)``.
    inputs : array_like
        ``B``, shape ``(n, m)``.
    t : array_like
        Times, any shape and sign.

    Returns
    -------
    ndarray
        Shape ``t.shape + (n, m)``.

    Examples
    --------
    A constant force on a free particle, ``x'' = u``, moves it by ``u t**2 / 2``:

    >>> a = [[0.0, 1.0], [0.0, 0.0]]
    >>> np.round(constant_input_response(a, [[0.0], [1.0]], [1.0, 2.0])[..., 0], 12)
    array([[0.5, 1. ],
           [2. , 2. ]])
    >>> constant_input_response(a, [[0.0, 1.0]], 1.0)
    Traceback (most recent call last):
    ...
    ValueError: inputs must have shape (2, m); got shape (1, 2)
    """
    a = finite("system", system)
    b = finite("inputs", inputs)
    if a.ndim != 2 or a.shape[0] != a.shape[1]:
        raise ValueError(f"system must be a square matrix; got shape {a.shape}")
    n = a.shape[0]
    if b.ndim != 2 or b.shape[0] != n:
        raise ValueError(f"inputs must have shape ({n}, m); got shape {b.shape}")
    m = b.shape[1]
    t = finite("t", t)
    augmented = np.zeros((n + m, n + m))
    augmented[:n, :n] = a
    augmented[:n, n:] = b
    exponentials = expm(t.reshape(-1, 1, 1) * augmented)
    return exponentials[:, :n, n:].reshape(t.shape + (n, m))
