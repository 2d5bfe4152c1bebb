"""The driver's child processes (LAMMPS, the post-processors): each in its own session and
process group, SIGINT and SIGTERM forwarded to them, what they leave running killed when they
end."""
import contextlib
import os
import signal
import subprocess
import sys
import tempfile
import threading


class Interrupted(BaseException):
    """The driver was told to stop while a sample ran: the sample has no outcome.  A
    BaseException, like KeyboardInterrupt, so that no `except Exception` records it as a failure."""


def signal_session(sid, signum):
    """signum to every live process of session sid: a child started in a session of its own
    and all it started (mpirun gives each rank a process group of its own, in its session)."""
    for entry in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{entry}/stat") as fh:
                state, _, _, session = fh.read().rsplit(")", 1)[1].split()[:4]
            if int(session) == sid and state != "Z":
                os.kill(int(entry), signum)
        except (OSError, ValueError):
            pass  # ended meanwhile


class Children:
    """The driver's running children, each the leader of its own session and process group (so
    a terminal's Ctrl-C reaches the driver only, which forwards it).  A session is signalled
    only while its leader is unreaped: its pid, the session id, cannot be reused meanwhile."""

    GRACE_S = 10.0  # after a forwarded signal, what is still running is killed

    def __init__(self):
        self._lock = threading.RLock()
        self._running = set()
        self.stop_signal = None

    def run(self, cmd, cwd=None, pass_fds=()):
        """Run cmd to its end: (exit code, stdout, stderr).  Interrupted when the driver is
        stopping (before the start or during the run).  What the child leaves running in its
        session (e.g. MPI ranks) is killed when it ends."""
        with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
            with self._lock:
                if self.stop_signal:
                    raise Interrupted()
                proc = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=err, pass_fds=pass_fds,
                                        start_new_session=True)
                self._running.add(proc)
            try:
                os.waitid(os.P_PID, proc.pid, os.WEXITED | os.WNOWAIT)  # ended, not yet reaped
            finally:  # also when the driver ends meanwhile (an exception here)
                with self._lock:
                    self._running.discard(proc)
                    signal_session(proc.pid, signal.SIGKILL)
                    proc.wait()
            if self.stop_signal:
                raise Interrupted()
            out.seek(0)
            err.seek(0)
            return proc.returncode, out.read().decode(errors="replace"), err.read().decode(
                errors="replace")

    def stop(self, signum):
        """Start no child any more and forward signum to every running child's session
        (SIGCONT after it, so that a stopped process acts on it); from the second call on,
        and GRACE_S after the first, SIGKILL."""
        with self._lock:
            forward = signum if self.stop_signal is None else signal.SIGKILL
            self.stop_signal = self.stop_signal or signum
            for proc in self._running:
                signal_session(proc.pid, forward)
                signal_session(proc.pid, signal.SIGCONT)
        if forward != signal.SIGKILL:
            timer = threading.Timer(self.GRACE_S, self.stop, (signal.SIGKILL,))
            timer.daemon = True
            timer.start()


CHILDREN = Children()


@contextlib.contextmanager
def signals_forwarded():
    """SIGINT and SIGTERM stop the children (CHILDREN.stop) while in the block."""
    handlers = {s: signal.signal(s, lambda signum, frame: CHILDREN.stop(signum))
                for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, handler in handlers.items():
            signal.signal(s, handler)


def end_as_killed(signum):
    """Exit as killed by signum (what a shell expects of a process it signalled)."""
    sys.stdout.flush()
    signal.signal(signum, signal.SIG_DFL)
    os.kill(os.getpid(), signum)

