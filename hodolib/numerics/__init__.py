"""Reference numerics the chapters share.

- :mod:`hodolib.numerics.differences` -- finite differences, Richardson extrapolation,
  observed orders of convergence;
- :mod:`hodolib.numerics.odes` -- stacked second-order systems integrated by DOP853;
- :mod:`hodolib.numerics.lambdified` -- sympy forms evaluated over stacked states;
- :mod:`hodolib.numerics.harmonic_analysis` -- periodic means, Fourier coefficients,
  forced oscillators;
- :mod:`hodolib.numerics.linear_systems` -- responses of linear systems to constant input;
- :mod:`hodolib.numerics.plane_curves` -- arc length, tangent angle, curvature, Frenet
  frame and osculating circle of plane curves;
- :mod:`hodolib.numerics.polylines` -- self-crossings of computed curves;
- :mod:`hodolib.numerics.traces` -- least-squares fits of computed traces;
- :mod:`hodolib.numerics.certificates` -- certificates of tangency and convexity.
"""
