#!/usr/bin/python3
"""Mutation test of the case reader: N mutants of the shipped cases through `isphbs check`.

Each mutant is one shipped case (cases/*/*.yaml) broken in one way: a key deleted,
misspelt or unknown, a value of the wrong type, a number made negative, zero, NaN,
infinite, huge or tiny, a point or list of the wrong length, a body moved outside the
tank, onto a wall or onto another body, a duplicated key or entry, a line indented wrong,
the file truncated, bytes flipped. Each runs through `isphbs check MUTANT` under a
timeout and is classified:

  accepted   exit 0
  refused    exit 2 and one message on stderr naming the mutant file and where: its
             LINE:COL, or the key path (values from --set have no line), or, for a file
             with nothing in it, the file alone
  unlocated  refused, but the message names no line and no key path  (a defect)
  crash      a signal, another exit code, a sanitizer report, an uncaught exception
  hang       the timeout

A sample of the accepted mutants is then run for a few steps (`isphbs run --set
time.end=...`): `ran` (exit 0, status ok) and `blew_up` (exit 1, summary.json status
saying why) are acceptable; `failed` (any other exit, or no summary), `crash` and `hang`
are not. Exit status 0 when no mutant crashed, hung or was refused
unlocated. Debian's /usr/bin/python3 only (PyYAML is used when present, for the
structural mutations; text mutations otherwise).

  tests/fuzz/mutate_cases.py --isphbs build/coupling/isphbs --count 1000 --jobs 2
"""
import argparse
import collections
import concurrent.futures
import copy
import glob
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

try:
    import yaml  # python3-yaml; the structural mutations need it
except ImportError:  # pragma: no cover - Debian ships it, but the test must not depend on it
    yaml = None

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))

SANITIZER = re.compile(r"AddressSanitizer|UndefinedBehaviorSanitizer|LeakSanitizer|runtime error:|"
                       r"terminate called|Segmentation fault|Aborted")
KEY_PATH = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z0-9_*]+)*$")


# ---------------------------------------------------------------- the seeds

def load_seeds():
    seeds = []
    for path in sorted(glob.glob(os.path.join(SOURCE, "cases", "*", "*.yaml"))):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        directory = os.path.dirname(path)

        # Relative files become absolute, so that the mutant can live in a temporary directory.
        def absolute(m):
            value = m.group(2)
            if value.startswith("/"):
                return m.group(0)
            return m.group(1) + os.path.join(directory, value)
        text = re.sub(r"^(\s*(?:-\s*)?(?:file|table):\s*)([^\s,}#]+)", absolute, text, flags=re.M)
        seeds.append((os.path.relpath(path, SOURCE), text))
    return seeds


# ---------------------------------------------------------------- structural mutations

WEIRD_NUMBERS = [0, -1, -0.0, 1e-300, -1e-300, 1e300, -1e300, float("nan"), float("inf"),
                 float("-inf"), 1e9, -1e9, 2 ** 31, 2 ** 63, 1e-9, 0.5, 3]
WEIRD_VALUES = ["abc", "", [1, 2], [1, 2, 3], [], {"a": 1}, {}, True, None, "1.0", [[0, 0]],
                "yes", "0x10", "1e999"]


def paths(node, prefix=()):
    """Every (path, value) of the tree, depth first; paths are tuples of keys and indices."""
    yield prefix, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from paths(v, prefix + (i,))


def get(node, path):
    for p in path:
        node = node[p]
    return node


def put(root, path, value):
    get(root, path[:-1])[path[-1]] = value


def misspell(rng, key):
    key = str(key)
    ops = [lambda s: s[:-1] if len(s) > 1 else s + "x",
           lambda s: s + rng.choice("sx_1"),
           lambda s: s.upper(),
           lambda s: s.replace("_", "-") if "_" in s else s[0] + s,
           lambda s: (s[1] + s[0] + s[2:]) if len(s) > 2 else s + s,
           lambda s: s[: len(s) // 2] + rng.choice("aeiou") + s[len(s) // 2 + 1:]]
    out = rng.choice(ops)(key)
    return out if out != key else key + "_"


def numeric_leaves(tree):
    return [p for p, v in paths(tree) if p and isinstance(v, (int, float)) and not isinstance(v, bool)]


def m_delete_key(rng, tree):
    keyed = [p for p, _ in paths(tree) if p and isinstance(p[-1], str)]
    p = rng.choice(keyed)
    del get(tree, p[:-1])[p[-1]]
    return "delete " + ".".join(map(str, p))


def m_misspell_key(rng, tree):
    keyed = [p for p, _ in paths(tree) if p and isinstance(p[-1], str)]
    p = rng.choice(keyed)
    parent = get(tree, p[:-1])
    new = misspell(rng, p[-1])
    items = [(new if k == p[-1] else k, v) for k, v in parent.items()]
    parent.clear()
    parent.update(items)
    return "rename %s -> %s" % (".".join(map(str, p)), new)


def m_unknown_key(rng, tree):
    maps = [p for p, v in paths(tree) if isinstance(v, dict)]
    p = rng.choice(maps)
    name = rng.choice(["foo", "dxx", "densty", "Position", "end_time", "solver2", "tolerence"])
    get(tree, p)[name] = rng.choice([1, "x", [0, 0]])
    return "add %s" % ".".join(map(str, p + (name,)))


def m_wrong_type(rng, tree):
    leaves = [p for p, v in paths(tree) if p]
    p = rng.choice(leaves)
    value = copy.deepcopy(rng.choice(WEIRD_VALUES))
    put(tree, p, value)
    return "set %s = %r" % (".".join(map(str, p)), value)


def m_weird_number(rng, tree):
    leaves = numeric_leaves(tree)
    p = rng.choice(leaves)
    old = get(tree, p)
    value = rng.choice(WEIRD_NUMBERS + [old * 1e6, old * 1e-6, -old, old * 1.5])
    put(tree, p, value)
    return "set %s = %r" % (".".join(map(str, p)), value)


def m_list_length(rng, tree):
    lists = [p for p, v in paths(tree) if p and isinstance(v, list)]
    p = rng.choice(lists)
    lst = get(tree, p)
    op = rng.choice(["drop", "append", "empty", "double"])
    if op == "drop" and lst:
        lst.pop(rng.randrange(len(lst)))
    elif op == "append":
        lst.append(copy.deepcopy(lst[-1]) if lst and rng.random() < 0.5 else rng.choice([0.0, [0.0, 0.0], "x"]))
    elif op == "empty":
        lst.clear()
    else:
        lst.extend(copy.deepcopy(lst))
    return "%s list %s" % (op, ".".join(map(str, p)))


def tank_box(tree):
    xs, ys = [], []
    for w in tree.get("walls") or []:
        for pt in (w.get("polyline") or []) if isinstance(w, dict) else []:
            if isinstance(pt, list) and len(pt) == 2:
                xs.append(pt[0])
                ys.append(pt[1])
    if not xs:
        return (0.0, 0.0, 1.0, 1.0)
    return (min(xs), min(ys), max(xs), max(ys))


def m_body_outside(rng, tree):
    bodies = tree.get("bodies")
    if not isinstance(bodies, list) or not bodies:
        return m_weird_number(rng, tree)
    b = rng.randrange(len(bodies))
    x0, y0, x1, y1 = tank_box(tree)
    where = rng.choice([[x1 + 1.0, y0 + 0.5 * (y1 - y0)], [x0 - 0.5, y0], [0.5 * (x0 + x1), y0 - 1.0],
                        [0.5 * (x0 + x1), y0], [x0, 0.5 * (y0 + y1)], [x1 + 1e6, 1e6],
                        [0.5 * (x0 + x1), y0 + 0.01]])
    bodies[b]["position"] = where
    return "bodies.%d.position = %r" % (b, where)


def m_overlap(rng, tree):
    bodies = tree.get("bodies")
    if not isinstance(bodies, list) or not bodies:
        return m_weird_number(rng, tree)
    b = copy.deepcopy(rng.choice(bodies))
    b["name"] = str(b.get("name", "b")) + "_copy"
    pos = b.get("position", [0, 0])
    if isinstance(pos, list) and len(pos) == 2 and all(isinstance(v, (int, float)) for v in pos):
        b["position"] = [pos[0] + rng.choice([0.0, 0.01, 0.05]), pos[1]]
    bodies.append(b)
    return "overlapping copy of a body"


def m_duplicate_entry(rng, tree):
    lists = [p for p, v in paths(tree) if p and isinstance(v, list) and v and isinstance(v[0], dict)]
    if not lists:
        return m_list_length(rng, tree)
    p = rng.choice(lists)
    lst = get(tree, p)
    lst.append(copy.deepcopy(rng.choice(lst)))
    return "duplicate an entry of %s" % ".".join(map(str, p))


def m_dx(rng, tree):
    value = rng.choice([1e-9, 1e-6, 1e-5, 10.0, 1e6, 0.0, -0.01])
    if isinstance(tree.get("fluid"), dict):
        tree["fluid"]["dx"] = value
    return "fluid.dx = %r" % value


def m_swap_values(rng, tree):
    leaves = [p for p, v in paths(tree) if p and not isinstance(v, (dict, list))]
    if len(leaves) < 2:
        return m_delete_key(rng, tree)
    a, b = rng.sample(leaves, 2)
    va, vb = get(tree, a), get(tree, b)
    put(tree, a, vb)
    put(tree, b, va)
    return "swap %s <-> %s" % (".".join(map(str, a)), ".".join(map(str, b)))


STRUCTURAL = [m_delete_key, m_misspell_key, m_unknown_key, m_wrong_type, m_weird_number,
              m_weird_number, m_list_length, m_body_outside, m_overlap, m_duplicate_entry, m_dx,
              m_swap_values]


def structural(rng, text):
    tree = yaml.safe_load(text)
    what = rng.choice(STRUCTURAL)(rng, tree)
    return yaml.safe_dump(tree, default_flow_style=rng.choice([None, False, True]), sort_keys=False), what


# ---------------------------------------------------------------- text mutations

def t_truncate(rng, text):
    n = rng.randrange(len(text) + 1)
    return text[:n], "truncate at byte %d" % n


def t_flip_bytes(rng, text):
    chars = list(text)
    k = rng.choice([1, 1, 2, 3, 8])
    for _ in range(k):
        i = rng.randrange(len(chars))
        chars[i] = chr(rng.choice([rng.randrange(32, 127), rng.choice([9, 10, 0x7f, 0xe9, 0x1f600])]))
    return "".join(chars), "flip %d bytes" % k


def t_duplicate_line(rng, text):
    lines = text.splitlines(True)
    i = rng.randrange(len(lines))
    lines.insert(i, lines[i])
    return "".join(lines), "duplicate line %d" % (i + 1)


def t_indent(rng, text):
    lines = text.splitlines(True)
    i = rng.randrange(len(lines))
    if rng.random() < 0.5:
        lines[i] = rng.choice([" ", "   ", "\t", "      "]) + lines[i]
    else:
        lines[i] = lines[i].lstrip(" ")
    return "".join(lines), "re-indent line %d" % (i + 1)


def t_delete_line(rng, text):
    lines = text.splitlines(True)
    i = rng.randrange(len(lines))
    del lines[i]
    return "".join(lines), "delete line %d" % (i + 1)


def t_swap_lines(rng, text):
    lines = text.splitlines(True)
    i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
    lines[i], lines[j] = lines[j], lines[i]
    return "".join(lines), "swap lines %d and %d" % (i + 1, j + 1)


def t_syntax(rng, text):
    tokens = [":", "{", "}", "[", "]", "- ", "&a ", "*a", "!!binary ", "? ", "'", '"', "#", ",",
              "<<: *x", "%YAML 1.2\n", "---\n", "...\n", "|", ">", "!!str "]
    i = rng.randrange(len(text) + 1)
    tok = rng.choice(tokens)
    return text[:i] + tok + text[i:], "insert %r at byte %d" % (tok, i)


NUMBER = re.compile(r"(?<![\w.])-?\d+(\.\d*)?([eE][-+]?\d+)?(?![\w.])")


def t_number(rng, text):
    spans = [m.span() for m in NUMBER.finditer(text)]
    if not spans:
        return t_flip_bytes(rng, text)
    a, b = rng.choice(spans)
    new = rng.choice(["0", "-1", "1e308", "1e309", "-1e308", ".nan", "nan", ".inf", "-.inf", "1e-320",
                      "0x1F", "1_000", "+5", "1.0.0", "1e", "--1", "99999999999999999999", "0.0"])
    return text[:a] + new + text[b:], "number at byte %d -> %s" % (a, new)


def t_empty(rng, text):
    return rng.choice(["", "\n", "# nothing\n", "---\n", "null\n", "[]\n", "42\n", "name\n"]), "near-empty file"


TEXTUAL = [t_truncate, t_flip_bytes, t_duplicate_line, t_indent, t_delete_line, t_swap_lines,
           t_syntax, t_number, t_number, t_empty]


def mutate(rng, text):
    if yaml is not None and rng.random() < 0.6:
        return structural(rng, text)
    if rng.random() < 0.05:
        return t_empty(rng, text)
    return rng.choice(TEXTUAL[:-1])(rng, text)


# ---------------------------------------------------------------- running and classifying

def classify_check(rc, stderr, mutant, timed_out):
    if timed_out:
        return "hang", ""
    if rc < 0 or SANITIZER.search(stderr):
        return "crash", ""
    if rc == 0:
        return "accepted", ""
    if rc != 2:
        return "crash", "exit code %d" % rc
    lines = [l for l in stderr.splitlines() if l.startswith("isphbs: ") and "warning:" not in l]
    if not lines:
        return "unlocated", "no message"
    message = lines[-1][len("isphbs: "):]
    if not message.startswith(mutant):
        return "unlocated", message
    rest = message[len(mutant):]
    if re.match(r"^:\d+:\d+: ", rest):
        return "refused", message
    head = rest[2:].split(": ", 1)[0] if rest.startswith(": ") else ""
    if KEY_PATH.match(head) and ": " in rest[2:]:
        return "refused", message
    if re.search(r"the case file is empty|case file cannot be read|is a directory", rest):
        return "refused", message
    return "unlocated", message


def run_check(binary, mutant, timeout):
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0", OMP_NUM_THREADS="1",
               OMP_WAIT_POLICY="passive")
    try:
        p = subprocess.run([binary, "check", mutant], capture_output=True, timeout=timeout, env=env)
        stderr = p.stderr.decode("utf-8", "replace")
        return classify_check(p.returncode, stderr, mutant, False) + (stderr,)
    except subprocess.TimeoutExpired:
        return ("hang", "", "")


def run_short(binary, mutant, out, timeout, end):
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0", OMP_NUM_THREADS="1",
               OMP_WAIT_POLICY="passive")
    cmd = [binary, "run", mutant, "--quiet", "--threads", "1", "--out", out,
           "--set", "time.end=%g" % end, "--set", "time.output_interval=%g" % (end / 2)]
    try:
        p = subprocess.run(cmd, capture_output=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return "hang", ""
    stderr = p.stderr.decode("utf-8", "replace")
    if p.returncode < 0 or SANITIZER.search(stderr):
        return "crash", stderr[-2000:]
    summary = os.path.join(out, "summary.json")
    status = None
    if os.path.exists(summary):
        with open(summary) as f:
            status = json.load(f).get("status")
    if p.returncode == 0 and status == "ok":
        return "ran", ""
    if p.returncode == 1 and status and status != "ok":
        return "blew_up", status
    # Exit 2 after `check` accepted the case: the run failed as if the input were bad (an
    # exception in the time loop), without a summary saying why. A defect, like a crash.
    return "failed", "exit %d, status %r: %s" % (p.returncode, status, stderr[-2000:])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--isphbs", required=True, help="the isphbs executable")
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60.0, help="s per `isphbs check`")
    ap.add_argument("--run-sample", type=int, default=10, help="accepted mutants run for a few steps")
    ap.add_argument("--run-end", type=float, default=0.003, help="time.end of those runs, s")
    ap.add_argument("--run-timeout", type=float, default=300.0)
    ap.add_argument("--keep", help="directory to keep the mutants and results in")
    ap.add_argument("--report", help="write the per-mutant results as JSON here")
    args = ap.parse_args()

    seeds = load_seeds()
    rng = random.Random(args.seed)
    work = args.keep or tempfile.mkdtemp(prefix="isphbs_mutants_")
    os.makedirs(work, exist_ok=True)
    mutants = []
    for i in range(args.count):
        origin, text = rng.choice(seeds)
        try:
            mutated, what = mutate(rng, text)
        except Exception as e:  # a mutation that does not apply to this seed: truncate instead
            mutated, what = t_truncate(rng, text)
            what += " (fallback: %s)" % type(e).__name__
        path = os.path.join(work, "mutant_%04d.yaml" % i)
        with open(path, "w", encoding="utf-8", errors="surrogatepass") as f:
            f.write(mutated)
        mutants.append({"file": path, "origin": origin, "mutation": what})

    t0 = time.time()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_check, args.isphbs, m["file"], args.timeout) for m in mutants]
        for m, fut in zip(mutants, futures):
            m["result"], m["message"], stderr = fut.result()
            if m["result"] in ("crash", "hang", "unlocated"):
                m["stderr"] = stderr[-3000:]
    check_seconds = time.time() - t0

    counts = collections.Counter(m["result"] for m in mutants)
    print("mutation test: %d mutants of %d cases, seed %d, %.0f s" % (len(mutants), len(seeds), args.seed, check_seconds))
    for k in ("accepted", "refused", "unlocated", "crash", "hang"):
        print("  %-10s %5d" % (k, counts.get(k, 0)))
    refused = [m for m in mutants if m["result"] == "refused"]
    located = sum(1 for m in refused if re.match(r".*?\.yaml:\d+:\d+: ", m["message"]))
    whole = sum(1 for m in refused if re.search(r"\.yaml: (the case file is empty|case file cannot be read)", m["message"]))
    print("  (refused with LINE:COL: %d; with the key path only: %d; the file as a whole (empty): %d)"
          % (located, len(refused) - located - whole, whole))

    accepted = [m for m in mutants if m["result"] == "accepted"]
    sample = random.Random(args.seed + 1).sample(accepted, min(args.run_sample, len(accepted)))
    run_counts = collections.Counter()
    t1 = time.time()
    for m in sample:
        out = os.path.join(work, "run_" + os.path.basename(m["file"])[:-5])
        m["run"], m["run_message"] = run_short(args.isphbs, m["file"], out, args.run_timeout, args.run_end)
        run_counts[m["run"]] += 1
        if m["run"] in ("ran", "blew_up") and not args.keep:
            shutil.rmtree(out, ignore_errors=True)
    if sample:
        print("short runs of %d accepted mutants (time.end = %g s), %.0f s:" % (len(sample), args.run_end, time.time() - t1))
        for k in ("ran", "blew_up", "failed", "crash", "hang"):
            print("  %-10s %5d" % (k, run_counts.get(k, 0)))

    bad = [m for m in mutants if m["result"] in ("crash", "hang", "unlocated")]
    bad += [m for m in sample if m["run"] in ("crash", "hang", "failed")]
    for m in bad[:20]:
        print("FAIL %s (%s: %s): %s %s" % (m["file"], m["origin"], m["mutation"], m.get("run", m["result"]),
                                          (m.get("run_message") or m["message"])[:400]))
    if args.report:
        with open(args.report, "w") as f:
            json.dump({"counts": counts, "run_counts": run_counts, "check_seconds": check_seconds,
                       "mutants": mutants}, f, indent=1)
    if not args.keep and not bad:
        shutil.rmtree(work, ignore_errors=True)
    elif bad:
        print("mutants kept in", work)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
