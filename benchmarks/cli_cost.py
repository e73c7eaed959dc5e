"""What one impact costs as a whole process from the command line, and what its fixed cost is made of.

    .venv/bin/python benchmarks/cli_cost.py [--repeats 5] [--bytecode cached|none] [--out results/bench/cli_cost.json]

`diskimpact impact --model A --radius 20 --velocity 0.1 --out FILE.json` runs at the paper's step
and with --tolerance 1e-3, each as a fresh process, in turns (the same load on both), --repeats
times, after one run of each that fills the caches (bytecode, deck inputs, calibration rows):
best and median of the whole process's wall time and CPU time (user + system, its git's too),
and their ratios, the speedup a user at the shell sees. Beside each, the floor: a process that
only starts Python, imports numpy, loads LAMMPS and runs the deck on inputs made beforehand. The
fixed cost is then taken apart in processes of their own: Python's start (python -c pass), the
imports of a whole process (-X importtime, top-level modules summed), and the command run
through diskimpact.cli with a clock on each of its parts (the parser, the calibration table, the
deck's inputs, LAMMPS' start, the run, its outputs read, the record built and written), each
part's own wall and CPU time (nested parts subtracted), best and median.
"""

import argparse
import json
import math
import os
from pathlib import Path
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

from diskimpact.record import git_commit, software_versions  # noqa: E402

SCENE = ("impact", "--model", "A", "--radius", "20", "--velocity", "0.1")
COMMANDS = {"paper step": (), "tolerance 1e-3": ("--tolerance", "1e-3")}

# The child: the command through diskimpact.cli.main, each part's own seconds (its nested parts
# subtracted) and how often it ran. A part is "module:function" where the caller looks it up.
CHILD = r"""
import time
born = time.time()
import importlib, json, sys

def clock():
    return time.perf_counter(), time.process_time()

def since(begun):
    now = clock()
    return [now[0] - begun[0], now[1] - begun[1]]

started = clock()
import diskimpact.cli as cli
imported = since(started)
own, calls, stack = {}, {}, []

def timed(name, function):
    def wrapper(*args, **kwargs):
        stack.append([0.0, 0.0])
        begun = clock()
        try:
            return function(*args, **kwargs)
        finally:
            spent, nested = since(begun), stack.pop()
            mine = own.setdefault(name, [0.0, 0.0])
            for k in (0, 1):
                mine[k] += spent[k] - nested[k]
                if stack:
                    stack[-1][k] += spent[k]
            calls[name] = calls.get(name, 0) + 1
    wrapper.__wrapped__ = function
    return wrapper

parts, argv = json.loads(sys.argv[1])
begun = clock()
for where, name in parts.items():
    module, attribute = where.split(":")
    module = importlib.import_module(module)
    setattr(module, attribute, timed(name, getattr(module, attribute)))
patched = since(begun)
from diskimpact.model_a import deck
load = deck.lammps_class
def lammps_class():
    lammps = load()
    if not hasattr(lammps.file, "__wrapped__"):
        lammps.__init__ = timed("LAMMPS instance start", lammps.__init__)
        lammps.file = timed("the run (the deck in LAMMPS)", lammps.file)
        lammps.close = timed("LAMMPS instance close", lammps.close)
    return lammps
deck.lammps_class = timed("LAMMPS library load", lammps_class)
stdout = sys.stdout
sys.stdout = open("/dev/null", "w")
sys.argv = ["diskimpact", *argv]
begun = clock()
status = cli.command_line() if hasattr(cli, "command_line") else cli.main()
total = since(begun)
sys.stdout = stdout
own["imports of diskimpact.cli"] = imported
own["imports of the timed modules (else made inside their parts)"] = patched
print(json.dumps({"status": status, "main_seconds": total, "own": own, "calls": calls, "born": born,
                  "ended": time.time()}))
"""

# The floor: a process that only starts Python, imports numpy (to read a run back), loads LAMMPS
# and runs the deck on inputs made beforehand, as model A's driver does (diskimpact.model_a.deck),
# and nothing else.
FLOOR = r"""
import ctypes, json, sys
from pathlib import Path
import numpy
variables, deck, log = json.loads(sys.argv[1])
libmpi = Path(sys.prefix) / "lib" / "libmpi.so.12"
if libmpi.exists():
    ctypes.CDLL(str(libmpi), mode=ctypes.RTLD_GLOBAL)
from lammps import lammps
args = ["-nocite", "-log", log, "-screen", "none"]
for name, value in variables.items():
    args += ["-var", name, value]
lmp = lammps(cmdargs=args)
lmp.file(deck)
lmp.close()
"""

# where the command looks a function up (it is timed there): the part it is
PARTS = {
    "diskimpact.cli:build_parser": "argument parser (imports every registered model)",
    "diskimpact.cli:_scene_of_flags": "scene from the flags",
    "diskimpact.tolerance:read_table_and_sha256": "calibration table: read, checked, sha256",
    "diskimpact.tolerance:choose": "tolerance: the choice",
    "diskimpact.cli:_check_budget": "cost budget",
    "diskimpact.cli:_check_writable": "output checks",
    "diskimpact.model_a.lammps_model:_disk_file": "deck inputs: disk data file (lattice built, written)",
    "diskimpact.model_a.lammps_model:_table_file": "deck inputs: wall table written",
    "diskimpact.model_a.lammps_model:run_deck": "LAMMPS driver (-var settings, positions read back)",
    "diskimpact.model_a.lammps_model:_read_result": "reading LAMMPS outputs",
    "diskimpact.model_a.lammps_model:_read_series": "reading LAMMPS outputs",
    "diskimpact.model_a.lammps_model:_impact_result": "the result (triangles, measures, deck sha256)",
    "diskimpact.runner:build_record": "record: built and checked",
    "diskimpact.record.builder:git_commit": "record: git commit",
    "diskimpact.record.builder:software_versions": "record: software versions",
    "diskimpact.runner:write_outputs": "writing .json, .npz, .final.data",
    "diskimpact.cli:run_impact": "model A's run (the rest: scratch folder, deck variables)",
}


def command(extra, out):
    """The command line of one impact, as a user runs it (the console script beside this Python)."""
    script = Path(sys.executable).with_name("diskimpact")
    start = [str(script)] if script.exists() else [sys.executable, "-m", "diskimpact.cli"]
    return start + [*SCENE, *extra, "--out", str(out)]


def whole_process(extra, folder, env):
    """(wall seconds, CPU seconds: user + system, its children's too) of one fresh process running
    the command into `folder`. The CPU time is what a quiet core would take, near enough: on a
    loaded machine the wall time also counts the time the process waited for a core."""
    used = _children_cpu()
    begun = time.perf_counter()
    subprocess.run(command(extra, Path(folder) / "impact.json"), check=True, stdout=subprocess.DEVNULL, env=env)
    return time.perf_counter() - begun, _children_cpu() - used


def _children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def python_start(env):
    begun = time.perf_counter()
    subprocess.run([sys.executable, "-c", "pass"], check=True, env=env)
    return time.perf_counter() - begun


def import_seconds(extra, folder, env):
    """Seconds of every import of one whole process (-X importtime: the top-level imports' sum)."""
    done = subprocess.run([sys.executable, "-X", "importtime", "-m", "diskimpact.cli", *SCENE, *extra,
                           "--out", str(Path(folder) / "impact.json")],
                          check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    total = 0
    for line in done.stderr.splitlines():
        if line.startswith("import time:") and "|" in line:
            _, cumulative, name = line.split("|")
            if cumulative.strip().isdigit() and name.startswith(" ") and not name.startswith("  "):
                total += int(cumulative)
    return total * 1e-6


def parts(extra, folder, env):
    """({part: own wall seconds}, {part: own CPU seconds}, {part: calls}) of one instrumented
    process; Python's start and the exit after main are wall seconds in both (no clock of the
    process runs then)."""
    argv = [*SCENE, *extra, "--out", str(Path(folder) / "impact.json")]
    spawned = time.time()
    done = subprocess.run([sys.executable, "-c", CHILD, json.dumps([PARTS, argv])], check=True,
                          capture_output=True, text=True, env=env)
    ended = time.time()
    report = json.loads(done.stdout.splitlines()[-1])
    if report["status"] != 0:
        raise RuntimeError(f"the instrumented command exited {report['status']}: {done.stderr}")
    outside = ("imports of diskimpact.cli", "imports of the timed modules (else made inside their parts)")
    clocks = []
    for k in (0, 1):
        own = {part: seconds[k] for part, seconds in report["own"].items()}
        clocks.append({"Python start (to the first line)": report["born"] - spawned} | own | {
            "the rest of main (printing the record)":
                report["main_seconds"][k] - sum(v for part, v in own.items() if part not in outside),
            "process exit (after main)": ended - report["ended"]})
    clocks[0]["whole instrumented process"] = ended - spawned
    return clocks[0], clocks[1], report["calls"]


def floor_jobs(scratch):
    """{command: the FLOOR child's argument}: the deck's variables for the scene each command runs
    (with the step --tolerance chooses), its inputs written into `scratch`."""
    from diskimpact import tolerance
    from diskimpact.model_a import deck, deck_files, lammps_model
    from diskimpact.network.lattice import build_disk
    from diskimpact.scene import Scene

    scene = Scene(model="A", radius=20, impact_velocity=0.1)
    scenes = {"paper step": scene, "tolerance 1e-3": tolerance.apply(scene, "1e-3")[0]}
    data, table = Path(scratch) / "disk.data", Path(scratch) / "wall.table"
    deck_files.write_disk_data(data, build_disk(scene.radius, float(scene.lattice_angle)))
    deck_files.write_wall_table(table, scene.wall_decay, scene.wall_strength, scene.table_points)
    return {name: json.dumps([deck.deck_variables(scene, data, table, Path(scratch) / "floor"), str(lammps_model.DECK),
                              str(Path(scratch) / "floor.log")]) for name, scene in scenes.items()}


def floor_process(job, env):
    """(wall seconds, CPU seconds) of one FLOOR process."""
    used = _children_cpu()
    begun = time.perf_counter()
    subprocess.run([sys.executable, "-c", FLOOR, job], check=True, env=env)
    return time.perf_counter() - begun, _children_cpu() - used


def environment(bytecode, scratch):
    """The children's environment: Python's bytecode cached (in a folder of the scratch's, as a
    user's own checkout keeps it in __pycache__) or compiled anew by every process (none)."""
    env = dict(os.environ)
    if bytecode == "none":
        return env | {"PYTHONDONTWRITEBYTECODE": "1"}
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    return env | {"PYTHONPYCACHEPREFIX": str(Path(scratch) / "bytecode")}


def summary(values):
    return {"best": min(values), "median": statistics.median(values), "each": values}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--bytecode", choices=("cached", "none"), default="cached",
                        help="cached: as a checkout's __pycache__ keeps it (default); none: as under "
                             "PYTHONDONTWRITEBYTECODE=1, every module compiled by every process")
    parser.add_argument("--out", type=Path, default=Path("results/bench/cli_cost.json"))
    args = parser.parse_args()
    whole = {name: [] for name in COMMANDS}
    cpu = {name: [] for name in COMMANDS}
    floor = {name: [] for name in COMMANDS}
    floor_cpu = {name: [] for name in COMMANDS}
    measured = {name: {"parts": {}, "cpu": {}, "calls": {}} for name in COMMANDS}
    starts, imports = [], []
    with tempfile.TemporaryDirectory(prefix="cli-cost-") as scratch:
        env = environment(args.bytecode, scratch)
        for extra in COMMANDS.values():  # not counted: fills the bytecode and the deck inputs' caches
            with tempfile.TemporaryDirectory(dir=scratch) as folder:
                whole_process(extra, folder, env)
        jobs = floor_jobs(scratch)
        for repeat in range(args.repeats):  # in turns, so that each meets the same load
            for name, extra in COMMANDS.items():
                with tempfile.TemporaryDirectory(dir=scratch) as folder:
                    wall, used = whole_process(extra, folder, env)
                whole[name].append(wall)
                cpu[name].append(used)
                wall, used = floor_process(jobs[name], env)
                floor[name].append(wall)
                floor_cpu[name].append(used)
            said = [f"{name} {whole[name][-1]:.2f} s ({cpu[name][-1]:.2f} s CPU; floor {floor[name][-1]:.2f} s, "
                    f"{floor_cpu[name][-1]:.2f} s CPU)" for name in COMMANDS]
            print(f"repeat {repeat + 1}: " + ", ".join(said), file=sys.stderr)
        for repeat in range(args.repeats):
            starts.append(python_start(env))
            with tempfile.TemporaryDirectory(dir=scratch) as folder:
                imports.append(import_seconds(COMMANDS["tolerance 1e-3"], folder, env))
            for name, extra in COMMANDS.items():
                with tempfile.TemporaryDirectory(dir=scratch) as folder:
                    own, own_cpu, calls = parts(extra, folder, env)
                for key, clock in (("parts", own), ("cpu", own_cpu)):
                    for part, seconds in clock.items():
                        measured[name][key].setdefault(part, []).append(seconds)
                measured[name]["calls"] = calls
    paper, tuned = (whole[name] for name in COMMANDS)
    paper_cpu, tuned_cpu = (cpu[name] for name in COMMANDS)
    report = {
        "what": __doc__.split("\n\n")[2].replace("\n", " "),
        "command": "diskimpact " + " ".join(SCENE) + " --out FILE.json",
        "bytecode": args.bytecode,
        "whole_process_seconds": {name: summary(values) for name, values in whole.items()},
        "ratio_best": min(paper) / min(tuned),
        "ratio_median": statistics.median(paper) / statistics.median(tuned),
        "whole_process_cpu_seconds": {name: summary(values) for name, values in cpu.items()},
        "cpu_ratio_best": min(paper_cpu) / min(tuned_cpu),
        "cpu_ratio_median": statistics.median(paper_cpu) / statistics.median(tuned_cpu),
        "floor": {"what": "a process that only starts Python, imports numpy, loads LAMMPS and runs the deck "
                          "on inputs made beforehand (about the best a Python driver of the deck could do)",
                  "whole_process_seconds": {name: summary(values) for name, values in floor.items()},
                  "whole_process_cpu_seconds": {name: summary(values) for name, values in floor_cpu.items()},
                  "ratio_best": min(floor["paper step"]) / min(floor["tolerance 1e-3"]),
                  "cpu_ratio_best": min(floor_cpu["paper step"]) / min(floor_cpu["tolerance 1e-3"])},
        "python_start_seconds": summary(starts),
        "imports_seconds": summary(imports),
        "parts_seconds": {name: {part: summary(values) for part, values in m["parts"].items()}
                          for name, m in measured.items()},
        "parts_cpu_seconds": {name: {part: summary(values) for part, values in m["cpu"].items()}
                              for name, m in measured.items()},
        "part_calls": {name: m["calls"] for name, m in measured.items()},
        "repeats": args.repeats, "date": time.strftime("%Y-%m-%d"),
        "machine": platform.processor() or platform.machine(), "cores": os.cpu_count(),
        "load_average": os.getloadavg(), "commit": git_commit(), "versions": software_versions(),
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    print(f"python -c pass: best {min(starts) * 1e3:.0f} ms; imports (-X importtime): best {min(imports) * 1e3:.0f} ms",
          file=sys.stderr)
    for name in COMMANDS:
        print(f"{name}: whole process best {min(whole[name]):.3f} s, median {statistics.median(whole[name]):.3f} s; "
              f"CPU best {min(cpu[name]):.3f} s, median {statistics.median(cpu[name]):.3f} s", file=sys.stderr)
        for part, values in measured[name]["parts"].items():
            used = measured[name]["cpu"].get(part, [math.nan])
            print(f"    {part:<62} {min(values) * 1e3:8.1f} ms  (median {statistics.median(values) * 1e3:6.1f}); "
                  f"CPU {min(used) * 1e3:8.1f} ms (median {statistics.median(used) * 1e3:6.1f})", file=sys.stderr)
    for name in COMMANDS:
        print(f"floor, {name}: best {min(floor[name]):.3f} s, CPU best {min(floor_cpu[name]):.3f} s", file=sys.stderr)
    print(f"floor ratio: best {report['floor']['ratio_best']:.1f}x, "
          f"of the CPU time {report['floor']['cpu_ratio_best']:.1f}x", file=sys.stderr)
    print(f"ratio: best {report['ratio_best']:.1f}x, median {report['ratio_median']:.1f}x; of the CPU time: "
          f"best {report['cpu_ratio_best']:.1f}x, median {report['cpu_ratio_median']:.1f}x", file=sys.stderr)


if __name__ == "__main__":
    main()
