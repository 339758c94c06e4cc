"""Runs LAMMPS inputs through the lammps module, one fresh instance each, for the input sweep.

Reads one JSON object per line on stdin, {"script": text}, and answers one JSON line per input:
{"status": "ok" | "error", "message": the LAMMPS error, "command": the line that raised it,
"thermo": the last thermo output, "non_finite": its NaN or infinite entries}.  Started as a separate process so that a crash or a hang in
one input is seen by the caller (test_input_sweep.py) instead of taking pytest with it; the
process start and MPI start-up, most of the cost of an lmp run of a few steps, are paid once.
"""

import json
import math
import sys

import lammps


def run(script):
    lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        for line in script.splitlines():
            if not line.strip():
                continue
            try:
                lmp.command(line)
            except Exception as err:    # the lammps module raises Exception with the message
                return {"status": "error", "message": str(err), "command": line}
        thermo = lmp.last_thermo()
        bad = {k: str(v) for k, v in thermo.items()
               if isinstance(v, float) and not math.isfinite(v)}
        return {"status": "ok", "thermo": dict(thermo), "non_finite": bad}
    finally:
        lmp.close()


def main():
    for line in sys.stdin:
        answer = run(json.loads(line)["script"])
        sys.stdout.write(json.dumps(answer) + "\n")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
