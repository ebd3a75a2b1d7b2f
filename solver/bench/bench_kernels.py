"""Benchmark and count the element kernels on the thesis wheel (the roofline of README.md).

Builds ``bench_kernels.c`` against the solver's objects, writes the bench's maneuver deck
(the thesis wheel of ``bench_wheel.py``: 1,720 hexahedra + 1,548 tied shells) and runs:

- timing (always): the kernels on a deformed state of the wheel, microseconds per
  element-step, minimum and median of ``--repeat`` repeats of ``--evaluations`` passes;
- ``--count``: what the kernels execute per element-step, counted by valgrind on the same
  program (repeatable on a shared machine, unlike times), inside the kernel functions
  themselves (their helpers are inlined into them, ``WS_KERNEL_HELPER``; libm's ``cbrt`` of
  the polar decomposition's scaled steps is not counted): instructions; floating-point
  operations, from callgrind's per-instruction execution counts and the disassembly
  (``vaddpd`` on ymm registers is 4 flops, ``vmulsd`` 1, ...; conversions, comparisons,
  sign and absolute-value masks are not flops); and the bytes the kernels bring from
  beyond L2, from cachegrind's simulation of this core's L1 and a 2 MB L2 as its last
  level (misses x 64 B).
- ``--peak``: builds and runs ``peak.c`` (the core's clock, peak GFLOP/s, read bandwidth)
  and prints the fraction of each ceiling the kernels reach.
- ``--step``: the same counts for the whole explicit step, on the solver itself: wheelsim
  runs the bench's maneuver deck shortened to 0.01 s of settling and 0.01 s of drive under
  callgrind with its cache simulation (this core's L1, a 2 MB L2 as last level), collecting
  only inside ``wsModel_Step`` and ``wsModel_Move`` (what one step does, without the
  model's set-up or the output); per element-step: instructions, flops, bytes beyond L2,
  for the whole step, for the kernels inside it and for each function that takes more
  than 2 % of the step's instructions. libm's instructions (``sin``, ``cos``, ``atan2``
  of the rotations and the contact) are counted as instructions, not flops.

Usage::

    .venv/bin/python solver/bench/bench_kernels.py [--repeat 9] [--count] [--peak]

Run the timing on an otherwise idle core: on a shared machine the minimum is the figure
least disturbed, and ``chrt -f 10`` in front of the command keeps other processes off the
core while it runs (a few seconds).
"""

from __future__ import annotations

import argparse
import collections
import json
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import meshio

REPO = Path(__file__).resolve().parents[2]
SOLVER = REPO / "solver"
sys.path.insert(0, str(REPO / "tests" / "solver"))

from wheel_model import POLICY, THESIS_MESH, scenario_deck, wheel_mesh  # noqa: E402  (test-side mesh generator)

KERNELS = {"hexahedron": "wsHex8_Force", "shell": "wsShell4_Force"}
# floating-point arithmetic mnemonics, AVX (the kernels' clones) and SSE (the rest of the
# step) forms; the lanes come from the register width
FLOP_OPS = re.compile(r"^v?(add|sub|mul|div|sqrt|min|max)(s|p)d$")
FMA_OPS = re.compile(r"^vf(n?)m(add|sub)(132|213|231)(s|p)d$")
NOT_FLOPS = {"min", "max"}  # comparisons: counted apart
L2_BYTES = 2 * 1024 * 1024


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=9, help="timed repeats (min and median reported)")
    parser.add_argument("--evaluations", type=int, default=20, help="internal-force passes per repeat")
    parser.add_argument("--count", action="store_true", help="count instructions, flops and bytes with valgrind")
    parser.add_argument("--peak", action="store_true", help="measure the core's ceilings (peak.c) and the fractions")
    parser.add_argument("--step", action="store_true", help="count the whole step of the solver with valgrind")
    parser.add_argument("--solver", type=Path, default=SOLVER / "build" / "wheelsim", help="the solver --step runs")
    parser.add_argument("--no-build", action="store_true", help="do not run make -C solver first")
    parser.add_argument("--keep", type=Path, help="keep the deck, programs and valgrind outputs here")
    return parser.parse_args(argv)


def build(workdir, no_build):
    if not no_build:
        subprocess.run(["make", "-C", str(SOLVER)], check=True, capture_output=True)
    objects = sorted(str(p) for p in (SOLVER / "build" / "obj").glob("*.o") if p.name != "main.o")
    program = workdir / "bench_kernels"
    subprocess.run(
        [
            "cc",
            "-O3",
            "-std=c11",
            "-Wall",
            "-Wextra",
            "-pedantic",
            "-D_POSIX_C_SOURCE=200809L",
            "-D_DEFAULT_SOURCE",
            f"-I{SOLVER / 'include'}",
            f"-I{SOLVER / 'src'}",
            str(SOLVER / "bench" / "bench_kernels.c"),
            *objects,
            "-o",
            str(program),
            "-lm",
        ],
        check=True,
    )
    return program


def write_deck(workdir):
    wheel = wheel_mesh(**THESIS_MESH)
    meshio.write(workdir / "wheel.inp", wheel.mesh, file_format="abaqus")
    deck = workdir / "maneuver.deck"
    deck.write_text(scenario_deck("maneuver", **POLICY["maneuver"], tied_band=True))
    return deck, wheel


def disassembly(program):
    """Address -> (mnemonic, operands) of every instruction of the program."""
    out = subprocess.run(
        ["objdump", "-d", "--no-show-raw-insn", str(program)], check=True, capture_output=True, text=True
    ).stdout
    table = {}
    for line in out.splitlines():
        m = re.match(r"\s*([0-9a-f]+):\s+(\S+)\s*(.*)", line)
        if m:
            table[int(m.group(1), 16)] = (m.group(2), m.group(3))
    return table


def flops_of(mnemonic, operands):
    """(flops, comparisons) of one execution of an instruction."""
    m, fma = FLOP_OPS.match(mnemonic), FMA_OPS.match(mnemonic)
    if not m and not fma:
        return 0, 0
    scalar = (m.group(2) if m else fma.group(4)) == "s"
    width = 8 if "%zmm" in operands else 4 if "%ymm" in operands else 2
    lanes = 1 if scalar else width
    if fma:
        return 2 * lanes, 0
    return (0, lanes) if m.group(1) in NOT_FLOPS else (lanes, 0)


def callgrind_counts(program, deck, workdir):
    """Per kernel: calls, instructions, flops, comparisons per call (callgrind, 1 evaluation)."""
    out = workdir / "callgrind.out"
    subprocess.run(
        [
            "valgrind",
            "--tool=callgrind",
            "--dump-instr=yes",
            "--compress-pos=no",
            "--compress-strings=no",
            f"--callgrind-out-file={out}",
            str(program),
            str(deck),
            "1",
            "1",
        ],
        check=True,
        capture_output=True,
    )
    code = disassembly(program)
    totals = collections.defaultdict(lambda: [0, 0, 0, 0])  # calls, instructions, flops, comparisons
    fn, first, skip = None, {}, False
    for line in out.read_text().splitlines():
        if line.startswith("fn="):
            fn = line[3:]
            continue
        if line.startswith("calls="):
            skip = True  # the next cost line is the call's inclusive cost
            continue
        m = re.match(r"(0x[0-9a-f]+) \d+ (\d+)$", line)
        if not m or fn is None:
            continue
        if skip:
            skip = False
            continue
        kernel = next((k for k, name in KERNELS.items() if fn.startswith(name)), None)
        if kernel is None:
            continue
        addr, count = int(m.group(1), 16), int(m.group(2))
        t = totals[kernel]
        if fn not in first:
            first[fn] = addr
        if addr == first[fn]:
            t[0] += count
        t[1] += count
        mnemonic, operands = code.get(addr, ("", ""))
        f, c = flops_of(mnemonic, operands)
        t[2] += f * count
        t[3] += c * count
    return {
        k: dict(calls=t[0], instructions=t[1] / t[0], flops=t[2] / t[0], comparisons=t[3] / t[0])
        for k, t in totals.items()
        if t[0]
    }


def cachegrind_bytes(program, deck, workdir, calls):
    """Per kernel: bytes per call from beyond a simulated 2 MB L2 (cachegrind, 3 evaluations)."""
    out = workdir / "cachegrind.out"
    subprocess.run(
        [
            "valgrind",
            "--tool=cachegrind",
            "--cache-sim=yes",
            f"--LL={L2_BYTES},16,64",
            f"--cachegrind-out-file={out}",
            str(program),
            str(deck),
            "3",
            "1",
        ],
        check=True,
        capture_output=True,
    )
    events, fn, sums = None, None, collections.defaultdict(lambda: collections.Counter())
    for line in out.read_text().splitlines():
        if line.startswith("events:"):
            events = line.split()[1:]
        elif line.startswith("fn="):
            fn = line[3:]
        elif fn and line[:1].isdigit():
            kernel = next((k for k, name in KERNELS.items() if fn.startswith(name)), None)
            if kernel:
                values = [int(v) for v in line.split()[1:]]
                sums[kernel].update(dict(zip(events, values)))
    # 3 evaluations: 1 warm-up + 3 solver passes + 3 kernel-alone passes = 7 calls per element
    return {k: 64.0 * (s["DLmr"] + s["DLmw"]) / (calls[k] * 7 / 3) for k, s in sums.items()}


def step_counts(binary, workdir, repeat):
    """Whole step of wheelsim on the shortened maneuver deck: per element-step, the
    instructions, flops and bytes beyond L2 of the step, of its kernels and of its
    largest functions (callgrind with cache simulation, collected in the step only)."""
    wheel = wheel_mesh(**THESIS_MESH)
    meshio.write(workdir / "wheel.inp", wheel.mesh, file_format="abaqus")
    policy = dict(POLICY["maneuver"], settle_time=0.01, real_drive_time=0.04, real_ramp=0.04, real_startup=0.0)
    deck = workdir / "step.deck"
    deck.write_text(scenario_deck("maneuver", **policy, tied_band=True, extra_control=", EQUILIBRIUM_CHECK=NO"))
    out, outdir = workdir / "callgrind.step.out", workdir / "step_run"
    subprocess.run(
        [
            "valgrind",
            "--tool=callgrind",
            "--dump-instr=yes",
            "--compress-pos=no",
            "--compress-strings=no",
            "--cache-sim=yes",
            f"--LL={L2_BYTES},16,64",
            "--toggle-collect=wsModel_Step",
            "--toggle-collect=wsModel_Move",
            f"--callgrind-out-file={out}",
            str(binary),
            str(deck),
            "-o",
            str(outdir),
        ],
        check=True,
        capture_output=True,
    )
    steps = json.loads((outdir / "summary.json").read_text())["steps"] + 1  # steps 0..N
    n = steps * (wheel.n_hex + wheel.n_shell)
    print(f"whole step: {steps} steps of {wheel.n_hex + wheel.n_shell} elements")
    total = print_step_counts(out, binary, n)
    # the time of the same run without valgrind: the step's phases of the solver's profile
    phases = ("gather", "kernel", "scatter", "contact", "accelerations", "boundary", "update")
    times = []
    for _ in range(repeat):
        subprocess.run([str(binary), str(deck), "-o", str(outdir)], check=True, capture_output=True)
        profile = json.loads((outdir / "summary.json").read_text())["profile"]
        times.append(1e6 * sum(profile[p] for p in phases) / n)
    us = statistics.median(times)
    print(f"whole step (the profile's phases but measure and output), median of {repeat}: {us:.3f} us/element-step")
    return dict(flops=total[1], bytes=total[2], us=us)


def print_step_counts(out, binary, n):
    """Print the step's counts per element-step from callgrind's output ``out`` of
    ``binary`` over ``n`` element-steps; return the whole step's (instructions, flops, bytes)."""
    code = disassembly(binary)
    events, fn, ob, skip = None, None, "", False
    per_fn = collections.defaultdict(lambda: [0, 0, 0])  # instructions, flops, bytes beyond L2
    for line in out.read_text().splitlines():
        if line.startswith("events:"):
            events = line.split()[1:]
            continue
        if line.startswith(("fn=", "ob=")):
            fn, ob = (line[3:], ob) if line.startswith("fn=") else (fn, line[3:])
            continue
        if line.startswith("calls="):
            skip = True  # the next cost line is the call's inclusive cost
            continue
        if not line.startswith("0x") or fn is None:
            continue
        if skip:
            skip = False
            continue
        fields = line.split()
        values = dict(zip(events, (int(v) for v in fields[2:])))
        own = Path(ob).resolve() == binary.resolve()
        t = per_fn[fn if own else f"{fn} ({Path(ob).name})"]
        t[0] += values.get("Ir", 0)
        t[2] += 64 * (values.get("DLmr", 0) + values.get("DLmw", 0))
        if own:
            t[1] += flops_of(*code.get(int(fields[0], 16), ("", "")))[0] * values.get("Ir", 0)
    total = [sum(t[q] for t in per_fn.values()) / n for q in range(3)]
    kernels = [sum(t[q] for f, t in per_fn.items() if f.startswith(tuple(KERNELS.values()))) / n for q in range(3)]
    print("per element-step          instructions    flops  bytes beyond L2  flops/byte")
    for label, c in (("whole step", total), ("kernels in it", kernels)):
        print(f"{label:24s} {c[0]:12.0f} {c[1]:8.0f} {c[2]:16.0f} {c[1] / c[2]:11.2f}")
    for f, t in sorted(per_fn.items(), key=lambda kv: -kv[1][0]):
        if t[0] / n >= 0.02 * total[0]:
            print(f"  {f[:22]:22s} {t[0] / n:12.0f} {t[1] / n:8.0f} {t[2] / n:16.0f}")
    return total


def run_peak(workdir):
    program = workdir / "peak"
    subprocess.run(["cc", "-O2", "-mavx2", "-mfma", str(SOLVER / "bench" / "peak.c"), "-o", str(program)], check=True)
    # run like the kernels above: a child inherits this script's scheduling (chrt), so the two compare
    out = subprocess.run([str(program)], check=True, capture_output=True, text=True).stdout
    print(out.rstrip())

    def figure(label):
        return float(re.search(rf"^{label}.*?([\d.]+) G", out, re.M).group(1))

    return dict(
        mul_add_gflops=figure("AVX2 multiply"), fma_gflops=figure("AVX2 FMA"), bandwidth_gbs=figure("read bandwidth")
    )


def main(argv=None):
    args = parse_args(argv)
    workdir = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="bench_kernels_"))
    workdir.mkdir(parents=True, exist_ok=True)
    program = build(workdir, args.no_build)
    deck, wheel = write_deck(workdir)
    timing = subprocess.run(
        [str(program), str(deck), str(args.evaluations), str(args.repeat)], check=True, capture_output=True, text=True
    ).stdout
    print(timing.rstrip())
    us = {
        k: float(re.search(rf"{label}.*?median ([\d.]+)", timing).group(1))
        for k, label in (("all", "solver kernel phase"), ("hexahedron", "hexahedron kernel"), ("shell", "shell kernel"))
    }
    step = step_counts(args.solver, workdir, args.repeat) if args.step else None
    if not (args.count or args.peak):
        return 0
    counts = callgrind_counts(program, deck, workdir)
    bytes_ = cachegrind_bytes(program, deck, workdir, {k: c["calls"] for k, c in counts.items()})
    n = {"hexahedron": wheel.n_hex, "shell": wheel.n_shell}
    print("per element-step      instructions    flops  comparisons  bytes beyond L2  flops/byte")
    for k, c in counts.items():
        print(
            f"{k:20s} {c['instructions']:12.0f} {c['flops']:8.0f} {c['comparisons']:12.0f} {bytes_[k]:16.0f}"
            f" {c['flops'] / bytes_[k]:11.2f}"
        )
    total = sum(n.values())
    mean = {
        q: sum(n[k] * (counts[k][q] if q != "bytes" else bytes_[k]) for k in n) / total
        for q in ("instructions", "flops", "bytes")
    }
    print(
        f"{'wheel mean':20s} {mean['instructions']:12.0f} {mean['flops']:8.0f} {'':12s} {mean['bytes']:16.0f}"
        f" {mean['flops'] / mean['bytes']:11.2f}"
    )
    if args.peak:
        peak = run_peak(workdir)
        for k in ("hexahedron", "shell"):
            gflops = counts[k]["flops"] / (us[k] * 1e3)
            gbs = bytes_[k] / (us[k] * 1e3)
            print(
                f"{k:10s} alone: {gflops:.2f} GFLOP/s = {100 * gflops / peak['mul_add_gflops']:.0f} % of the "
                f"multiply+add peak, {100 * gflops / peak['fma_gflops']:.0f} % of the FMA peak; {gbs:.1f} GB/s = "
                f"{100 * gbs / peak['bandwidth_gbs']:.0f} % of the read bandwidth"
            )
        gflops, gbs = mean["flops"] / (us["all"] * 1e3), mean["bytes"] / (us["all"] * 1e3)
        roof = min(peak["mul_add_gflops"], mean["flops"] / mean["bytes"] * peak["bandwidth_gbs"])
        print(
            f"solver kernel phase: {gflops:.2f} GFLOP/s, {gbs:.1f} GB/s; roofline at "
            f"{mean['flops'] / mean['bytes']:.2f} flop/byte: {roof:.1f} GFLOP/s, reached {100 * gflops / roof:.0f} %"
        )
        if step:
            gflops, gbs = step["flops"] / (step["us"] * 1e3), step["bytes"] / (step["us"] * 1e3)
            intensity = step["flops"] / step["bytes"]
            roof = min(peak["mul_add_gflops"], intensity * peak["bandwidth_gbs"])
            print(
                f"whole step: {gflops:.2f} GFLOP/s = {100 * gflops / peak['mul_add_gflops']:.0f} % of the multiply+add "
                f"peak, {gbs:.1f} GB/s; roofline at {intensity:.2f} flop/byte: {roof:.1f} GFLOP/s, reached "
                f"{100 * gflops / roof:.0f} %"
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
