"""The SUBCOM blocks of a SOL 101 case control: subcases whose results are a linear
combination of the static subcases before them (SUBSEQ), as the QRG defines them.

pyNastran 1.3.4 reads a SUBCOM block's statements into the SUBCASE before it (its LABEL,
its TEMP(LOAD) and a SUBSEQ would become that subcase's), so `split` takes the blocks out
of the case-control lines first and rebuilds the case control from the rest. SUBSEQ = R1,
..., Rn: Rn applies to the most recent SUBCASE before the SUBCOM, R(n-1) to the one before,
and so on (other SUBCOMs are not among them: MSC's v10112 demonstration deck, SUBCOM 40
SUBSEQ = 5320. is 5320 x SUBCASE 20, the last SUBCASE). The block may give LABEL (SUBTITLE,
TITLE), the TEMP(LOAD) set whose temperatures the combination's stresses take out (NASTRAN
requires it when the subcases combined have thermal loads), GPFORCE, and output requests;
anything else (LOAD, SPC, ...) is refused, and so are SYMCOM / SYMSEQ.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from pyNastran.bdf.case_control_deck import CaseControlDeck

from mdao_trim.model.cards import StaticCombination
from mdao_trim.model.nastran.reading import gpforce_request, temperature_set

_BLOCK = re.compile(r"^\s*(SUBCASE|SUBCOM|SYMCOM)\s*=?\s*(\d+)\s*$", re.IGNORECASE)
_STATEMENT = re.compile(r"^\s*([A-Z0-9]+)\s*(?:\(([^)]*)\))?\s*=\s*(.*)$", re.IGNORECASE)
_NUMBERS = re.compile(r"^[\s,0-9.+\-EeDd]+$")
#: OUTPUT(PLOT), OUTPUT(POST), OUTPUT(XYPLOT) ...: plot and post-processing to BEGIN BULK
_OUTPUT_SECTION = re.compile(r"^\s*OUTPUT\s*(\(\s*[A-Z]+\s*\))?\s*$", re.IGNORECASE)
#: output requests a SUBCOM may carry (they do not change its answer)
_OUTPUTS = {"DISP", "DISPLACEMENT", "STRESS", "STRAIN", "FORCE", "ELFORCE", "SPCF",
            "SPCFORCES", "SPCFORCE", "OLOAD", "MPCF", "MPCFORCES", "ESE", "GPKE", "GPSTRESS",
            "STRFIELD", "ECHO"}  # fmt: skip
_LABELS = ("LABEL", "SUBTITLE", "SUBTIT", "TITLE")
_TEMPERATURES = ("TEMP", "TEMPERATURE")


@dataclass
class CombinationBlock:
    """One SUBCOM: id, label, SUBSEQ factors, the TEMP(LOAD) set, its GPFORCE request and the
    ids of the SUBCASEs before it (case-control order)."""

    id: int
    preceding: list
    label: str = ""
    factors: list = field(default_factory=list)
    temperature: int | None = None
    gpforce: str | None = None

    def terms(self, static_ids) -> list[tuple[int, float]]:
        """(subcase id, factor) of its SUBSEQ over the static subcases ``static_ids`` among
        those before it, the last factor to the latest subcase."""
        before = [i for i in self.preceding if i in set(static_ids)]
        if not self.factors:
            raise ValueError(f"SUBCOM {self.id}: no SUBSEQ; give the factors of the subcases")
        if len(self.factors) > len(before):
            raise ValueError(
                f"SUBCOM {self.id}: SUBSEQ has {len(self.factors)} factors, but only "
                f"{len(before)} static subcases precede it ({before})"
            )
        return list(zip(before[len(before) - len(self.factors) :], self.factors, strict=True))

    def combination(self, bdf_model, static_ids, bad) -> StaticCombination:
        """Its `StaticCombination`: terms over ``static_ids``, its TEMP(LOAD) set
        (`reading.temperature_set`, unsupported cards into ``bad``), its GPFORCE request
        (else the global one)."""
        temps = None
        if self.temperature is not None:
            what = f"SUBCOM {self.id} TEMP(LOAD)"
            temps = temperature_set(bdf_model, self.temperature, what, bad)
        top = bdf_model.case_control_deck.subcases[0]  # the global output requests
        default = top.get_parameter("GPFORCE")[0] if top.has_parameter("GPFORCE")[0] else None
        request = gpforce_request(top, self.gpforce or default, self.id)
        return StaticCombination(self.id, self.label, self.terms(static_ids), temps, request)


def split(bdf_model, path) -> list[CombinationBlock]:
    """Take the SUBCOM blocks out of ``bdf_model``'s case control (rebuilt from the other
    lines) and return them; SYMCOM refused."""
    cc = bdf_model.case_control_deck
    if cc is None:
        return []
    kept, blocks, current, seen = [], [], None, []
    for line in cc.lines:
        if _OUTPUT_SECTION.match(line.split("$")[0]):
            current = None  # no block reads on into the plot / post-processing section
        m = _BLOCK.match(line.split("$")[0])
        if m:
            kind, ident = m[1].upper(), int(m[2])
            if kind == "SYMCOM":
                raise ValueError(f"{path.name}: case control SYMCOM {ident}: symmetry "
                                 "combinations are not supported; combine the subcases "
                                 "with SUBCOM / SUBSEQ")  # fmt: skip
            if kind == "SUBCOM":
                current = CombinationBlock(ident, list(seen))
                blocks.append(current)
                continue
            seen.append(ident)
            current = None
        if current is None:
            kept.append(line)
        else:
            _statement(current, line, path)
    if blocks:
        bdf_model.case_control_deck = CaseControlDeck(kept, log=bdf_model.log)
    return blocks


def _statement(block, line, path):
    """Read one line of a SUBCOM block into ``block``."""
    text = line.split("$")[0].strip()
    if not text:
        return
    m = _STATEMENT.match(text)
    if m is None and block.factors and _NUMBERS.match(text):  # SUBSEQ continued
        m = _STATEMENT.match(f"SUBSEQ = {text}")
    if m is None:
        raise ValueError(f"{path.name}: SUBCOM {block.id}: cannot read {text!r}")
    key, option, value = m[1].upper(), (m[2] or "").upper(), m[3].strip()
    if key == "SUBSEQ":
        try:
            block.factors += [float(v) for v in value.replace(",", " ").split()]
        except ValueError:
            what = f"{path.name}: SUBCOM {block.id}: SUBSEQ = {value}"
            raise ValueError(f"{what}: give its factors as numbers") from None
    elif key in _LABELS:
        block.label = block.label if key != "LABEL" and block.label else value
    elif key in _TEMPERATURES and option in ("LOAD", "BOTH", ""):
        block.temperature = int(value)
    elif key == "GPFORCE":
        block.gpforce = value
    elif key not in _OUTPUTS:
        raise ValueError(
            f"{path.name}: SUBCOM {block.id}: {key} is not supported in a combination (its "
            "SUBSEQ, LABEL, TEMP(LOAD), GPFORCE and output requests are)"
        )
