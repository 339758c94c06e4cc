"""How the package's tests and study scripts start lmp on several MPI ranks."""

import os


def mpirun(nprocs):
    """Command prefix that starts nprocs MPI ranks on this machine, as root or not.

    Open MPI refuses root unless told, and a laptop or a CI runner may have fewer cores than
    the ranks asked for (--oversubscribe)."""
    cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"]
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    return cmd
