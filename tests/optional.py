"""Checks that need something outside the repository: skipped with the reason and the fix on
a user's machine, failing in CI, whose set-up provides them.

- The NASTRAN reference decks stay in the project's shared folder, ``../shared/models`` beside
  the clone (too large for the repository); CI has them there and sets
  ``MDAO_TRIM_REQUIRE_SHARED=1``.
- MPI and IPOPT are optional extras with system libraries (README, Sizing); CI runs their
  set-up step and sets ``MDAO_TRIM_REQUIRE_MPI=1``.
"""

import importlib.util
import os
from pathlib import Path

import pytest

#: ../shared/models beside the repository
SHARED_MODELS = Path(__file__).resolve().parents[1].parent / "shared" / "models"
SHARED_REASON = (
    f"the NASTRAN reference decks are not in the repository; they are read from "
    f"{SHARED_MODELS} (the project's shared folder beside the clone), which is absent here: "
    "put the shared folder (its models/) beside the clone to run these checks"
)
IPOPT_REASON = (
    "IPOPT is optional and cyipopt is not installed here: bash .ci/setup_mpi_ipopt.sh && "
    "pip install -e '.[ipopt]' (README, Sizing)"
)


def unavailable(reason, required_by):
    """Skip the running test with ``reason``, or fail it when ``required_by`` is set."""
    if os.environ.get(required_by):
        pytest.fail(f"{reason}; {required_by} is set, so it must be there")
    pytest.skip(reason)


def shared_model(relative):
    """The path of ``relative`` under `SHARED_MODELS` (see the module docstring when absent)."""
    path = SHARED_MODELS / relative
    if not path.exists():
        unavailable(f"{relative}: {SHARED_REASON}", "MDAO_TRIM_REQUIRE_SHARED")
    return path


def _mark(missing, reason, required_by):
    # required: the test runs (and fails on what is missing) instead of being skipped
    return pytest.mark.skipif(missing and not os.environ.get(required_by), reason=reason)


#: mark of a test that reads ../shared/models
needs_shared = _mark(not SHARED_MODELS.is_dir(), SHARED_REASON, "MDAO_TRIM_REQUIRE_SHARED")
#: mark of a test that runs IPOPT
needs_ipopt = _mark(
    importlib.util.find_spec("cyipopt") is None, IPOPT_REASON, "MDAO_TRIM_REQUIRE_MPI"
)
