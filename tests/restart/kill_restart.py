#!/usr/bin/python3
"""Kill -9 at random moments, restart, compare with the uninterrupted run (issue #6).

    /usr/bin/python3 tests/restart/kill_restart.py BUILD_DIR [--case heave|writes|everything]
        [--trials N] [--kills K] [--seed S] [--threads T] [--work DIR] [--kills-only]

Runs the case once uninterrupted, then N trials: each starts the same run, sends it SIGKILL
at a random moment, checks that what the killed run left is readable (every CSV row but a
last one cut short, particles.h5 and each of its snapshots, particles.xdmf, checkpoint.h5),
restarts it with `isphbs run --restart` — killing the restart too, K - 1 more times — and
lets the last restart finish. It then compares with the uninterrupted run: bodies.csv and
the other tables byte for byte, every snapshot's datasets exactly, particles.xdmf as text,
summary.json but for the wall-clock fields. A kill before the first checkpoint must make
--restart refuse (exit 2, "no checkpoint.h5"); the trial then starts the run again.

With --kills-only each trial is one kill of a fresh run, and only what it left is checked
(many kills quickly; `--case writes` writes a snapshot every 2 steps, so that kills land in
and around HDF5 writes). Prints one line per kill and a verdict; exits 1 if any trial
differs or anything is unreadable. Both runs use the same thread count. docs/validation.md has the measurements.
"""
import argparse
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))

CASES = {
    # ~620 steps to 0.6 s, a checkpoint every third output.
    "heave": [os.path.join(SOURCE, "cases/heave_decay/heave_decay.yaml"), "--set", "fluid.dx=0.02",
              "--set", "time.end=0.6", "--set", "time.output_interval=0.02",
              "--set", "output.checkpoint_interval=0.06"],
    # The same with a snapshot and a row every 2 steps and a checkpoint every 10: most kills
    # land in or near a write, which is what readability after a kill is about.
    "writes": [os.path.join(SOURCE, "cases/heave_decay/heave_decay.yaml"), "--set", "fluid.dx=0.02",
               "--set", "time.end=0.3", "--set", "time.output_interval=0.002",
               "--set", "output.checkpoint_interval=0.01", "--set", "output.fields=[velocity,pressure,free_surface,normal]"],
    # Hinged pontoons, lumped chain, spring, prescribed body, paddle, absorber, gauge, probes.
    "everything": [os.path.join(SOURCE, "tests/restart/everything_with_state.yaml"), "--set", "time.end=0.6"],
}
TABLES = ["bodies.csv", "moorings.csv", "gauges.csv", "probes.csv"]
WALL_CLOCK = ["wall_time_s", "us_per_particle_step", "phase_seconds", "ppe_share", "memory"]  # and the process's memory


def start(isphbs, args, threads, log):
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    return subprocess.Popen([isphbs, "run", *args, "--quiet", "--threads", str(threads)],
                            stdout=subprocess.DEVNULL, stderr=log, env=env)


def run_to_end(isphbs, args, threads, log):
    started = time.monotonic()
    with open(log, "a") as err:
        code = start(isphbs, args, threads, err).wait()
    return code, time.monotonic() - started


def readable(run_dir):
    """What a killed run left, or the problems found."""
    problems, found = [], {}
    for table in TABLES:
        path = os.path.join(run_dir, table)
        if not os.path.exists(path):
            continue
        with open(path, "rb") as f:
            text = f.read().decode()
        lines = text.split("\n")
        complete = lines[:-1]  # the last piece has no newline: empty, or a row cut short
        if not complete:
            problems.append(table + ": no header")
            continue
        width = complete[0].count(",")
        bad = [line for line in complete[1:] if line.count(",") != width]
        if bad:
            problems.append("%s: %d ragged rows" % (table, len(bad)))
        if table == "bodies.csv" and len(complete) > 1:
            found["last_row_t"] = float(complete[-1].split(",")[0])
    h5 = os.path.join(run_dir, "particles.h5")
    if os.path.exists(h5):
        try:
            with h5py.File(h5, "r", locking=False) as f:
                for name, group in f["snapshots"].items():
                    group.attrs["time"]
                    group["position"][()]
                found["snapshots"] = len(f["snapshots"])
        except Exception as e:  # noqa: BLE001 - any failure to read is what we look for
            problems.append("particles.h5 unreadable: %s" % e)
    xdmf = os.path.join(run_dir, "particles.xdmf")
    if os.path.exists(xdmf):
        try:
            ElementTree.parse(xdmf)
        except ElementTree.ParseError as e:
            problems.append("particles.xdmf: %s" % e)
    checkpoint = os.path.join(run_dir, "checkpoint.h5")
    if os.path.exists(checkpoint):
        try:
            with h5py.File(checkpoint, "r", locking=False) as f:
                found["checkpoint_t"] = float(f.attrs["time"])
        except Exception as e:  # noqa: BLE001
            problems.append("checkpoint.h5 unreadable: %s" % e)
    return problems, found


def differences(reference, run_dir):
    """How a finished restarted run differs from the uninterrupted one (empty: not at all)."""
    out = []
    for table in TABLES:
        a, b = os.path.join(reference, table), os.path.join(run_dir, table)
        if os.path.exists(a) or os.path.exists(b):
            if not (os.path.exists(a) and os.path.exists(b)):
                out.append(table + " missing")
            elif open(a, "rb").read() != open(b, "rb").read():
                out.append(table + " differs" + numeric_difference(a, b))
    if open(os.path.join(reference, "particles.xdmf")).read() != open(os.path.join(run_dir, "particles.xdmf")).read():
        out.append("particles.xdmf differs")
    with h5py.File(os.path.join(reference, "particles.h5"), "r", locking=False) as fa, \
            h5py.File(os.path.join(run_dir, "particles.h5"), "r", locking=False) as fb:
        if sorted(fa["snapshots"]) != sorted(fb["snapshots"]):
            out.append("snapshot groups differ")
        else:
            for name in fa["snapshots"]:
                ga, gb = fa["snapshots"][name], fb["snapshots"][name]
                if ga.attrs["time"] != gb.attrs["time"] or sorted(ga) != sorted(gb) or any(
                        not np.array_equal(ga[k][()], gb[k][()]) for k in ga):
                    out.append("snapshot %s differs" % name)
                    break
    sa, sb = [json.load(open(os.path.join(d, "summary.json"))) for d in (reference, run_dir)]
    for key in WALL_CLOCK:
        sa.pop(key, None), sb.pop(key, None)
    if sa != sb:
        out.append("summary.json differs in " + ", ".join(k for k in sa if sa.get(k) != sb.get(k)))
    return out


def numeric_difference(a, b):
    """The largest difference of the numeric cells of two tables of the same shape."""
    rows_a = [line.split(",") for line in open(a).read().splitlines()[1:]]
    rows_b = [line.split(",") for line in open(b).read().splitlines()[1:]]
    if len(rows_a) != len(rows_b):
        return " (%d vs %d rows)" % (len(rows_a), len(rows_b))
    largest = 0.0
    for ra, rb in zip(rows_a, rows_b):
        for x, y in zip(ra, rb):
            try:
                largest = max(largest, abs(float(x) - float(y)))
            except ValueError:
                pass
    return " (max |difference| %.3g)" % largest


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("build", help="build directory (holds coupling/isphbs)")
    p.add_argument("--case", choices=sorted(CASES), default="heave")
    p.add_argument("--trials", type=int, default=5)
    p.add_argument("--kills", type=int, default=2, help="kills per trial (the run, then restarts)")
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--work", default="/tmp/isphbs_kill_restart")
    p.add_argument("--kills-only", action="store_true",
                   help="only kill fresh runs and check what they left is readable (no restart, no comparison)")
    a = p.parse_args()
    isphbs = os.path.join(os.path.abspath(a.build), "coupling", "isphbs")
    seed = a.seed if a.seed is not None else random.SystemRandom().randrange(1 << 30)
    rng = random.Random(seed)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    log = os.path.join(a.work, "stderr.log")
    case = CASES[a.case]

    reference = os.path.join(a.work, "uninterrupted")
    code, wall = run_to_end(isphbs, [*case, "--out", reference], a.threads, log)
    if code != 0:
        sys.exit("the uninterrupted run failed (exit %d); see %s" % (code, log))
    print("case %s, seed %d, %d threads: uninterrupted run %.1f s wall" % (a.case, seed, a.threads, wall))

    failures = 0
    if a.kills_only:
        for trial in range(a.trials):
            run_dir = os.path.join(a.work, "trial_%d" % trial)
            delay = rng.uniform(0.02, 0.95) * wall
            with open(log, "a") as err:
                process = start(isphbs, [*case, "--out", run_dir], a.threads, err)
                time.sleep(delay)
                process.send_signal(signal.SIGKILL)
                process.wait()
            problems, found = readable(run_dir)
            failures += bool(problems)
            print("  kill %d at %.2f s wall: %d snapshots, last bodies.csv row t = %s%s" % (
                trial, delay, found.get("snapshots", 0), found.get("last_row_t", "-"),
                "; UNREADABLE: " + "; ".join(problems) if problems else "; readable"))
            shutil.rmtree(run_dir)
        print("readable after all %d kills" % a.trials if failures == 0 else "%d of %d kills left unreadable files" %
              (failures, a.trials))
        sys.exit(1 if failures else 0)
    for trial in range(a.trials):
        run_dir = os.path.join(a.work, "trial_%d" % trial)
        args = [*case, "--out", run_dir]
        verdicts = []
        for kill in range(a.kills):
            # Within the first 70 % of the run's wall time (50 % for a restart, which has less
            # to do): the machine's load changes, and a run that finishes first is no kill.
            delay = rng.uniform(0.02, 0.7 if kill == 0 else 0.5) * wall
            with open(log, "a") as err:
                process = start(isphbs, args, a.threads, err)
                time.sleep(delay)
                finished = process.poll() is not None
                if not finished:
                    process.send_signal(signal.SIGKILL)
                process.wait()
            problems, found = readable(run_dir)
            failures += bool(problems)
            print("  trial %d kill %d at %.2f s wall: %s; last bodies.csv row t = %s, checkpoint t = %s%s" % (
                trial, kill, delay, "run had finished" if finished else "killed",
                found.get("last_row_t", "-"), found.get("checkpoint_t", "none"),
                "; UNREADABLE: " + "; ".join(problems) if problems else "; outputs readable"))
            if finished:
                break
            if "checkpoint_t" not in found:
                # Killed before the first checkpoint: a restart must refuse, and the run starts over.
                # (So early that the run had not made its directory yet: refused as well.)
                refused = subprocess.run([isphbs, "run", "--restart", run_dir], capture_output=True, text=True)
                expected = "no checkpoint.h5" if os.path.isdir(run_dir) else "no such run directory"
                ok = refused.returncode == 2 and expected in refused.stderr
                failures += not ok
                verdicts.append("no checkpoint: --restart %s" % ("refused as it should" if ok else
                                                                  "did NOT refuse properly: " + refused.stderr))
                args = [*case, "--out", run_dir]
            else:
                args = ["--restart", run_dir]
        code, _ = run_to_end(isphbs, args, a.threads, log)
        diff = differences(reference, run_dir) if code == 0 else ["last run exit code %d" % code]
        failures += bool(diff)
        print("trial %d: %s%s" % (trial, "IDENTICAL to the uninterrupted run" if not diff else "DIFFERS: " + "; ".join(diff),
                                  "".join(" (" + v + ")" for v in verdicts)))
    print("all %d trials identical, outputs readable after every kill" % a.trials
          if failures == 0 else "%d problems in %d trials" % (failures, a.trials))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
