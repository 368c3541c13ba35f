#!/usr/bin/env python3
"""Faults and determinism of the commands that write data (docs/hardening.md, issue 15).

  fault_test.py --mjrescue BIN --source DIR --command NAME --mode MODE [--kills N] [--seed S]

Each command runs a small job of its own (below). The reference is one uninterrupted run.
Modes:
  determinism  a second process, with another thread or worker count where the command
               has one, writes the same bytes (but the files that hold wall-clock times);
  kill         SIGKILL to the whole process group at N seeded instants within the
               reference's duration; after each, every file under a final name is whole
               (equal to the reference's, or, for the files a command rewrites as it goes
               and the timing files, a valid file of its format); then the resume gives the
               reference's bytes and leaves no temporary;
  disk         a write limit (RLIMIT_FSIZE) at several sizes, and where this process may
               mount one, a tmpfs too small for the output: exit 1 with one error line
               naming a file, nothing partial under a final name, no temporary left, and
               the resume (limit lifted, the tmpfs grown) gives the reference's bytes;
  inputs       missing, empty, wrong-type and unreadable inputs, an output folder that is
               a file: a non-zero exit, one line naming the path, nothing written; then the
               whole job from a folder with spaces and non-ASCII names gives the
               reference's bytes.
Prints one line per check; exits 0 when all hold, 1 otherwise, 77 (skip) for nothing.
"""

import argparse
import hashlib
import json
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

TEMPORARY = re.compile(r"^\..+\.tmp\.\d+$")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
PNG_END = b"IEND\xaeB`\x82"


class Job:
    """One command's small job. Paths in argv are relative to a workspace folder that
    holds the inputs (set up by `prepare`); OUT is the output folder's name there."""

    def __init__(self, name, argv, prepare=None, resume=None, ok=(0,), volatile=(),
                 progressive=(), threads=None, bad_inputs=(), make_out=False):
        self.name = name
        self.argv = argv                  # list; "OUT" is replaced by the output folder
        self.prepare = prepare            # fn(workspace, run) -> None
        self.resume = resume or argv      # the command that continues a killed run
        self.ok = ok                      # exit codes of a finished run
        self.volatile = [re.compile(p) for p in volatile]        # wall-clock files
        self.progressive = [re.compile(p) for p in progressive]  # rewritten as it goes
        self.threads = threads            # (argv with 1 thread, argv with 2) or None
        self.bad_inputs = bad_inputs      # [(label, fn(workspace) -> argv)]
        self.make_out = make_out          # the command writes one file into OUT/, made first

    def is_volatile(self, rel):
        return any(p.search(rel) for p in self.volatile)

    def is_progressive(self, rel):
        return any(p.search(rel) for p in self.progressive)


def sub(argv, out):
    return [out + a[3:] if a == "OUT" or a.startswith("OUT/") else a for a in argv]


# --- the jobs ------------------------------------------------------------------------

RUN_VOLATILE = [r"(^|/)summary\.json$", r"(^|/)report\.html$", r"(^|/)report\.md$",
                r"(^|/)report_timing\.png$"]


def make_jobs(source, run):
    """run(workspace, argv, **kw) runs mjrescue; used to prepare inputs."""

    def copy_config(ws):
        os.makedirs(os.path.join(ws, "configs"), exist_ok=True)
        shutil.copy(os.path.join(source, "training/configs/chair_test.yaml"),
                    os.path.join(ws, "configs/chair_test.yaml"))

    def copy_scenario(ws):
        os.makedirs(os.path.join(ws, "scenarios"), exist_ok=True)
        shutil.copy(os.path.join(source, "scenes/scenarios/office_patrol.yaml"),
                    os.path.join(ws, "scenarios/office_patrol.yaml"))

    def copy_sweep(ws):
        shutil.copytree(os.path.join(source, "scenes/sweeps"), os.path.join(ws, "sweeps"),
                        dirs_exist_ok=True)
        # Two jobs of 15 simulated seconds (the shipped tiny sweep has four of 30).
        with open(os.path.join(ws, "sweeps/two_jobs.yaml"), "w") as f:
            f.write("scenario: scenarios/office_laser.yaml\nduration_s: 15\nrender: false\n"
                    "grid:\n  seeds: [1]\n  dust: [0, 8]\n"
                    "  sensors: [[laser, victim_sensor, odometry]]\n")

    def dataset(ws):
        copy_config(ws)
        run(ws, ["generate", "configs/chair_test.yaml", "--out", "data", "--count", "12",
                 "--seed", "5", "--quiet"])

    def shards(ws):
        copy_config(ws)
        for k in (1, 2):
            run(ws, ["generate", "configs/chair_test.yaml", "--out", "part%d" % k, "--count",
                     "3", "--seed", "5", "--shard", "%d/2" % k, "--quiet"])

    def not_yaml(ws, name):
        with open(os.path.join(ws, name), "wb") as f:
            f.write(PNG_SIGNATURE + bytes(range(256)) * 4)
        return name

    def empty(ws, name):
        open(os.path.join(ws, name), "wb").close()
        return name

    def folder(ws, name):
        os.makedirs(os.path.join(ws, name), exist_ok=True)
        return name

    generate = ["generate", "configs/chair_test.yaml", "--out", "OUT", "--count", "4",
                "--seed", "3", "--quiet"]
    train = ["train", "--data", "data", "--class", "chair", "--out", "OUT", "--num-pos", "10",
             "--num-neg", "30", "--num-stages", "5", "--width", "20", "--height", "30",
             "--no-render-negatives"]
    run_args = ["run", "scenarios/office_patrol.yaml", "--out", "OUT", "--duration", "2",
                "--save-frames", "10", "--quiet"]
    sweep = ["sweep", "sweeps/two_jobs.yaml", "--out", "OUT", "--quiet"]
    merge = ["dataset", "merge", "part1", "part2", "--out", "OUT"]
    export = ["scenes", "export", "house", "--out", "OUT", "--seed", "3"]

    def replace_arg(argv, old, new):
        return [new if a == old else a for a in argv]

    def bad(argv, position_value, maker):
        """Bad-input cases: the input at `position_value` replaced by what `maker` makes."""
        return lambda ws: replace_arg(argv, position_value, maker(ws))

    def standard_bad(argv, value, ext):
        return [
            ("missing", lambda ws: replace_arg(argv, value, "no_such_input" + ext)),
            ("empty", bad(argv, value, lambda ws: empty(ws, "empty" + ext))),
            ("wrong type (PNG bytes)", bad(argv, value, lambda ws: not_yaml(ws, "png" + ext))),
            ("a folder", bad(argv, value, lambda ws: folder(ws, "folder" + ext))),
        ]

    jobs = {
        "generate": Job(
            "generate", generate, prepare=copy_config, resume=generate + ["--resume"],
            threads=None,
            bad_inputs=standard_bad(generate, "configs/chair_test.yaml", ".yaml")),
        "train": Job(
            "train", train, prepare=dataset,
            # The cascade so far is rewritten after every stage, and params.json when the
            # run starts; both whole at every instant.
            progressive=[r"^cascade\.xml$"],
            threads=(train + ["--threads", "1"], train + ["--threads", "2"]),
            bad_inputs=[("missing", lambda ws: replace_arg(train, "data", "no_such_data")),
                        ("a file", lambda ws: replace_arg(train, "data",
                                                          not_yaml(ws, "data.png")))]),
        "run": Job(
            "run", run_args, prepare=copy_scenario, ok=(0, 3), volatile=RUN_VOLATILE,
            bad_inputs=standard_bad(run_args, "scenarios/office_patrol.yaml", ".yaml")),
        "sweep": Job(
            "sweep", sweep, prepare=copy_sweep, ok=(0, 3),
            volatile=RUN_VOLATILE + [r"(^|/)job\.log$", r"^timing\.csv$", r"(^|/)result\.json$",
                                     r"^plots/timing", r"^\.sweep\.lock$"],
            # The combined tables and charts are written with what there is when jobs fail.
            progressive=[r"^results\.(csv|md)$", r"^plots/"],
            threads=(sweep + ["--workers", "1"], sweep + ["--workers", "2"]),
            bad_inputs=standard_bad(sweep, "sweeps/two_jobs.yaml", ".yaml")),
        "merge": Job(
            "merge", merge, prepare=shards,
            bad_inputs=[("missing", lambda ws: replace_arg(merge, "part2", "no_such_part")),
                        ("a file", lambda ws: replace_arg(merge, "part2",
                                                          not_yaml(ws, "part2.png"))),
                        ("an empty folder", lambda ws: replace_arg(merge, "part2",
                                                                   folder(ws, "empty_part")))]),
        "export": Job(
            "export", export,
            bad_inputs=[("unknown world", lambda ws: replace_arg(export, "house", "castle")),
                        ("missing scenario", lambda ws: replace_arg(export, "house",
                                                                    "no_such.yaml")),
                        ("wrong type (PNG bytes)", lambda ws: replace_arg(
                            export, "house", not_yaml(ws, "png.yaml")))]),
    }
    # Determinism only: the other commands that write data.
    def range_config(ws):
        with open(os.path.join(ws, "range.yaml"), "w") as f:
            f.write("seed: 2\nworlds: [house]\nlightings: [template]\npostures: [standing]\n"
                    "approach_deg: [0, 60]\ndistances: {from_m: 6, to_m: 2, step_m: 2}\n"
                    "resolutions: [[400, 300]]\nvictim: {height_m: 1.75}\n"
                    "camera: {height_m: 0.5, hfov_deg: 45, shadows: false}\n"
                    "victim_sensor: {range_m: 6}\n")

    def pipeline(ws):
        dataset(ws)
        with open(os.path.join(ws, "pipeline.yaml"), "w") as f:
            f.write("- {name: gaussian_noise, severity: 3}\n- {name: motion_blur, severity: 2}\n"
                    "- {name: jpeg, severity: 2}\n")

    models = os.path.join(source, "training/models")
    jobs.update({
        "render": Job("render", ["render", os.path.join(source, "scenes/builtin/default.xml"),
                                 "--camera", "robot", "--out", "OUT"]),
        "detect": Job("detect", ["detect", "--cascade", os.path.join(models, "chair.xml"),
                                 "data/images", "--draw", "OUT", "--json"], prepare=dataset),
        "eval": Job("eval", ["eval", "--cascade", os.path.join(models, "chair.xml"), "--data",
                             "data", "--class", "chair", "--out", "OUT"], prepare=dataset,
                    # The metrics carry the detection time per image (ms) in their last
                    # column; everything else is compared.
                    volatile=[r"timing", r"^metrics\.(csv|json|md)$"]),
        "corrupt": Job("corrupt", ["corrupt", "data/images", "--pipeline", "pipeline.yaml",
                                   "--out", "OUT", "--seed", "4"], prepare=pipeline),
        "stats": Job("stats", ["dataset", "stats", "data", "--sheet", "OUT/sheet.png"],
                     prepare=dataset, make_out=True),
        "preview": Job("preview", ["scenes", "preview", "house", "--seed", "3", "--out",
                                   "OUT/preview.png", "--views", "2"],
                       make_out=True),
        "mirror": Job("mirror", ["cascade", "mirror", os.path.join(models, "face_left.xml"),
                                 "OUT/mirrored.xml"],
                      make_out=True),
        "range-sweep": Job(
            "range-sweep", ["range-sweep", "range.yaml", "--out", "OUT"], prepare=range_config,
            # The summary, its Markdown and chart give wall-clock times per job; the
            # detections (range_sweep.csv) are compared.
            volatile=[r"^range_sweep\.(json|md|png)$"],
            threads=(["range-sweep", "range.yaml", "--out", "OUT", "--workers", "1"],
                     ["range-sweep", "range.yaml", "--out", "OUT", "--workers", "2"])),
        "visibility-sweep": Job(
            "visibility-sweep", ["visibility-sweep", "scenarios/office_patrol.yaml", "--out", "OUT",
                                 "--visibilities", "inf,8", "--duration", "2", "--quiet"],
            prepare=copy_scenario, ok=(0, 3),
            # Each run's console log and the sweep's JSON and Markdown give real-time
            # factors; the table of results (visibility.csv) and the runs are compared.
            volatile=RUN_VOLATILE + [r"^vis_[^/]*\.log$", r"^visibility\.(json|md)$"],
            threads=(["visibility-sweep", "scenarios/office_patrol.yaml", "--out", "OUT",
                      "--visibilities", "inf,8", "--duration", "2", "--quiet", "--workers", "1"],
                     ["visibility-sweep", "scenarios/office_patrol.yaml", "--out", "OUT",
                      "--visibilities", "inf,8", "--duration", "2", "--quiet", "--workers", "2"])),
    })
    return jobs


# --- checks --------------------------------------------------------------------------

class Report:
    def __init__(self, label):
        self.label = label
        self.failures = 0
        self.checks = 0

    def check(self, ok, what):
        self.checks += 1
        if not ok:
            self.failures += 1
        print("%s %s: %s" % ("ok  " if ok else "FAIL", self.label, what), flush=True)
        return ok


def files_under(root):
    out = {}
    for base, dirs, names in os.walk(root):
        dirs.sort()
        for n in sorted(names):
            path = os.path.join(base, n)
            out[os.path.relpath(path, root)] = path
    return out


def digest(path, ws):
    """SHA-256 of a file with the workspace's path in it made neutral (a sweep job's run log
    names its scenario by absolute path)."""
    with open(path, "rb") as f:
        data = f.read()
    return hashlib.sha256(data.replace(os.path.abspath(ws).encode(), b"<WS>")).hexdigest()


def valid_file(path):
    """Whether a file is a whole file of its format (by extension); '' or the reason."""
    with open(path, "rb") as f:
        data = f.read()
    name = os.path.basename(path)
    ext = os.path.splitext(name)[1]
    try:
        if ext == ".json":
            json.loads(data)
        elif ext == ".jsonl":
            for line in data.decode().splitlines():
                if line.strip():
                    json.loads(line)
        elif ext == ".png":
            if not data.startswith(PNG_SIGNATURE) or not data.endswith(PNG_END):
                return "not a whole PNG"
        elif ext == ".xml":
            ET.fromstring(data)
        elif ext in (".csv", ".md", ".txt", ".html", ".yaml", ".dat"):
            if data and not data.endswith(b"\n"):
                return "does not end with a newline"
        elif name == ".sweep.lock":
            pass
    except Exception as e:  # noqa: BLE001 - any parse error is the finding
        return "does not parse: %s" % e
    return ""


def check_outputs(rep, job, out, ref, when, finished):
    """Files under `out` against the reference digests `ref`."""
    got = files_under(out) if os.path.isdir(out) else {}
    temporaries = [r for r in got if TEMPORARY.match(os.path.basename(r))
                   or r.endswith(".partial")]
    finals = {r: p for r, p in got.items() if r not in temporaries}
    bad = []
    for rel, path in finals.items():
        if rel not in ref:
            bad.append("%s is not an output of the reference" % rel)
        elif job.is_volatile(rel) or (not finished and job.is_progressive(rel)):
            why = valid_file(path)
            if why:
                bad.append("%s %s" % (rel, why))
        elif digest(path, os.path.dirname(out)) != ref[rel]:
            bad.append("%s differs from the reference" % rel)
    ok = rep.check(not bad, "%s: %d files under final names whole%s" % (
        when, len(finals), "" if not bad else " -- " + "; ".join(bad[:4])))
    if finished:
        missing = sorted(set(ref) - set(finals))
        ok &= rep.check(not missing, "%s: every reference file present%s" % (
            when, "" if not missing else " -- missing " + ", ".join(missing[:4])))
        ok &= rep.check(not temporaries, "%s: no temporary left%s" % (
            when, "" if not temporaries else " -- " + ", ".join(temporaries[:4])))
    return ok


class Runner:
    def __init__(self, binary):
        self.binary = binary
        self.env = dict(os.environ)
        self.env.setdefault("EGL_PLATFORM", "surfaceless")

    def run(self, ws, argv, limit_bytes=None, timeout=600, check=True):
        def limit():
            os.setsid()
            if limit_bytes is not None:
                resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
        t0 = time.monotonic()
        p = subprocess.run([self.binary] + argv, cwd=ws, env=self.env, preexec_fn=limit,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
        wall = time.monotonic() - t0
        if check and p.returncode not in (0, 3):
            sys.exit("fault_test: setup command failed (%d): %s\n%s" % (
                p.returncode, " ".join(argv), p.stderr.decode(errors="replace")))
        return p.returncode, p.stdout.decode(errors="replace"), p.stderr.decode(
            errors="replace"), wall

    def run_killed(self, ws, argv, delay):
        p = subprocess.Popen([self.binary] + argv, cwd=ws, env=self.env, start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            p.wait(timeout=delay)
            return False  # finished before the kill
        except subprocess.TimeoutExpired:
            pass
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
        # Sweep workers are in the same group; wait until none is left.
        for _ in range(100):
            try:
                os.killpg(p.pid, 0)
                time.sleep(0.05)
            except ProcessLookupError:
                break
        return True


def reference(runner, job, root):
    ws = os.path.join(root, "ref")
    os.makedirs(ws)
    if job.prepare:
        job.prepare(ws)
    if job.make_out:
        os.makedirs(os.path.join(ws, "out"))
    rc, _, err, wall = runner.run(ws, sub(job.argv, "out"), check=False)
    if rc not in job.ok:
        sys.exit("fault_test: the reference run failed (%d):\n%s" % (rc, err))
    ref = {rel: digest(p, ws) for rel, p in files_under(os.path.join(ws, "out")).items()}
    return ws, ref, wall


def fresh_workspace(job, ref_ws, path):
    """A copy of the reference's inputs (not its output) at `path`."""
    shutil.copytree(ref_ws, path, ignore=lambda d, names: ["out"] if d == ref_ws else [])
    return path


# --- modes ---------------------------------------------------------------------------

def mode_determinism(runner, job, root, rep):
    ref_ws, ref, _ = reference(runner, job, root)
    variants = [("a second process", job.argv)]
    if job.threads:
        variants = [("a second process, 1 thread/worker", job.threads[0]),
                    ("a third process, 2 threads/workers", job.threads[1])]
    for k, (label, argv) in enumerate(variants):
        ws = fresh_workspace(job, ref_ws, os.path.join(root, "det%d" % k))
        if job.make_out:
            os.makedirs(os.path.join(ws, "out"))
        rc, _, err, _ = runner.run(ws, sub(argv, "out"), check=False)
        rep.check(rc in job.ok, "%s: exit %d" % (label, rc))
        got = {rel: digest(p, ws) for rel, p in files_under(os.path.join(ws, "out")).items()}
        compared = [r for r in ref if not job.is_volatile(r)]
        differ = [r for r in compared if got.get(r) != ref[r]]
        extra = sorted(set(got) - set(ref))
        rep.check(not differ and not extra, "%s: the same bytes in %d files%s" % (
            label, len(compared), "" if not (differ or extra) else
            " -- differ: " + ", ".join((differ + extra)[:4])))


def mode_kill(runner, job, root, rep, kills, seed):
    """Kills until `kills` runs were killed before they finished (a run that ends before its
    drawn instant still has its outputs and resume checked), at most 3 x `kills` tries."""
    ref_ws, ref, wall = reference(runner, job, root)
    rng = random.Random(seed)
    killed = 0
    tries = 0
    while killed < kills and tries < 3 * kills:
        delay = rng.uniform(0.0, 0.8 * wall)  # later runs may be quicker than the first
        ws = fresh_workspace(job, ref_ws, os.path.join(root, "kill%d" % tries))
        out = os.path.join(ws, "out")
        was_killed = runner.run_killed(ws, sub(job.argv, "out"), delay)
        killed += was_killed
        when = "kill %d at %.2f s of %.2f%s" % (tries, delay, wall, "" if was_killed else
                                                 " (finished first)")
        tries += 1
        check_outputs(rep, job, out, ref, when, finished=False)
        rc, _, err, _ = runner.run(ws, sub(job.resume, "out"), check=False)
        rep.check(rc in job.ok, "%s: resume exits %d%s" % (when, rc, "" if rc in job.ok else
                                                           " -- " + err.strip()[-300:]))
        check_outputs(rep, job, out, ref, when + ", resumed", finished=True)
        shutil.rmtree(ws)
    rep.check(killed == kills, "%d runs killed before they finished, in %d tries" % (
        killed, tries))


def one_error_line(err):
    lines = [l for l in err.splitlines() if l.strip()]
    errors = [l for l in lines if "error" in l.lower()]
    return lines, errors


def full_disk_case(runner, job, ref_ws, ref, rep, ws, label, limit=None, grow=None):
    out = os.path.join(ws, "out")
    rc, _, err, _ = runner.run(ws, sub(job.argv, "out"), limit_bytes=limit, check=False)
    lines, errors = one_error_line(err)
    if rc in job.ok and not errors:
        # The limit was above every file this run wrote (possible for small outputs).
        rep.check(True, "%s: every file fit; finished with %d" % (label, rc))
        check_outputs(rep, job, out, ref, label, finished=True)
        return
    rep.check(rc == 1 or (job.name == "sweep" and rc == 4),
              "%s: exit %d (1 expected%s)" % (label, rc, ", or 4" if job.name == "sweep" else ""))
    first = errors[0] if errors else (lines[-1] if lines else "")
    rep.check(len(errors) >= 1 and ("/" in first or ".") and
              re.search(r"(File too large|No space left)", err) is not None,
              "%s: error names a file and the reason: %s" % (label, first.strip()[:200]))
    # The folder may be kept with what was finished; nothing half-written in it.
    check_outputs(rep, job, out, ref, label, finished=False)
    got = files_under(out) if os.path.isdir(out) else {}
    temporaries = [r for r in got if TEMPORARY.match(os.path.basename(r)) or r.endswith(".partial")]
    rep.check(not temporaries, "%s: no temporary left%s" % (
        label, "" if not temporaries else " -- " + ", ".join(temporaries[:4])))
    if grow:
        grow()
    rc, _, err, _ = runner.run(ws, sub(job.resume, "out"), check=False)
    rep.check(rc in job.ok, "%s: resume exits %d%s" % (label, rc, "" if rc in job.ok else
                                                      " -- " + err.strip()[-300:]))
    check_outputs(rep, job, out, ref, label + ", resumed", finished=True)


def mode_disk(runner, job, root, rep):
    ref_ws, ref, _ = reference(runner, job, root)
    sizes = sorted(os.path.getsize(p) for p in files_under(os.path.join(ref_ws, "out")).values())
    largest = sizes[-1]
    limits = sorted({0, 1024, largest // 2, largest - 1})
    for k, limit in enumerate(limits):
        ws = fresh_workspace(job, ref_ws, os.path.join(root, "fsize%d" % k))
        full_disk_case(runner, job, ref_ws, ref, rep, ws, "file size limit %d bytes" % limit,
                       limit=limit)
        shutil.rmtree(ws)
    # A real full file system: the output folder a tmpfs too small for the output (root
    # only; skipped elsewhere).
    total = sum(sizes)
    ws = fresh_workspace(job, ref_ws, os.path.join(root, "tmpfs_ws"))
    mount = os.path.join(ws, "out")
    os.makedirs(mount)
    size_kb = max(64, total // 2 // 1024)
    if os.geteuid() != 0 or subprocess.run(
            ["mount", "-t", "tmpfs", "-o", "size=%dk,mode=0777" % size_kb, "tmpfs", mount],
            stderr=subprocess.DEVNULL).returncode != 0:
        print("skip %s: no tmpfs could be mounted (not root?)" % rep.label)
        return
    try:
        def grow():
            subprocess.run(["mount", "-o", "remount,size=%dk" % (total * 3 // 1024 + 4096),
                            mount], check=True)
        full_disk_case(runner, job, ref_ws, ref, rep, ws,
                       "tmpfs of %d KiB for %d KiB of output" % (size_kb, total // 1024),
                       grow=grow)
    finally:
        subprocess.run(["umount", "-l", mount])


def as_nobody():
    os.setgid(65534)
    os.setuid(65534)


def mode_inputs(runner, job, root, rep):
    ref_ws, ref, _ = reference(runner, job, root)
    for k, (label, make) in enumerate(job.bad_inputs):
        ws = fresh_workspace(job, ref_ws, os.path.join(root, "bad%d" % k))
        argv = sub(make(ws), "out")
        rc, _, err, _ = runner.run(ws, argv, check=False)
        lines, errors = one_error_line(err)
        rep.check(rc in (1, 2) and len(lines) == 1,
                  "%s: exit %d with %d line(s): %s" % (label, rc, len(lines), err.strip()[:200]))
        rep.check(not os.path.exists(os.path.join(ws, "out")), "%s: nothing written" % label)
        shutil.rmtree(ws)
    # Unreadable: an input without read permission, run as nobody (root reads anything).
    if os.geteuid() == 0 and job.name in ("generate", "run", "sweep"):
        ws = fresh_workspace(job, ref_ws, os.path.join(root, "unreadable"))
        target = {"generate": "configs/chair_test.yaml", "run": "scenarios/office_patrol.yaml",
                  "sweep": "sweeps/two_jobs.yaml"}[job.name]
        for base, dirs, names in os.walk(os.path.join(root)):
            os.chmod(base, 0o777)
        os.chmod(os.path.join(ws, target), 0)
        try:
            p = subprocess.run([runner.binary] + sub(job.argv, "out"), cwd=ws, env=runner.env,
                               preexec_fn=as_nobody, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE)
        except OSError as e:  # the binary's folder is closed to nobody
            p = None
            print("skip %s: unreadable input: cannot run mjrescue as nobody (%s)" % (
                rep.label, e))
        if p is not None:
            err = p.stderr.decode(errors="replace")
            rep.check(p.returncode == 1 and target in err and "ermission" in err,
                      "unreadable %s (as nobody): exit %d: %s" % (target, p.returncode,
                                                                  err.strip()[:200]))
            rep.check(not os.path.exists(os.path.join(ws, "out")), "unreadable: nothing written")
    # The output folder is a file.
    ws = fresh_workspace(job, ref_ws, os.path.join(root, "outfile"))
    with open(os.path.join(ws, "out"), "w") as f:
        f.write("not a folder\n")
    rc, _, err, _ = runner.run(ws, sub(job.argv, "out"), check=False)
    lines, _ = one_error_line(err)
    with open(os.path.join(ws, "out")) as f:
        intact = f.read() == "not a folder\n"
    rep.check(rc == 1 and len(lines) == 1 and "out" in err and intact,
              "output folder is a file: exit %d, file intact %s: %s" % (rc, intact,
                                                                      err.strip()[:200]))
    # Spaces and non-ASCII names: the same job from such a folder, into such a folder.
    odd = os.path.join(root, "a folder with spaces", "Überprüfung ñ 日本")
    ws = fresh_workspace(job, ref_ws, odd)
    rc, _, err, _ = runner.run(ws, sub(job.argv, "out ü é"), check=False)
    rep.check(rc in job.ok, "odd path: exit %d%s" % (rc, "" if rc in job.ok else
                                                   " -- " + err.strip()[-300:]))
    got = {rel: digest(p, ws) for rel, p in files_under(os.path.join(ws, "out ü é")).items()}
    differ = [r for r in ref if not job.is_volatile(r) and got.get(r) != ref[r]]
    rep.check(not differ and set(got) == set(ref), "odd path: the reference's bytes%s" % (
        "" if not differ else " -- differ: " + ", ".join(differ[:4])))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mjrescue", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--command", required=True)
    ap.add_argument("--mode", required=True,
                    choices=["determinism", "kill", "disk", "inputs", "all"])
    ap.add_argument("--kills", type=int, default=20)
    ap.add_argument("--seed", type=int, default=15)
    a = ap.parse_args()
    runner = Runner(os.path.abspath(a.mjrescue))
    source = os.path.abspath(a.source)
    jobs = make_jobs(source, lambda ws, argv: runner.run(ws, argv))
    job = jobs[a.command]
    rep = Report(a.command)
    modes = ["determinism", "kill", "disk", "inputs"] if a.mode == "all" else [a.mode]
    t0 = time.monotonic()
    for mode in modes:
        root = tempfile.mkdtemp(prefix="mjrescue_fault_%s_%s_" % (a.command, mode))
        os.chmod(root, 0o777)
        try:
            if mode == "determinism":
                mode_determinism(runner, job, root, rep)
            elif mode == "kill":
                mode_kill(runner, job, root, rep, a.kills, a.seed)
            elif mode == "disk":
                mode_disk(runner, job, root, rep)
            else:
                mode_inputs(runner, job, root, rep)
        finally:
            shutil.rmtree(root, ignore_errors=True)
    print("fault_test %s %s: %d checks, %d failed, %.1f s" % (
        a.command, a.mode, rep.checks, rep.failures, time.monotonic() - t0))
    return 1 if rep.failures else 0


if __name__ == "__main__":
    sys.exit(main())
