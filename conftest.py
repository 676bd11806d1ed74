"""Test-session set-up shared by the doctests of hodolib/ and the tests of tests/."""

import linecache

_checkcache = linecache.checkcache


def _tolerant_checkcache(filename=None):
    # sympy's lambdify puts each generated function's source in linecache and removes it
    # when the function is garbage collected. A collection during checkcache's loop (which
    # doctest's debugger runs before every example) removes a key the loop has already
    # listed, and checkcache raises KeyError: the check is then simply made again.
    while True:
        try:
            return _checkcache(filename)
        except KeyError:
            continue


linecache.checkcache = _tolerant_checkcache
