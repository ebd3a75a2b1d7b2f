"""Robustness: mutated and truncated decks never crash, hang or leak the solver.

Seeded fuzzing of small valid decks (hexahedra, shells and beams; hub, ground, obstacle,
terramechanics soil, supports and loads) against the AddressSanitizer/LeakSanitizer build: lines deleted,
duplicated, swapped; characters flipped; files truncated; numbers replaced by huge,
negative, zero, NaN or malformed values; includes pointing nowhere; unknown keywords;
long lines and binary junk. Every run must end with exit 0, 2 or 3 within the timeout, put
at most the one documented line on stderr (``wheelsim: FILE:LINE: ...`` for 2,
``wheelsim: run failed: ...`` for 3) and no sanitizer report; a run (exit 0 or 3) writes
``summary.json`` saying ``ok`` or which check failed. One case in six is an edit that must
never pass as a success (a DT the mass cannot be scaled to, no or zero time stepping, an
absurd material constant) and must end with its own exit code.
"""

import json
import os
import re
import subprocess
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from wheel_model import scenario_deck, wheel_mesh
from wsharness import Mesh, box_mesh, cpu_count, isotropic, orthotropic, tied_plate_bar

N_CASES = 1000
TIMEOUT = 30.0
SANITIZER = re.compile(r"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:|SUMMARY: ")


def _solid_case():
    mesh = box_mesh(n=(2, 1, 1), size=(0.1, 0.05, 0.05))
    body = "\n".join(
        [
            orthotropic("CORE", 1.13e6, 1.67e6, 0.61e6, 2.08e6, 1.14e6, 2.01e6, 0.13, 0.24, 0.08, 20.3).strip(),
            "*SOLID SECTION, ELSET=SOLID, MATERIAL=CORE, AXES=CYLINDRICAL",
            "*HUB, NSET=ZMAX, MASS=1.0, LOAD=5.0, OMEGA=0.29, VX=0.1, VY=0.3, RAMP=0.002",
            "*GROUND, Z=0.0, MU=0.3",
            "*OBSTACLE, X=0.12, HEIGHT=0.01, RADIUS=0.002",
            "*CONTACT, NSET=ZMIN",
            "*CONTROL, SETTLE_TIME=0.004, DRIVE_TIME=0.004, DAMPING=50.0, DT=1e-4, MAX_STEPS=20000, EQUILIBRIUM_CHECK=NO",
            "*OUTPUT, HISTORY_DT=0.001, STRAINS=YES, STRAIN_DT=0.002, FRAMES=2, NODES=YES, ELEMENTS=YES, WATCH=XMAX",
        ]
    )
    return mesh, body


def _shell_beam_case():
    points = np.array(
        [[0, 0, 0.1], [0.05, 0, 0.1], [0.05, 0.05, 0.1], [0, 0.05, 0.1], [0.1, 0, 0.1], [0.1, 0.05, 0.1]], float
    )
    mesh = Mesh(
        points,
        [("quad", np.array([[0, 1, 2, 3], [1, 4, 5, 2]])), ("line", np.array([[0, 1], [1, 4]]))],
        {"PLATE": [np.array([0, 1]), np.array([], int)], "ROD": [np.array([], int), np.array([0, 1])]},
        {"ROOT": [0, 3], "TIP": [4, 5], "ALL": np.arange(6)},
    )
    body = "\n".join(
        [
            isotropic("STEEL", 2.1e11, 0.33, 7804.0).strip(),
            "*SHELL SECTION, ELSET=PLATE, MATERIAL=STEEL, THICKNESS=0.001",
            "*BEAM SECTION, ELSET=ROD, MATERIAL=STEEL, SECTION=RECT, WIDTH=0.004, HEIGHT=0.002",
            "0.0, 1.0, 0.0",
            "*BOUNDARY, NSET=ROOT, DOFS=123456",
            "*CLOAD, NSET=TIP, DOF=3, FORCE=-1.0, RAMP=0.001",
            "*INITIAL VELOCITY, NSET=ALL, VZ=-0.01, WY=0.1, CX=0.05",
            "*CONTROL, SETTLE_TIME=0.002, DRIVE_TIME=0.002, DAMPING=10.0, DT=2e-5, MAX_STEPS=20000, EQUILIBRIUM_CHECK=NO",
            "*OUTPUT, HISTORY_DT=0.0005, NODES=YES, WATCH=TIP",
        ]
    )
    return mesh, body


def _tied_case():
    """A shell layer tied to a hex bar, pressed on the ground."""
    mesh = tied_plate_bar(bottom=True)
    body = "\n".join(
        [
            isotropic("SOFT", 1e6, 0.3, 500.0).strip(),
            isotropic("SKIN", 1e8, 0.3, 500.0).strip(),
            "*SOLID SECTION, ELSET=BAR, MATERIAL=SOFT",
            "*SHELL SECTION, ELSET=PLATE, MATERIAL=SKIN, THICKNESS=0.001",
            "*TIE, NSET=PLATE_NODES, ELSET=BAR, TOLERANCE=0.001",
            "*GROUND, Z=0.0, MU=0.3",
            "*CONTACT, NSET=PLATE_NODES",
            "*CLOAD, NSET=XMAX, DOF=3, FORCE=-1.0, RAMP=0.001",
            "*INITIAL VELOCITY, NSET=ALL, VX=0.1",
            "*CONTROL, SETTLE_TIME=0.002, DRIVE_TIME=0.002, DAMPING=10.0, GRAVITY=9.81, MAX_STEPS=20000, EQUILIBRIUM_CHECK=NO",
            "*OUTPUT, HISTORY_DT=0.0005, NODES=YES, WATCH=XMAX",
        ]
    )
    return mesh, body


def _soil_case():
    """The tied shell layer pressed into the terramechanics ground while it slides."""
    mesh = tied_plate_bar(bottom=True)
    body = "\n".join(
        [
            isotropic("SOFT", 1e6, 0.3, 500.0).strip(),
            isotropic("SKIN", 1e8, 0.3, 500.0).strip(),
            "*SOLID SECTION, ELSET=BAR, MATERIAL=SOFT",
            "*SHELL SECTION, ELSET=PLATE, MATERIAL=SKIN, THICKNESS=0.001",
            "*TIE, NSET=PLATE_NODES, ELSET=BAR, TOLERANCE=0.001",
            "*GROUND, Z=0.0, MU=0.3",
            "*CONTACT, NSET=PLATE_NODES",
            "*SOIL, KC=1400, KPHI=820000, N=1.0, B=0.04, COHESION=170, PHI=0.6458, K=0.02, UNLOAD_MODULUS=4e7",
            "*CLOAD, NSET=XMAX, DOF=3, FORCE=-1.0, RAMP=0.001",
            "*INITIAL VELOCITY, NSET=ALL, VX=0.1",
            "*CONTROL, SETTLE_TIME=0.002, DRIVE_TIME=0.002, DAMPING=10.0, GRAVITY=9.81, MAX_STEPS=20000, EQUILIBRIUM_CHECK=NO",
            "*OUTPUT, HISTORY_DT=0.0005, NODES=YES, WATCH=XMAX",
        ]
    )
    return mesh, body


def _wheel_case():
    """A tiny wheel through the obstacle scenario (the campaign's deck shape)."""
    wheel = wheel_mesh(n_radial=1, n_circ=12, n_axial=1)
    deck = scenario_deck(
        "obstacle",
        mesh_file="mesh.inp",
        settle_time=0.002,
        real_drive_time=0.004,
        real_ramp=0.001,
        dt=1e-4,
        step_x=0.2,
        extra_output=", STRAINS=YES, FRAMES=2",
        extra_control=", EQUILIBRIUM_CHECK=NO",
    )
    body = "\n".join(line for line in deck.splitlines() if not line.upper().startswith("*INCLUDE"))
    mesh = Mesh(
        wheel.mesh.points,
        [(c.type, c.data) for c in wheel.mesh.cells],
        dict(wheel.mesh.cell_sets),
        dict(wheel.mesh.point_sets),
    )
    return mesh, body


NUMBER = re.compile(r"(?<![A-Za-z_])[-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?")
REPLACEMENTS = [
    "1e308",
    "-1e308",
    "1e-308",
    "-1",
    "0",
    "nan",
    "inf",
    "-inf",
    "1e",
    "1..2",
    "0x10",
    "99999999999",
    "-0",
    "2147483648",
    "",
    " ",
    "1,2",
    "3.4e38",
    "1e-30",
]
KEYWORDS = [
    "*FROB",
    "*NODE",
    "*ELEMENT, TYPE=C3D8",
    "*ELEMENT, TYPE=S4R",
    "*ELEMENT, TYPE=B31",
    "*NSET, NSET=X, GENERATE",
    "*ELSET, ELSET=SOLID, GENERATE",
    "*MATERIAL, NAME=Q, TYPE=ISOTROPIC",
    "*HUB, NSET=ALL",
    "*INCLUDE, INPUT=missing.inp",
    "*INCLUDE, INPUT=deck.inp",
    "*INCLUDE, INPUT=mesh.inp",
    "*",
    "**",
    "*OUTPUT, FRAMES=1000",
    "*CONTROL, SETTLE_TIME=1e9",
    "*BOUNDARY, NSET=ALL, DOFS=0",
    "*TIE, NSET=ALL, ELSET=SOLID",
    "*TIE, NSET=PLATE_NODES, ELSET=PLATE",
    "*TIE, NSET=ZMIN, ELSET=BAR, TOLERANCE=1e9",
    "*SOIL, KC=1, KPHI=1, N=1, B=1, K=1, UNLOAD_MODULUS=1",
    "*SOIL, KC=0, KPHI=1e12, N=3, B=1e-9, K=10, UNLOAD_MODULUS=1e15, CELL=1e-9",
]


def _mutate(text, rng):
    """Apply 1-3 random mutations to a file's text."""
    lines = text.split("\n")
    for _ in range(rng.integers(1, 4)):
        kind = rng.integers(0, 12)
        k = int(rng.integers(0, max(1, len(lines))))
        if kind == 0 and len(lines) > 1:
            del lines[k]
        elif kind == 1:
            lines.insert(k, lines[k] if lines else "")
        elif kind == 2 and len(lines) > 1:
            j = int(rng.integers(0, len(lines)))
            lines[k], lines[j] = lines[j], lines[k]
        elif kind == 3 and lines and lines[k]:
            chars = list(lines[k])
            i = int(rng.integers(0, len(chars)))
            chars[i] = chr(
                int(rng.choice([0x20, 0x2A, 0x2C, 0x3D, 0x2D, 0x2E, 0x41, 0x61, 0x30, 0x09, 0x7F, 0xE9, 0x00]))
            )
            lines[k] = "".join(chars)
        elif kind == 4:
            cut = int(rng.integers(0, len(text) + 1))
            lines = text[:cut].split("\n")
        elif kind in (5, 6, 7) and lines:
            matches = list(NUMBER.finditer(lines[k]))
            if matches:
                m = matches[int(rng.integers(0, len(matches)))]
                lines[k] = lines[k][: m.start()] + str(rng.choice(REPLACEMENTS)) + lines[k][m.end() :]
        elif kind == 8:
            lines.insert(k, str(rng.choice(KEYWORDS)))
        elif kind == 9:
            lines.insert(k, "1," * int(rng.integers(1, 20000)))
        elif kind == 10 and lines:
            # Copy a number from another line into this one: degenerate elements (repeated
            # nodes), labels pointing elsewhere, coordinates that collapse an element.
            donor = [m.group(0) for m in NUMBER.finditer(lines[int(rng.integers(0, len(lines)))])]
            matches = list(NUMBER.finditer(lines[k]))
            if donor and matches:
                m = matches[int(rng.integers(0, len(matches)))]
                lines[k] = lines[k][: m.start()] + str(rng.choice(donor)) + lines[k][m.end() :]
        else:
            junk = bytes(rng.integers(0, 256, size=int(rng.integers(1, 64)), dtype=np.uint8)).decode("latin-1")
            lines.insert(k, junk)
    return "\n".join(lines)


# Edits that must never pass as a success (the trust checks, solver/DECK.md): each gives
# the deck's new text and the one exit code it must end with.
ABSURD_MODULUS = ["-1.0", "0", "1e20"]  # Pa, out of (0, 1e13]
ABSURD_DENSITY = ["-1.0", "0", "1e9"]  # kg/m^3, out of (0, 1e5]


def _untrustworthy(text, rng):
    lines = text.split("\n")
    control = next(i for i, line in enumerate(lines) if line.startswith("*CONTROL"))
    kind = rng.integers(0, 4)
    if kind == 0:  # a step the mass cannot be scaled to
        lines[control] = re.sub(r",\s*DT=[^,]*", "", lines[control]) + f", DT={rng.choice(['1.0', '10.0', '0.5'])}"
        return "\n".join(lines), 3
    if kind == 1:  # no time stepping at all
        del lines[control]
        return "\n".join(lines), 2
    if kind == 2:  # time stepping of zero length
        lines[control] = "*CONTROL, SETTLE_TIME=0, DRIVE_TIME=0" + ", DAMPING=1.0" * int(rng.integers(0, 2))
        return "\n".join(lines), 2
    materials = [i for i, line in enumerate(lines) if line.startswith("*MATERIAL")]
    data = materials[int(rng.integers(0, len(materials)))] + 1
    values = lines[data].split(", ")
    moduli = [0] if len(values) == 3 else list(range(6))
    k = int(rng.choice(moduli + [len(values) - 1]))
    values[k] = str(rng.choice(ABSURD_DENSITY if k == len(values) - 1 else ABSURD_MODULUS))
    lines[data] = ", ".join(values)
    return "\n".join(lines), 2


def _prepare(root, index, rng, bases):
    folder = root / f"c{index:04d}"
    folder.mkdir()
    mesh, body = bases[index % len(bases)]
    mesh.write(folder / "mesh.inp")
    deck_text = "*INCLUDE, INPUT=mesh.inp\n" + body + "\n"
    target = rng.integers(0, 12)
    if target >= 10:
        deck_text, expected = _untrustworthy(deck_text, rng)
        (folder / "expected_exit").write_text(str(expected))
    elif target < 6:
        deck_text = _mutate(deck_text, rng)
    elif target < 9:
        (folder / "mesh.inp").write_text(_mutate((folder / "mesh.inp").read_text(), rng), encoding="latin-1")
    else:
        (folder / "mesh.inp").unlink()  # missing include
    (folder / "deck.inp").write_text(deck_text, encoding="latin-1", errors="replace")
    return folder


def _run(binary, folder):
    env = dict(
        os.environ,
        ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:exitcode=99",
        UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:exitcode=98",
    )
    try:
        proc = subprocess.run(
            [str(binary), str(folder / "deck.inp"), "-o", str(folder / "out")],
            capture_output=True,
            timeout=TIMEOUT,
            env=env,
        )
    except subprocess.TimeoutExpired:
        return folder, None, "timeout"
    return folder, proc.returncode, proc.stderr.decode("utf-8", errors="replace")


FAILURES = {"nan", "jacobian", "step_limit", "energy", "added_mass", "equilibrium"}


def _summary_problem(folder, returncode):
    """A run's summary.json must say what happened (exit 0: ok; exit 3: which check failed)."""
    if returncode not in (0, 3):
        return None
    path = folder / "out" / "summary.json"
    if not path.is_file():
        return f"exit {returncode} without summary.json"
    summary = json.loads(path.read_text())
    if returncode == 0 and (summary.get("status") != "ok" or summary.get("failure") is not None):
        return f"exit 0 with status {summary.get('status')!r}, failure {summary.get('failure')!r}"
    if returncode == 3 and (
        summary.get("status") not in ("failed", "untrusted") or summary.get("failure") not in FAILURES
    ):
        return f"exit 3 with status {summary.get('status')!r}, failure {summary.get('failure')!r}"
    return None


def _problem(returncode, stderr):
    """Why a fuzz outcome breaks the contract (None if it does not)."""
    if returncode is None:
        return f"hang (no exit within {TIMEOUT} s)"
    if SANITIZER.search(stderr):
        return "sanitizer report: " + stderr.strip()[:400]
    if returncode not in (0, 2, 3):
        return f"exit {returncode}: {stderr.strip()[:300]}"
    lines = [line for line in stderr.splitlines() if line.strip()]
    if returncode == 0:
        return f"exit 0 with stderr {stderr[:200]!r}" if lines else None
    if len(lines) != 1:
        return f"exit {returncode} with {len(lines)} stderr lines: {stderr[:300]!r}"
    pattern = r"^wheelsim: .+:\d+: .+" if returncode == 2 else r"^wheelsim: run failed: .+"
    if not re.match(pattern, lines[0]):
        return f"exit {returncode} with malformed message {lines[0]!r}"
    return None


def test_fuzzed_decks_fail_cleanly(wheelsim_asan, tmp_path):
    rng = np.random.default_rng(20261212)
    bases = [_solid_case(), _shell_beam_case(), _tied_case(), _wheel_case(), _soil_case()]
    folders = [_prepare(tmp_path, i, rng, bases) for i in range(N_CASES)]
    # Both base decks must be valid, so the mutations start from runs that succeed.
    for i, (mesh, body) in enumerate(bases):
        base = tmp_path / f"base{i}"
        base.mkdir()
        mesh.write(base / "mesh.inp")
        (base / "deck.inp").write_text("*INCLUDE, INPUT=mesh.inp\n" + body + "\n")
        folders.append(base)
    with ThreadPoolExecutor(max_workers=cpu_count()) as pool:
        results = list(pool.map(lambda f: _run(wheelsim_asan, f), folders))
    outcomes = {}
    problems = []
    trust_cases = 0
    for folder, returncode, stderr in results:
        outcomes[returncode] = outcomes.get(returncode, 0) + 1
        why = _problem(returncode, stderr) or _summary_problem(folder, returncode)
        expected = folder / "expected_exit"
        if expected.is_file():
            trust_cases += 1
            if returncode != int(expected.read_text()):
                why = f"untrustworthy deck ended with exit {returncode}, not {expected.read_text()}: {stderr.strip()[:200]}"
        if folder.name.startswith("base") and returncode != 0:
            why = f"base deck does not run: exit {returncode}: {stderr.strip()[:300]}"
        if why:
            problems.append(f"{folder.name}: {why}")
    assert not problems, (
        f"{len(problems)} of {len(results)} fuzz cases broke the contract "
        f"(outcomes {outcomes}):\n" + "\n".join(problems[:25])
    )
    # The fuzzing reached both the parser's errors and real runs.
    assert outcomes.get(2, 0) > 50 and outcomes.get(0, 0) + outcomes.get(3, 0) > 20, outcomes
    assert trust_cases > 100, trust_cases
