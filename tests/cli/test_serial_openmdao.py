"""``serial_openmdao``: the command runs OpenMDAO without MPI outside mpirun, and leaves a
user's setting and a launcher's run alone."""

import importlib.util
import json
import os
import subprocess
import sys

import openmdao.utils.mpi as om_mpi
import pytest

from mdao_trim.cli import serial_openmdao
from tests.optional import unavailable
from tests.snapshots import GOLAND_DECK

LAUNCHERS = ("OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS", "MP_PROCS")


@pytest.fixture
def no_mpi_env(monkeypatch):
    """No OPENMDAO_USE_MPI, no launcher variable, OpenMDAO's detection not cached."""
    for name in ("OPENMDAO_USE_MPI", *LAUNCHERS, "FJMPI_PROCS", "NECMPI_PROCS"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setattr(om_mpi, "_under_mpi_cache", None)
    return monkeypatch


def test_serial_outside_a_launcher(no_mpi_env):
    serial_openmdao()
    assert os.environ["OPENMDAO_USE_MPI"] == "0"


def test_a_launcher_of_two_processes_keeps_mpi(no_mpi_env):
    no_mpi_env.setenv("OMPI_COMM_WORLD_SIZE", "2")
    serial_openmdao()
    assert "OPENMDAO_USE_MPI" not in os.environ


def test_the_users_setting_stays(no_mpi_env):
    no_mpi_env.setenv("OPENMDAO_USE_MPI", "1")
    serial_openmdao()
    assert os.environ["OPENMDAO_USE_MPI"] == "1"


def test_a_command_imports_no_mpi4py_in_openmdao():
    # OpenMDAO with the variable unset imports mpi4py in om.Problem where it is installed: the
    # check needs it there (CI installs it and requires it)
    if importlib.util.find_spec("mpi4py") is None:
        unavailable(
            "mpi4py is the optional 'mpi' extra and is not installed here: bash "
            ".ci/setup_mpi_ipopt.sh && pip install -e '.[mpi]' (README, Sizing)",
            "MDAO_TRIM_REQUIRE_MPI",
        )
    script = (
        "import json, os, sys\n"
        "from mdao_trim.cli import main\n"
        "main(['sol144', sys.argv[1], '--json', os.devnull])\n"
        "import openmdao.api as om\n"
        "om.Problem(reports=False)\n"
        "print(json.dumps([os.environ.get('OPENMDAO_USE_MPI'), 'mpi4py' in sys.modules]))\n"
    )
    env = {k: v for k, v in os.environ.items() if k not in ("OPENMDAO_USE_MPI", *LAUNCHERS)}
    done = subprocess.run(
        [sys.executable, "-c", script, str(GOLAND_DECK)],
        capture_output=True, text=True, env=env, check=True,
    )  # fmt: skip
    assert json.loads(done.stdout.splitlines()[-1]) == ["0", False]
