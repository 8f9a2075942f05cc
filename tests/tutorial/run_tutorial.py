#!/usr/bin/env python3
"""Run every command of docs/tutorial.md, in order, so that the tutorial cannot go stale.

usage: run_tutorial.py TUTORIAL.md WORKDIR

Fenced blocks with `file=PATH` in their info string are written to WORKDIR/PATH; every other
```sh block is run by bash (-e -o pipefail) in WORKDIR, which holds links to the build
directory (build/, from $TSUNAGI_EXE) and to the repository's scripts/. Slurm is stood in for
by three small programs on PATH: `sbatch SCRIPT` runs the script; its first `srun` stops the
job with SIGUSR1 after --limit seconds (a time limit's warning), later ones run to the end;
`scontrol requeue` runs the script again. A block that fails fails the test; at the end the
runs the tutorial makes must have completed, and the batch job must have been requeued at least
once (otherwise the stand-in's limit came after the run's end and the restart was not shown).
"""
import argparse
import json
import os
import re
import shutil
import stat
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("tutorial")
ap.add_argument("workdir")
ap.add_argument("--limit", type=float, default=2.0, help="seconds before the stand-in srun sends SIGUSR1 (the 3 s study runs in about 4.5 s on 2 quiet cores)")
args = ap.parse_args()

text = open(args.tutorial).read()
blocks = re.findall(r"^```([^\n]*)\n(.*?)^```", text, flags=re.S | re.M)
exe = os.path.abspath(os.environ.get("TSUNAGI_EXE", "build/tsunagi"))
repo = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

work = os.path.abspath(args.workdir)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.symlink(os.path.dirname(exe), os.path.join(work, "build"))
os.symlink(os.path.join(repo, "scripts"), os.path.join(work, "scripts"))

stubs = os.path.join(work, ".slurm")
os.makedirs(stubs)
state = os.path.join(stubs, "state")
os.makedirs(state)


def stub(name, body):
    path = os.path.join(stubs, name)
    with open(path, "w") as f:
        f.write("#!/bin/bash\n" + body)
    os.chmod(path, 0o755)


# sbatch submits and returns at once; the stand-in runs the job first (its log in .slurm/job.log)
# and then says what sbatch says. Whether the job succeeded is checked from its summary.json.
stub("sbatch", f'export SLURM_JOB_ID=1 TUTORIAL_JOB_SCRIPT="$1"\nbash "$1" >> {stubs}/job.log 2>&1\necho "Submitted batch job 1"\n')
stub("srun", f"""n=$(ls {state} | grep -c srun)
touch {state}/srun.$n
if [ "$n" -eq 0 ]; then exec timeout --preserve-status --signal=USR1 {args.limit} mpirun -n 2 "$@"; fi
exec mpirun -n 2 "$@"
""")
stub("scontrol", f"""[ "$1" = requeue ] || exit 1
touch {state}/requeue.$(ls {state} | grep -c requeue)
bash "$TUTORIAL_JOB_SCRIPT"
""")
env = dict(os.environ, PATH=stubs + os.pathsep + os.environ["PATH"])

ok = True
commands = 0
for info, body in blocks:
    words = info.split()
    target = next((w[5:] for w in words if w.startswith("file=")), None)
    if target:
        path = os.path.join(work, target)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(body)
        if body.startswith("#!"):
            os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
        print(f"== wrote {target}", flush=True)
        continue
    if not words or words[0] != "sh":
        continue
    commands += 1
    print(f"== block {commands}:\n{body}", flush=True)
    rc = subprocess.call(["bash", "-e", "-o", "pipefail", "-c", body], cwd=work, env=env)
    if rc != 0:
        print(f"FAIL block {commands} exited with {rc}")
        ok = False
        break


def check(flag, message):
    global ok
    print(("PASS " if flag else "FAIL ") + message)
    ok &= bool(flag)


check(commands >= 8, f"{commands} command blocks run (>= 8)")
for run in ("harbour", "harbour_job", "harbour_stop"):
    path = os.path.join(work, "runs", run, "summary.json")
    status = json.load(open(path))["status"] if os.path.exists(path) else "missing"
    check(status == "completed", f"runs/{run}: {status}")
requeues = len([f for f in os.listdir(state) if f.startswith("requeue")])
check(requeues >= 1, f"the batch job was stopped by its time limit and requeued {requeues} time(s) (>= 1)")
sys.exit(0 if ok else 1)
