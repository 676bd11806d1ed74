"""The command line: ``python -m hodolib.examples [--list] [ID ...]``."""

import argparse
import json
import sys

from hodolib.examples.registry import EXAMPLES, example

__all__ = ["main"]

JSON_HELP = """\
Each example is printed as one JSON object (several ids: a list of them):

  id                the catalogue id
  description       one line: what is recomputed
  line              line of the report's OCR text where the example starts (as in the catalogue)
  computed          the recomputed quantities, name -> value; for an example the report
                    computed with an approximate scheme, scheme -> (name -> value), and
                    `compared` names the scheme set against the print
  printed           the numbers the report prints, name -> value (the reference)
  difference        computed - printed, of the structure of `computed`
  tolerance         {"value": name -> the agreement to expect, "reason": where it comes from}
  within_tolerance  name -> whether |difference| <= tolerance, for every printed value
  errata            name -> the known erratum (or open question) that explains a difference
                    beyond the tolerance; every value outside its tolerance is named here

and entries of the example's own (the inputs, the lines where values are printed, a
recomputation from the report's printed inputs). Exit status: 0, or 2 for an unknown id.
"""


def main(argv=None):
    """Print worked examples as JSON, or list them (exit status 2 for an unknown id).

    Examples
    --------
    >>> main(["--list"])  # doctest: +ELLIPSIS
    altman:example:areal-map-O1 ... Altman ...
    ...
    culp:example:sample-maneuver ... Culp ...
    ...
    0
    >>> main(["eades:example:tabel-III.1-case-02"])
    2
    """
    parser = argparse.ArgumentParser(
        prog="python -m hodolib.examples",
        description="Recompute the reports' worked examples and set them beside the printed "
        "numbers.",
        epilog=JSON_HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("ids", nargs="*", metavar="ID", help="catalogue ids of examples")
    parser.add_argument(
        "--list", action="store_true", help="list the examples, one line of description each"
    )
    args = parser.parse_args(argv)
    if args.list:
        width = max(map(len, EXAMPLES))
        for key in sorted(EXAMPLES):
            print(f"{key:<{width}}  {EXAMPLES[key].description}")
        return 0
    if not args.ids:
        parser.print_usage(sys.stderr)
        print("error: give an example id, or --list", file=sys.stderr)
        return 2
    outputs = []
    for item_id in args.ids:
        try:
            outputs.append(example(item_id))
        except ValueError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
    print(json.dumps(outputs[0] if len(outputs) == 1 else outputs, indent=2, sort_keys=True))
    return 0
