"""The two-body core that serves all three reports.

- :mod:`hodolib.twobody.conics` -- conic sections, anomalies, Kepler's equation, elements
  and state;
- :mod:`hodolib.twobody.integrator` -- the independent numerical reference (scipy DOP853);
- :mod:`hodolib.twobody.validation` -- the input checks every public function uses.
"""
