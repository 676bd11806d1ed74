"""The mutation test of the ledger: a misprinted transcription must fail its own item.

A mutant is a chapter executed as if the report had printed one item differently: the
item's transcription returns :func:`hodolib.edition.verify.mutant` of the printed form
(one side scaled by 8/7). The item's own derivation or check must then fail, and the
failure must name that item; a mutant that survives, or that only a later item catches,
shows a layer that does not test what its name says.

Executing a chapter once per mutant costs the whole chapter each time. Here the chapter
is executed once, in this process, and at the first transcription of each item to be
mutated the process forks: the child carries on as the mutant (the transcription, and
every later one of the same item, returns the perturbed form), the parent waits for its
verdict and carries on with the printed form. Everything before the transcription is the
same in the mutant as in a fresh execution, so the verdict is the one a fresh execution
with the item perturbed would give; the child runs only from the transcription to its
item's failure, or to the end of the chapter if it survives.

The chapter's cells run in an IPython shell of this process (:func:`execute_chapter`), as
the book's kernel would run them, with the figures written to a folder of their own.
"""

import json
import os
import re
import signal
import sys
import time

#: The environment variable naming the one item whose transcription is perturbed, as
#: ``id`` or ``id@lhs`` (the side of an equation; the right by default). A mutant child
#: sets it for itself, and :func:`hodolib.edition.verify.transcribe` reads it.
MUTATE_ENV = "HODOLIB_MUTATE"

#: A verification failure names its item first: ``"culp:eq:4: derived and printed ..."``.
_FAILED_ITEM = re.compile(r"^([a-z]+:[a-z]+:[^:\s]+):")


class _Plan:
    """The mutants wanted in this execution, and the verdicts gathered so far."""

    def __init__(self, wanted, timeout, progress):
        # "id" or "id@lhs" in the order drawn; None: both sides of every item transcribed
        self.wanted = None if wanted is None else dict.fromkeys(wanted)
        self.timeout = timeout
        self.progress = progress
        self.verdicts = {}


_PLAN = None  # set in the parent by arm()
_TARGET = None  # set in a mutant child: the mutant it carries
_VERDICT_FD = None  # a mutant child's end of the pipe to its parent


def arm(wanted, *, timeout=300, progress=None):
    """Fork a mutant at the first transcription of each of ``wanted`` in this process.

    Parameters
    ----------
    wanted : iterable of str, or None
        Mutants as ``id`` (the right side of an equation, or the expression) or ``id@lhs``;
        None for both sides of every item the chapter transcribes.
    timeout : int
        Seconds a mutant may run before it is stopped and reported as timed out.
    progress : callable, optional
        Called with each verdict (a dict) as it arrives.
    """
    global _PLAN
    _PLAN = _Plan(wanted, timeout, progress)


def branch(item_id):
    """Fork the mutants of ``item_id`` that are wanted and not yet tried; return nothing.

    Called by :func:`hodolib.edition.verify.transcribe` before it returns. In a mutant
    child, or when nothing is armed, it does nothing.
    """
    if _PLAN is None or _TARGET is not None:
        return
    for name in (item_id, f"{item_id}@lhs"):
        wanted = _PLAN.wanted is None or name in _PLAN.wanted
        if wanted and name not in _PLAN.verdicts:
            verdict = _fork(name)
            if verdict is not None:  # None: this is the child, which runs on as the mutant
                _PLAN.verdicts[name] = verdict
                if _PLAN.progress is not None:
                    _PLAN.progress(verdict)
            else:
                return


def _fork(name):
    """Fork a child carrying mutant ``name``; in the parent wait for and return its verdict,
    in the child return None."""
    global _TARGET, _VERDICT_FD
    read_end, write_end = os.pipe()
    sys.stdout.flush()
    sys.stderr.flush()
    start = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        os.close(read_end)
        _TARGET, _VERDICT_FD = name, write_end
        os.environ[MUTATE_ENV] = name
        # the mutant's own output would interleave with the parent's
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        signal.alarm(_PLAN.timeout)  # SIGALRM's default action ends the child
        return None
    os.close(write_end)
    with os.fdopen(read_end, "rb") as pipe:
        message = pipe.read()
    _, status = os.waitpid(pid, 0)
    seconds = time.perf_counter() - start
    if message:
        verdict = json.loads(message)
    elif os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGALRM:
        verdict = {"outcome": "timed out", "detail": f"stopped after {_PLAN.timeout} s"}
    else:
        verdict = {"outcome": "crashed", "detail": f"the mutant ended with status {status}"}
    return {"item": name, **verdict, "seconds": round(seconds, 1)}


def in_mutant():
    """Whether this process is a mutant child."""
    return _TARGET is not None


def verdict(error, target):
    """The outcome of mutant ``target`` whose execution ended with ``error`` (None: clean).

    Examples
    --------
    >>> from hodolib.edition.verify import VerificationError
    >>> verdict(VerificationError("culp:eq:4: derived and printed differ"), "culp:eq:4@lhs")
    {'outcome': 'killed', 'detail': 'its own layer failed'}
    >>> verdict(VerificationError("culp:eq:5: derived and printed differ"), "culp:eq:4")
    {'outcome': 'caught downstream', 'detail': 'first failure on culp:eq:5'}
    >>> verdict(ZeroDivisionError(), "culp:eq:4")["detail"]
    'the chapter failed outside a verification layer (ZeroDivisionError)'
    >>> verdict(None, "culp:eq:4")["outcome"]
    'survived'
    """
    from hodolib.edition.verify import VerificationError

    item = target.partition("@")[0]
    if error is None:
        return {"outcome": "survived", "detail": "the chapter ran clean"}
    # the outermost verification failure, through chained exceptions
    seen = error
    while seen is not None and not isinstance(seen, VerificationError):
        seen = seen.__cause__ or seen.__context__
    if seen is None:
        return {
            "outcome": "caught downstream",
            "detail": f"the chapter failed outside a verification layer ({type(error).__name__})",
        }
    failed = _FAILED_ITEM.match(str(seen))
    if failed and failed.group(1) == item:
        return {"outcome": "killed", "detail": "its own layer failed"}
    return {
        "outcome": "caught downstream",
        "detail": f"first failure on {failed.group(1) if failed else str(seen)[:80]}",
    }


def finish(error):
    """End a mutant child: send the verdict of ``error`` (None: it ran clean) and exit."""
    os.write(_VERDICT_FD, json.dumps(verdict(error, _TARGET)).encode())
    os._exit(0)


def execute_chapter(path, wanted, *, timeout=300, progress=None):
    """Execute a chapter once, forking a mutant at each wanted item; return the verdicts.

    Parameters
    ----------
    path : pathlib.Path
        A chapter (a MyST-Markdown notebook).
    wanted : iterable of str, or None
        Mutants as ``id`` or ``id@lhs``; None for both sides of every item transcribed.
    timeout : int
        Seconds a mutant may run.
    progress : callable, optional
        Called with each verdict as it arrives.

    Returns
    -------
    verdicts : list of dict
        One per wanted mutant, in the order wanted: ``item``, ``outcome`` (``killed``,
        ``survived``, ``caught downstream``, ``timed out``, ``crashed``, or ``not reached``
        when the chapter never transcribed the item) and ``detail``.
    error : str or None
        Why the chapter itself (with every item as printed) failed, if it did.
    """
    import jupytext
    from IPython.core.interactiveshell import InteractiveShell
    from traitlets.config import Config

    config = Config()
    config.HistoryManager.enabled = False  # its writer thread must not cross a fork
    shell = InteractiveShell.instance(config=config)
    arm(wanted, timeout=timeout, progress=progress)
    os.chdir(path.parent)
    error = None
    for cell in jupytext.read(path).cells:
        if cell.cell_type != "code":
            continue
        result = shell.run_cell(cell.source, store_history=False, silent=True)
        failure = result.error_before_exec or result.error_in_exec
        if failure is not None:
            if in_mutant():
                finish(failure)
            error = f"{type(failure).__name__}: {failure}"
            break
    if in_mutant():
        finish(None)
    if _PLAN.wanted is None:
        return list(_PLAN.verdicts.values()), error
    verdicts = [
        _PLAN.verdicts.get(name, {"item": name, "outcome": "not reached", "detail": ""})
        for name in _PLAN.wanted
    ]
    return verdicts, error
