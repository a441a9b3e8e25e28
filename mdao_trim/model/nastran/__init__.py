"""Read an MSC Nastran SOL 144 deck (through pyNastran) into the package's model objects."""

from dataclasses import dataclass
from pathlib import Path

from pyNastran.bdf.bdf import BDF

from mdao_trim.model.aero import AeroModel, UnitSystem
from mdao_trim.model.nastran.aero import param_value, read_aero
from mdao_trim.model.nastran.structure import read_structure
from mdao_trim.model.structure import Structure

__all__ = ["Deck", "SubcaseSelection", "read_aero", "read_deck", "read_structure"]

FT_LBF = UnitSystem("ft", "lbf")


@dataclass(frozen=True)
class SubcaseSelection:
    """Case control selections of one subcase (global entries inherited)."""

    subcase_id: int
    trim_id: int
    spc_id: int | None = None
    suport_id: int | None = None


@dataclass
class Deck:
    """Everything a SOL 144 analysis needs from one deck.

    Attributes
    ----------
    aero : AeroModel
    structure : Structure
        From :func:`~mdao_trim.model.nastran.structure.read_structure`.
    splines : list of SplineSpec
    trim_cases : list of TrimCase
        The TRIM cards, by id (only the selected subcase's one if a subcase was asked for).
    aunits, wtmass : float
        PARAM AUNITS and WTMASS (1.0 when absent).
    path : Path
    subcases : list of SubcaseSelection
    """

    aero: AeroModel
    structure: Structure
    splines: list
    trim_cases: list
    aunits: float
    wtmass: float
    path: Path
    subcases: list

    def trim_case(self, trim_id):
        for case in self.trim_cases:
            if case.trim_id == trim_id:
                return case
        raise ValueError(
            f"{self.path.name}: no TRIM {trim_id}; the deck has "
            f"{[c.trim_id for c in self.trim_cases]}"
        )


def _selection(bdf_model, subcase_id, subcase, path):
    def get(name):
        return subcase.get_parameter(name)[0] if subcase.has_parameter(name)[0] else None

    trim_id = get("TRIM")
    if trim_id is None:
        raise ValueError(f"{path.name}: subcase {subcase_id} selects no TRIM")
    if get("LOAD") is not None:
        # NASTRAN adds them to the trim equations; ignoring them would be a silent wrong answer
        raise ValueError(
            f"{path.name}: subcase {subcase_id} selects LOAD = {get('LOAD')}: applied static "
            "loads in a SOL 144 trim are not supported; remove the LOAD selection"
        )
    checks = (
        ("TRIM", trim_id, bdf_model.trims),
        ("SPC", get("SPC"), {**bdf_model.spcs, **bdf_model.spcadds}),
        ("SUPORT1", get("SUPORT1"), bdf_model.suport1),
    )
    for name, ident, cards in checks:
        if ident is not None and ident not in cards:
            raise ValueError(
                f"{path.name}: subcase {subcase_id} selects {name} = {ident}, "
                "which the bulk data does not define"
            )
    return SubcaseSelection(subcase_id, trim_id, get("SPC"), get("SUPORT1"))


def _subcases(bdf_model, path):
    deck = bdf_model.case_control_deck
    if deck is None:
        return []
    numbered = {k: s for k, s in deck.subcases.items() if k > 0}
    if not numbered and 0 in deck.subcases and deck.subcases[0].has_parameter("TRIM")[0]:
        numbered = {1: deck.subcases[0]}  # no SUBCASE: NASTRAN runs the global one as 1
    return [_selection(bdf_model, k, s, path) for k, s in sorted(numbered.items())]


def read_deck(path, units=FT_LBF, subcase=None):
    """Read a SOL 144 deck: aerodynamics, structure, splines, trim cases, case control.

    Parameters
    ----------
    path : str or Path
        The deck (executive, case control and bulk data; INCLUDEs are followed).
    units : UnitSystem
        Units the deck is written in (NASTRAN decks carry none).
    subcase : int, optional
        Keep only this subcase and its TRIM case.

    Returns
    -------
    Deck

    Raises
    ------
    FileNotFoundError
        If ``path`` is not a file.
    ValueError
        If pyNastran cannot read or cross-reference the deck (with its message), or the deck
        holds unsupported or inconsistent cards.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"NASTRAN deck {path} does not exist")
    bdf_model = BDF(debug=None)
    try:
        bdf_model.read_bdf(str(path), xref=False)
    except Exception as exc:
        raise ValueError(f"{path}: pyNastran could not read the deck: {exc}") from exc
    # Aero checks run first: they name missing grids and boxes more clearly than pyNastran.
    aero, splines, trim_cases = read_aero(bdf_model, units)
    try:
        bdf_model.cross_reference()
    except Exception as exc:
        raise ValueError(f"{path}: pyNastran could not cross-reference it: {exc}") from exc
    subcases = _subcases(bdf_model, path)
    if subcase is not None:
        subcases = [s for s in subcases if s.subcase_id == subcase]
        if not subcases:
            raise ValueError(f"{path.name}: there is no subcase {subcase}")
        trim_cases = [c for c in trim_cases if c.trim_id == subcases[0].trim_id]
    return Deck(
        aero,
        read_structure(bdf_model),
        splines,
        trim_cases,
        param_value(bdf_model, "AUNITS"),
        param_value(bdf_model, "WTMASS"),
        path,
        subcases,
    )
