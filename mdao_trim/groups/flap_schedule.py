"""A trimmed elastic flight condition with every flap-scheduling output, as one Group.

The full graph of the paper's performance model: SOL 144 trim (``AeroelasticPoint``), the twist
law, Trefftz-plane induced drag, profile drag, total drag and the wing-root bending moment.
Its totals with respect to ``flap_rotations`` and ``gamma0`` are the paper's linear matrices;
the LP/QP fast path of ``mdao_trim.optimize`` uses the same kernels.
"""

from mdao_trim.components.induced_drag import InducedDrag
from mdao_trim.components.performance import ProfileDrag, RootBendingMoment, TotalDrag
from mdao_trim.groups.aeroelastic_point import AeroelasticPoint
from mdao_trim.physics import vlm


class FlapSchedulePoint(AeroelasticPoint):
    """Flap schedule -> trim, HM, c_n, CL, CDi, CDp, CD, WRBM of one ``Sol144Case``.

    An ``AeroelasticPoint`` (its components in this group, one level) whose twist is the
    Eq 51 law of amplitude ``gamma0``, plus the drag and root-bending-moment components.
    Promoted inputs: ``flap_rotations`` [rad] (the fixed controls of the trim case),
    ``gamma0`` [rad] (tip twist of Eq 51), ``dynamic_pressure``, the sizing ``EA``, ``EI1``,
    ``EI2``, ``GJ``. Promoted outputs: those of ``AeroelasticPoint`` plus ``CDi``, ``CDp``,
    ``CD`` and ``WRBM``.

    Options
    -------
    case : Sol144Case
    wing_strips : array of int
        Strips that carry twist, profile drag and the root bending moment.
    cd0, cd2 : float or array
        Section profile-drag coefficients of the wing strips (Eq 37, 39).
    trefftz_geometry : dict or None
        Trefftz-plane positions of the strips (``InducedDrag`` option), e.g. the tail raised.
    """

    def initialize(self):
        super().initialize()
        for name in ("twist", "twist_modes", "twist_name"):  # the twist is the Eq 51 law
            self.options.undeclare(name)
        self.options.declare("wing_strips")
        self.options.declare("cd0", default=0.0)
        self.options.declare("cd2", default=0.0)
        self.options.declare("trefftz_geometry", default=None, allow_none=True, types=dict)

    def _twist(self):
        # the Eq 51 law is one twist mode of amplitude gamma0: one right-hand side, not n_strips
        law = vlm.twist_law(self.options["case"].lattice.model, self.options["wing_strips"])
        return {"twist": True, "twist_modes": law[:, None]}, "gamma0"

    def setup(self):
        case = self.options["case"]
        model, strips = case.lattice.model, self.options["wing_strips"]
        super().setup()
        drag = InducedDrag(model=model, trefftz_geometry=self.options["trefftz_geometry"])
        self.add_subsystem("induced_drag", drag, promotes=["*"])
        profile = ProfileDrag(
            model=model, strips=strips, cd0=self.options["cd0"], cd2=self.options["cd2"]
        )
        self.add_subsystem("profile_drag", profile, promotes=["*"])
        self.add_subsystem("total_drag", TotalDrag(), promotes=["*"])
        wrbm = RootBendingMoment(lattice=case.lattice, strips=strips)
        self.add_subsystem("wrbm", wrbm, promotes=["*"])
