"""``mdao-trim study NAME [--json OUT] [--plots DIR] [--cf VALUE]``, ``mdao-trim study --list``,
and ``mdao-trim study --deck DECK --problem min-hm|min-cdi|min-cd|min-wrbm|min-monitor
[--monitor NAME] [--subcase N] [--units L,F] [--unlink] [--flap-deg D] [--hm-max HM] [--tc T/C]
[--wing-group G]`` (the generic problems on any deck)."""

import sys
from pathlib import Path

from mdao_trim.cli.options import add_units, nonnegative_number, parse_units, positive_number
from mdao_trim.cli.outputs import Outputs, json_renderer


def add_parser(subparsers):
    """Register the ``study`` subcommand."""
    p = subparsers.add_parser(
        "study",
        help="run one of the paper's flap-scheduling studies (tables and figures)",
        description="Run a study of Zhao & Kapania 2017 on the embedded models; print a table "
        "of its cases, write JSON and plots. --list shows the study names.",
    )
    p.add_argument("name", nargs="?", help="study name (see --list)")
    p.add_argument("--list", action="store_true", help="list the studies and exit")
    p.add_argument("--json", metavar="OUT", help="write the results as JSON")
    p.add_argument("--plots", metavar="DIR", help="write the study's plots (PNG) here")
    p.add_argument(
        "--cf",
        type=nonnegative_number,
        metavar="VALUE",
        help="turbulent skin-friction coefficient instead of van Driest II (0: inviscid)",
    )
    deck = p.add_argument_group("the generic problems on your own SOL 144 deck")
    embedded = "a SOL 144 deck (or 'goland', 'bwb': embedded) instead of a study NAME"
    deck.add_argument("--deck", metavar="DECK", help=embedded)
    deck.add_argument("--problem", default="min-hm",
                      help="min-hm, min-cdi, min-cd, min-wrbm or min-monitor")  # fmt: skip
    deck.add_argument("--monitor", metavar="NAME[:COMPONENT]",
                      help="the monitor point of min-monitor, e.g. WGAL4 or WROOT:CMX")  # fmt: skip
    deck.add_argument("--subcase", type=int, help="the subcase (default the first)")
    add_units(deck)
    unlink = "schedule the AELINK dependents apart from the independents"
    deck.add_argument("--unlink", action="store_true", help=unlink)
    flap = "|rotation| bound of the design surfaces [deg] (default 10)"
    deck.add_argument("--flap-deg", type=positive_number, default=10.0, help=flap)
    deck.add_argument("--hm-max", type=positive_number,
                      help="|HM| bound of every surface [force*length of --units]")  # fmt: skip
    tc = "thickness ratio of the wing sections (min-cd's profile drag)"
    deck.add_argument("--tc", type=positive_number, metavar="T/C", help=tc)
    deck.add_argument("--wing-group", type=int, default=1,
                      help="CAERO1 IGID of the wing (WRBM strips; default 1)")  # fmt: skip
    p.set_defaults(func=run)


class Progress:
    """A one-line progress bar on standard error for long sweeps."""

    def __init__(self, total, width=30):
        self.done, self.total, self.width = 0, total, width

    def __call__(self):
        self.done += 1
        filled = int(self.width * self.done / self.total)
        bar = "#" * filled + "." * (self.width - filled)
        print(
            f"\r[{bar}] {self.done}/{self.total}",
            end="" if self.done < self.total else "\n",
            file=sys.stderr,
            flush=True,
        )


def _number(case, key, fmt):
    return format(case[key], fmt) if case[key] is not None else "-"


def _format(result):
    lines = [
        f"study {result['study']}",
        f"{'case':<52} {'CL':>8} {'CDi':>11} {'CD':>11} {'sum|HM|':>11} {'WRBM':>11} "
        f"{'time ms':>8}",
    ]
    for c in result["cases"]:
        lines.append(
            f"{c['name']:<52} {_number(c, 'CL', '8.4f'):>8} {_number(c, 'CDi', '11.5E'):>11} "
            f"{_number(c, 'CD', '11.5E'):>11} {_number(c, 'sum_abs_HM', '11.4g'):>11} "
            f"{_number(c, 'WRBM', '11.4g'):>11} {1e3 * c['time_s']:8.2f}"
        )
        if c["active_constraints"]:
            lines.append(
                f"{'':<4}active: {', '.join(c['active_constraints'][:8])}"
                + (" ..." if len(c["active_constraints"]) > 8 else "")
            )
    return "\n".join(lines)


def run(args):
    """Run the study, write the outputs, print its table; returns the exit status."""
    from mdao_trim.studies import STUDIES, check_name, model_of, run_study

    if args.list:
        for name, (_, description) in STUDIES.items():
            print(f"{name:<28} {description}")
        return 0
    if args.deck is not None:
        if args.name is not None:
            raise ValueError(f"give a study NAME or --deck, not both (got {args.name!r})")
        result, model = _deck_study(args)
    else:
        if args.name is None:
            raise ValueError(f"give a study name; the studies are: {', '.join(STUDIES)}")
        check_name(args.name)
        progress = Progress(13) if args.name.endswith("altitude") else None
        result, model = run_study(args.name, cf=args.cf, progress=progress), None
    outputs = Outputs({"--json": args.json}, {"--plots": args.plots})

    def plots(folder):
        from mdao_trim.plots import plot_study

        return plot_study(result, model or model_of(args.name), folder)

    written = outputs.write({"--json": json_renderer(result), "--plots": plots})
    print(_format(result))
    for path in written:
        print(f"wrote {path}")
    return 0


def _deck_study(args):
    """The study JSON and aero model of ``--deck``."""
    from mdao_trim.data import CASES
    from mdao_trim.studies.deck_study import DECK_PROBLEMS, deck_study

    if args.problem not in DECK_PROBLEMS:
        raise ValueError(f"--problem {args.problem!r}: choose from {', '.join(DECK_PROBLEMS)}")
    deck = CASES.get(args.deck, Path(args.deck))  # an embedded case by name, as sol144's
    if not deck.is_file():
        raise FileNotFoundError(f"--deck {args.deck}: no such file (or one of {sorted(CASES)})")
    return deck_study(
        deck, args.problem, subcase=args.subcase, units=parse_units(args.units),
        unlink=args.unlink, flap_deg=args.flap_deg, hm_max=args.hm_max,
        wing_group=args.wing_group, monitor=args.monitor, t_over_c=args.tc, cf=args.cf,
    )  # fmt: skip


def script_main(name, argv=None):
    """Entry point of ``run_scripts/<study>.py``: ``[--out DIR] [--cf VALUE]``.

    Writes ``DIR/<name>.json`` and the plots into DIR (default ``out/<name>``).
    """
    import argparse

    from mdao_trim.cli import main
    from mdao_trim.studies import STUDIES

    parser = argparse.ArgumentParser(description=f"{name}: {STUDIES[name][1]}")
    parser.add_argument("--out", default=f"out/{name}", help="output folder")
    parser.add_argument("--cf", help="turbulent skin-friction coefficient (default van Driest II)")
    args = parser.parse_args(argv)
    command = ["study", name, "--json", f"{args.out}/{name}.json", "--plots", args.out]
    return main(command + (["--cf", args.cf] if args.cf else []))
