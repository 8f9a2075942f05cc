#!/usr/bin/python3
"""Run the bad-input corpus (tests/bad_input/cases.txt) against the tsunagi executable.

usage: run_bad_input.py N [NAME ...]      N = MPI ranks (1 or 2); NAMEs: run only these cases

Environment: TSUNAGI_EXE (required), TSUNAGI_MPIEXEC (default: mpirun), BAD_INPUT_JOBS (cases
run at once, default: the number of CPUs, at most 4), BAD_INPUT_KEEP=1 (keep the scratch
directories and print their path), BAD_INPUT_TIMEOUT (seconds per case, default 30),
BAD_INPUT_TABLE (another table, for testing the runner itself).

cases.txt: one case per line, '#' starts a comment line:
    NAME | ARGS | EXPECTED_EXIT_CODE | EXPECTED_MESSAGE_FRAGMENT [| pending [note]]
ARGS is split like a shell command line (shlex); these placeholders are replaced in ARGS and
in the fragment:
    {case}        cases/NAME.yaml
    {good}        cases/good.yaml (a valid tiny 2D scene)
    {out}         a fresh output directory path in the case's scratch directory (not created)
    {tmp}         the working directory of the run (empty, private to the case)
    {emptydir}    an existing, empty directory
    {checkpoint}  a complete checkpoint of {good} (made once, on 1 rank, before the cases)
    {truncdir}    a directory holding only a truncated copy of {checkpoint}
    {truncated}   a truncated copy of {checkpoint}

Checks per case: every rank exits by itself with the expected code (a wrapper records each
rank's code; mpirun is told not to kill the others when one fails); the fragment occurs
exactly once in stdout+stderr (on any number of ranks: an error is reported once, by rank 0)
and "tsunagi: error" at most once; no crash signature; within the timeout (a hang is a
failure). For exit codes 2 and 3 (usage,
scene errors) nothing may be written: {out} must not exist and the working directory must
stay empty (no output directory, no partial file, no core dump).

A 'pending' case documents a validation the code does not have yet: it is reported as
PENDING (skipped) while it fails, and FAILS once it passes, so that the mark gets removed
when the check lands.
"""
import concurrent.futures
import os
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
CASES_DIR = os.path.join(HERE, "cases")
TABLE = os.environ.get("BAD_INPUT_TABLE") or os.path.join(HERE, "cases.txt")  # override: runner self-test
TIMEOUT_S = float(os.environ.get("BAD_INPUT_TIMEOUT", "30"))
CRASH_SIGNATURES = [
    "Segmentation", "MPI_ABORT", "internal error", "core dumped", "terminate called",
    "Process received signal", "Aborted (", "AddressSanitizer", "stack smashing",
    "Assertion", "free(): ", "double free",
]
# Exit codes after which nothing may have been written.
NOTHING_WRITTEN = {2, 3}


class Case:
    def __init__(self, lineno, name, args, code, fragment, pending, note):
        self.lineno, self.name, self.args, self.code = lineno, name, args, code
        self.fragment, self.pending, self.note = fragment, pending, note


def parse_table(path):
    cases, errors, seen = [], [], set()
    with open(path, encoding="utf-8") as f:
        for lineno, raw in enumerate(f, 1):
            line = raw.strip()
            if not line or line.startswith("#"):
                continue
            fields = [x.strip() for x in line.split("|")]
            if len(fields) not in (4, 5):
                errors.append(f"cases.txt:{lineno}: expected 4 or 5 '|'-separated fields, got {len(fields)}")
                continue
            name, args, code, fragment = fields[:4]
            pending, note = False, ""
            if len(fields) == 5:
                words = fields[4].split(None, 1)
                if not words or words[0] != "pending":
                    errors.append(f"cases.txt:{lineno}: the 5th field must be 'pending [note]', got '{fields[4]}'")
                    continue
                pending, note = True, words[1] if len(words) > 1 else ""
            if not name or not name.replace("_", "").replace("-", "").isalnum():
                errors.append(f"cases.txt:{lineno}: bad case name '{name}'")
                continue
            if name in seen:
                errors.append(f"cases.txt:{lineno}: duplicate case name '{name}'")
                continue
            seen.add(name)
            try:
                code = int(code)
            except ValueError:
                errors.append(f"cases.txt:{lineno}: exit code '{code}' is not an integer")
                continue
            if not fragment:
                errors.append(f"cases.txt:{lineno}: empty message fragment")
                continue
            cases.append(Case(lineno, name, args, code, fragment, pending, note))
    return cases, errors


# Each rank runs under this wrapper, which records the rank's own exit code: together with
# orte_abort_on_non_zero_status=0 (mpirun then waits for every rank instead of killing the
# others when one exits non-zero) this checks that every rank exits by itself, with the same
# code. A rank that hangs makes the run time out.
RANK_WRAPPER = '"$@"; rc=$?; echo $rc > "$BAD_INPUT_RC_DIR/rc.${OMPI_COMM_WORLD_RANK:-0}"; exit $rc'


def mpi_command(ranks, exe, args, wrap=False):
    mpiexec = os.environ.get("TSUNAGI_MPIEXEC", "mpirun")
    cmd = [mpiexec, "-n", str(ranks), "--oversubscribe"]
    if wrap:
        cmd += ["/bin/sh", "-c", RANK_WRAPPER, "sh"]
    return cmd + [exe] + args


def session_pids(sid):
    """Processes of session `sid` (the mpirun we started and the ranks it launched: Open MPI
    puts each rank in a process group of its own, but they stay in mpirun's session)."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            if int(fields[3]) == sid:  # fields after "(comm)": state ppid pgrp session ...
                pids.append(int(entry))
        except (OSError, IndexError, ValueError):
            pass
    return pids


def stop_session(proc):
    """End a timed-out run: SIGTERM to mpirun (it forwards it to the ranks), then SIGKILL to
    whatever of its session is left."""
    try:
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=5)
    except (subprocess.TimeoutExpired, ProcessLookupError):
        pass
    for pid in session_pids(proc.pid):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def run_command(cmd, cwd, timeout=TIMEOUT_S, rc_dir=None):
    """(returncode or None on timeout, combined output, seconds)."""
    start = time.monotonic()
    env = dict(os.environ)
    if rc_dir:
        env["BAD_INPUT_RC_DIR"] = rc_dir
        env["OMPI_MCA_orte_abort_on_non_zero_status"] = "0"
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, start_new_session=True, env=env)
    try:
        out, _ = proc.communicate(timeout=timeout)
        rc = proc.returncode
    except subprocess.TimeoutExpired:
        stop_session(proc)
        out, _ = proc.communicate()
        rc = None
    return rc, out.decode("utf-8", errors="replace"), time.monotonic() - start


class Fixtures:
    """Files shared by the cases, made once (lazily) in the session's scratch directory."""

    def __init__(self, root, exe):
        self.root, self.exe = root, exe
        self._checkpoint = None
        self.error = None

    def checkpoint(self):
        if self._checkpoint is None and self.error is None:
            d = os.path.join(self.root, "fixture_checkpoint")
            good = os.path.join(CASES_DIR, "good.yaml")
            cmd = mpi_command(1, self.exe, [good, "--output", d, "--set", "checkpoint.every_steps=1",
                                            "--set", "checkpoint.keep=1", "--set", "output.particles=false"])
            rc, out, _ = run_command(cmd, self.root)
            found = sorted(f for f in os.listdir(d) if f.startswith("checkpoint_") and f.endswith(".h5")) \
                if os.path.isdir(d) else []
            if rc != 0 or not found:
                self.error = f"could not make the checkpoint fixture (exit {rc}): {out.strip()[-400:]}"
            else:
                self._checkpoint = os.path.join(d, found[-1])
        return self._checkpoint

    def truncated(self):
        ck = self.checkpoint()
        if ck is None:
            return None
        path = os.path.join(self.root, "truncated.h5")
        if not os.path.exists(path):
            with open(ck, "rb") as f:
                data = f.read()
            with open(path, "wb") as f:
                f.write(data[: len(data) // 2])
        return path

    def truncdir(self, scratch):
        t = self.truncated()
        if t is None:
            return None
        d = os.path.join(scratch, "truncdir")
        os.makedirs(d)
        shutil.copy(t, os.path.join(d, os.path.basename(self._checkpoint)))
        return d


def listing(path):
    out = []
    for dirpath, dirnames, filenames in os.walk(path):
        for n in dirnames + filenames:
            out.append(os.path.relpath(os.path.join(dirpath, n), path))
    return sorted(out)


def run_case(case, ranks, exe, fixtures, session_dir):
    """(status, reason) with status PASS or FAIL (before the pending mark is applied)."""
    scratch = os.path.join(session_dir, case.name)
    work = os.path.join(scratch, "cwd")
    os.makedirs(work)
    subs = {
        "{case}": os.path.join(CASES_DIR, case.name + ".yaml"),
        "{good}": os.path.join(CASES_DIR, "good.yaml"),
        "{out}": os.path.join(scratch, "out"),
        "{tmp}": work,
    }
    text = case.args + " " + case.fragment
    if "{case}" in case.args and not os.path.isfile(subs["{case}"]):
        return "FAIL", f"case file {subs['{case}']} is missing"
    if "{emptydir}" in text:
        subs["{emptydir}"] = os.path.join(scratch, "emptydir")
        os.makedirs(subs["{emptydir}"])
    for key, make in (("{checkpoint}", fixtures.checkpoint), ("{truncated}", fixtures.truncated),
                      ("{truncdir}", lambda: fixtures.truncdir(scratch))):
        if key in text:
            value = make()
            if value is None:
                return "FAIL", fixtures.error
            subs[key] = value

    def substitute(s):
        for k, v in subs.items():
            s = s.replace(k, v)
        return s

    try:
        args = [substitute(a) for a in shlex.split(case.args)]
    except ValueError as e:
        return "FAIL", f"cannot split ARGS: {e}"
    fragment = substitute(case.fragment)
    rc_dir = os.path.join(scratch, "rc")
    os.makedirs(rc_dir)
    mpirun_rc, out, secs = run_command(mpi_command(ranks, exe, args, wrap=True), work, rc_dir=rc_dir)

    problems = []
    codes = {}
    for r in range(ranks):
        try:
            with open(os.path.join(rc_dir, f"rc.{r}")) as f:
                codes[r] = int(f.read().strip())
        except (OSError, ValueError):
            pass
    rc = mpirun_rc
    if mpirun_rc is None:
        problems.append(f"timed out after {TIMEOUT_S} s (a hang)")
    else:
        missing = [r for r in range(ranks) if r not in codes]
        if missing:
            problems.append(f"rank(s) {missing} did not exit by themselves (killed/aborted; mpirun exit {mpirun_rc})")
        elif len(set(codes.values())) > 1:
            problems.append(f"the ranks exited with different codes {codes}")
        else:
            rc = codes[0]
        if rc != case.code:
            problems.append(f"exit code {rc}, expected {case.code}")
        if rc < 0 or rc >= 128 or any(c >= 128 for c in codes.values()):
            problems.append(f"killed by a signal (exit {rc})")
    n = out.count(fragment)
    if n != 1:
        problems.append(f"message fragment {fragment!r} found {n} times, expected once")
    if case.code != 0:
        errors = out.count("tsunagi: error")
        if errors > 1:
            problems.append(f"'tsunagi: error' printed {errors} times (duplicated across ranks?)")
    for sig in CRASH_SIGNATURES:
        if sig in out:
            problems.append(f"crash signature {sig!r} in the output")
    if case.code in NOTHING_WRITTEN:
        if os.path.exists(subs["{out}"]):
            left = listing(subs["{out}"])
            problems.append("the output directory was left behind" + (f" holding {left}" if left else ""))
        left = listing(work)
        if left:
            problems.append(f"files left in the working directory: {left}")
    if problems:
        tail = "\n".join("      | " + l for l in out.strip().splitlines()[-12:])
        return "FAIL", "; ".join(problems) + (f"\n    output (last lines):\n{tail}" if tail else "")
    return "PASS", f"{secs:.1f} s"


def main(argv):
    if len(argv) < 2 or argv[1] not in ("1", "2", "3", "4"):
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    ranks = int(argv[1])
    only = set(argv[2:])
    exe = os.environ.get("TSUNAGI_EXE", "")
    if not exe or not os.access(exe, os.X_OK):
        print(f"run_bad_input: TSUNAGI_EXE is not an executable: '{exe}'", file=sys.stderr)
        print("0 passed, 1 failed")
        return 1
    cases, problems = parse_table(TABLE)
    if only:
        unknown = only - {c.name for c in cases}
        problems += [f"no case named '{u}'" for u in sorted(unknown)]
        cases = [c for c in cases if c.name in only]
    else:
        # Every case file belongs to a line of the table (no forgotten cases).
        referenced = {c.name for c in cases} | {"good"}
        for f in sorted(os.listdir(CASES_DIR)):
            base, ext = os.path.splitext(f)
            if ext == ".yaml" and base not in referenced:
                problems.append(f"cases/{f} has no line in cases.txt")
    failed = list(problems)

    session_dir = tempfile.mkdtemp(prefix=f"tsunagi_bad_input_np{ranks}_")
    fixtures = Fixtures(session_dir, exe)
    if any(k in c.args for c in cases for k in ("{checkpoint}", "{truncated}", "{truncdir}")):
        fixtures.checkpoint()  # once, before the workers start
    jobs = int(os.environ.get("BAD_INPUT_JOBS", "0")) or max(1, min(4, os.cpu_count() or 1))
    print(f"bad-input corpus: {len(cases)} cases on {ranks} rank{'s' if ranks > 1 else ''}, "
          f"{jobs} at a time, exe {exe}", flush=True)

    passed = skipped = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(run_case, c, ranks, exe, fixtures, session_dir) for c in cases]
        for case, fut in zip(cases, futures):
            try:
                status, reason = fut.result()
            except Exception as e:  # a bug of the runner: report it against the case
                status, reason = "FAIL", f"runner error: {e!r}"
            label = f"{case.name} (cases.txt:{case.lineno}, exit {case.code})"
            if case.pending:
                if status == "PASS":
                    failed.append(case.name)
                    print(f"FAIL    {label}: marked pending but passes now: remove the 'pending' mark", flush=True)
                else:
                    skipped += 1
                    why = reason.splitlines()[0]
                    print(f"PENDING {label}: expected failure{' (' + case.note + ')' if case.note else ''}, "
                          f"skipped [{why}]", flush=True)
            elif status == "PASS":
                passed += 1
                print(f"PASS    {label} [{reason}]", flush=True)
            else:
                failed.append(case.name)
                print(f"FAIL    {label}: {reason}", flush=True)
    for p in problems:
        print(f"FAIL    {p}", flush=True)

    if os.environ.get("BAD_INPUT_KEEP") == "1":
        print(f"scratch kept in {session_dir}")
    else:
        shutil.rmtree(session_dir, ignore_errors=True)
    summary = f"{passed} passed, {len(failed)} failed"
    if skipped:
        summary += f", {skipped} skipped"
    print(summary)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
