"""Reference numerics the chapters share: finite differences, Richardson extrapolation
and observed orders of convergence, certificates of tangency and convexity, integration of
lambdified sympy systems.
"""
