"""build/env.sh puts the interpreter the package is for first on PATH: after sourcing it,
`python3` is COHESIVE_DISK_PYTHON (/usr/bin/python3, with numpy), whatever python3 came first
before (pyenv's shims have no numpy)."""
import os
import subprocess

import pytest

from lammps_runner import BUILD

ENV_SH = os.path.join(BUILD, "env.sh")


@pytest.mark.skipif(not os.path.exists(ENV_SH), reason="build/env.sh not generated")
def test_python3_after_env_sh_is_the_package_interpreter():
    clean = {k: v for k, v in os.environ.items() if not k.startswith(("COHESIVE_DISK", "LMP"))}
    # a PATH that does not have build/bin yet (the tests' own may have it)
    clean["PATH"] = ":".join(p for p in clean["PATH"].split(":") if p != os.path.join(BUILD, "bin"))
    out = subprocess.run(["bash", "-c", f'source "{ENV_SH}" && command -v python3 && '
                          'python3 -c "import numpy, cohesive_disk; print(numpy.__name__)" && '
                          'echo "$COHESIVE_DISK_PYTHON"'],
                         env=clean, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    first, module, interpreter = out.stdout.split()
    assert first == os.path.join(BUILD, "bin", "python3")
    assert os.path.realpath(first) == os.path.realpath(interpreter)
    assert module == "numpy"
