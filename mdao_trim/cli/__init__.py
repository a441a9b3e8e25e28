"""Command-line interface: ``mdao-trim SUBCOMMAND ...``.

Each subcommand lives in its own module of this package and exposes ``add_parser(subparsers)``
(which registers its arguments and sets ``func``) and the function it runs. Building the parser
imports only these modules, which import nothing heavy at the top: each run function imports
what it needs, so ``mdao-trim --help`` and ``mdao-trim idrag`` start at once.

Bad input (an option, a path, a deck, an input file) ends the run with exit status 2 and one
line on standard error, ``mdao-trim CMD: error: ...``, before any output file is written. The
package's warnings (a trim outside the linear range, Mach above 0.95) follow a successful run's
results on standard error as ``mdao-trim CMD: warning: ...``.

Outside mpirun the command runs OpenMDAO serially (`serial_openmdao`).
"""

import argparse
import importlib
import os
import signal
import sys
import warnings
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parents[1]

SUBCOMMANDS = ("idrag", "sol144", "static", "study", "stability", "n2", "report")
WITHOUT_OPENMDAO = ("idrag", "static")  # they import no OpenMDAO: nothing to set up


def serial_openmdao():
    """Set ``OPENMDAO_USE_MPI=0`` in this process unless it is set or OpenMDAO detects an MPI
    launcher (`openmdao.utils.mpi.under_mpi`: mpirun, srun, ... of more than one process).

    With the variable unset, OpenMDAO imports mpi4py in every ``om.Problem`` and petsc4py in
    every ``compute_totals`` where they are installed, even in a serial run: 41 MB and about
    0.35 s of a cold process (docs/scale.md). Under mpirun nothing changes, so a parallel
    multipoint run keeps MPI. A process of ours only: a library import leaves the environment
    alone (a script's own ``mpirun`` children would inherit it).
    """
    if "OPENMDAO_USE_MPI" in os.environ:
        return
    from openmdao.utils.mpi import under_mpi

    if not under_mpi():
        os.environ["OPENMDAO_USE_MPI"] = "0"


class ArgumentParser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line, like the run errors."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser():
    """Return the top-level argument parser with every subcommand registered."""
    parser = ArgumentParser(
        prog="mdao-trim",
        description="Static aeroelastic trim and flap-schedule optimization (Zhao & Kapania 2017).",
    )
    subparsers = parser.add_subparsers(dest="command", required=True)
    for name in SUBCOMMANDS:
        importlib.import_module(f"mdao_trim.cli.{name}").add_parser(subparsers)
    return parser


def error_message(exc):
    """The text of an error that bad input raises, on one line."""
    if isinstance(exc, MemoryError):
        text = f"not enough memory ({exc or 'an allocation failed'})"
    elif isinstance(exc, OSError) and exc.filename is not None:
        text = f"{exc.filename}: {exc.strerror}"
    else:
        text = str(exc)
    return "; ".join(line.strip() for line in text.splitlines() if line.strip())


def main(argv=None):
    """Entry point of the ``mdao-trim`` console script; returns the exit status."""
    if hasattr(signal, "SIGXFSZ"):
        # past a file-size limit a write then fails with EFBIG instead of killing the process
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exc:  # --help (0) or a usage error (2), already printed
        return exc.code
    if args.command not in WITHOUT_OPENMDAO:
        serial_openmdao()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")
        try:
            status = args.func(args) or 0
        except (ValueError, OSError, MemoryError) as exc:
            print(f"mdao-trim {args.command}: error: {error_message(exc)}", file=sys.stderr)
            return 2
    # the package's own warnings (linear range, Prandtl-Glauert, ...), one line each, after
    # the results; a failed run prints its one error line only
    for warning in caught:
        if Path(warning.filename).resolve().is_relative_to(_PACKAGE):
            text = error_message(warning.message)
            print(f"mdao-trim {args.command}: warning: {text}", file=sys.stderr)
    return status


if __name__ == "__main__":
    sys.exit(main())
