"""Failures of the machine, not of a simulation: a program that is missing, a run killed by a
signal, a full disk, an input/output error.  They are raised, never returned as a sample's
outcome: a sample that met one has no result and is to be run again once the machine is
mended.  Each message is one line naming the program or the file."""
import errno

# what a full file system prints in LAMMPS's and the C library's messages
NO_SPACE = "No space left on device"


class EnvironmentFailure(Exception):
    """The machine, not the simulation, failed (base class of the others)."""


class ProgramMissing(EnvironmentFailure):
    """A program (lmp, mpirun, a cd-* post-processor) is not found or not executable."""


class KilledBySignal(EnvironmentFailure):
    """A run ended by a signal (killed, interrupted, out of memory)."""

    def __init__(self, message, signum):
        super().__init__(message)
        self.signum = signum


class DiskFull(EnvironmentFailure):
    """A file could not be written: the file system is full (ENOSPC)."""


class IOFailure(EnvironmentFailure):
    """Another input/output error of the file system."""


def from_os_error(e, what):
    """The EnvironmentFailure of an OSError `e` met while doing `what` (a short phrase naming
    the file or program): DiskFull for ENOSPC (and EDQUOT), ProgramMissing for a program not
    found or not executable, IOFailure otherwise."""
    if e.errno in (errno.ENOSPC, errno.EDQUOT):
        return DiskFull(f"{what}: {NO_SPACE}")
    if isinstance(e, (FileNotFoundError, PermissionError)) and what.startswith("running "):
        return ProgramMissing(f"{what}: {e.strerror or e}")
    return IOFailure(f"{what}: {e.strerror or e}")
