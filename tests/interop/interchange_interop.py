#!/usr/bin/env python3
"""Trajectory files checked by readers other than formflight's own (docs/INTERCHANGE.md).

  interchange_interop.py --formflight BIN oem
      runs a short two-satellite scenario with --oem in every frame and version and with
      --keep-trajectory plus `formflight export`; every OEM written, and the example messages in
      oem_examples/ (written in the layout of the standard's examples), must pass the
      independent checker oem_checker.py; a copy with two metadata keywords swapped must fail it
      (the designed-to-fail input); and formflight starts a scenario from each example message.
  interchange_interop.py --formflight BIN czml --node NODE --cesium DIR
      the same run with --czml, loaded by CesiumJS (czml_cesium.cjs): Cesium's interpolated
      positions at a dozen times within --czml-error-km of the run's.
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
SCENARIO = """title = "interop check"
[model]
gravity = "j2"
epoch = "2015-01-01T00:00:00"
[thrust]
epsilon = 1e-6
[formation]
satellites = 2
a_km = 7000.0
delta_a_km = 1.0
e = 0.01
i_deg = 30.0
[run]
duration_tu = {duration}
sample_tu = 0.5
"""
IMPORT = """title = "start from {name}"
[model]
gravity = "j2"
epoch = "{epoch}"
[formation]
satellites = 2
a_km = 7000.0
[[satellite]]
index = 2
oem = "{path}"
oem_object = "{name}"
[run]
duration_tu = 1
sample_tu = 0.5
"""
EXAMPLES = {"two_segments.oem": ("EXAMPLE_SAT", "2015-01-01T00:35:10"),
            "accelerations.oem": ("EXAMPLE_ACC", "2015-01-01T00:04:00"),
            "version1.oem": ("EXAMPLE_V1", "2015-01-01T00:05:30")}


def run(cmd, **kw):
    result = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if result.returncode != 0:
        sys.exit(f"FAILED ({result.returncode}): {' '.join(map(str, cmd))}\n{result.stdout}{result.stderr}")
    return result


def checker(files):
    return subprocess.run([sys.executable, str(HERE / "oem_checker.py"), *map(str, files)], capture_output=True, text=True)


def oem_checks(formflight, tmp):
    scenario = tmp / "interop.toml"
    scenario.write_text(SCENARIO.format(duration=40))
    written = []
    for version in ("2.0", "1.0"):
        for frame in ("GCRF", "EME2000", "ITRF"):
            out = tmp / f"run-{version}-{frame}"
            oem = tmp / f"run-{version}-{frame}.oem"
            run([formflight, "run", scenario, "--out", out, "--quiet", "--oem", oem, "--oem-frame", frame,
                 "--oem-version", version])
            written.append(oem)
    kept = tmp / "kept"
    run([formflight, "run", scenario, "--out", kept, "--quiet", "--keep-trajectory"])
    exported = tmp / "exported.oem"
    run([formflight, "export", kept, "--oem", exported, "--oem-frame", "EME2000"])
    written += [kept / "trajectory.oem", exported]
    examples = [HERE / "oem_examples" / name for name in EXAMPLES]
    result = checker(written + examples)
    if result.returncode != 0:
        sys.exit("the independent checker rejects:\n" + result.stdout)
    # Designed to fail: REF_FRAME and CENTER_NAME swapped must be caught.
    text = written[0].read_text().replace("CENTER_NAME = EARTH\nREF_FRAME = GCRF",
                                          "REF_FRAME = GCRF\nCENTER_NAME = EARTH", 1)
    swapped = tmp / "swapped.oem"
    swapped.write_text(text)
    if checker([swapped]).returncode == 0:
        sys.exit("the independent checker accepts a file with swapped keywords")
    # formflight reads each example message and starts a satellite from it.
    for name, (obj, epoch) in EXAMPLES.items():
        toml = tmp / f"import-{name}.toml"
        toml.write_text(IMPORT.format(name=obj, epoch=epoch, path=HERE / "oem_examples" / name))
        run([formflight, "run", toml, "--out", tmp / f"import-{name}", "--quiet"])
    print(f"oem: {len(written)} written files and {len(examples)} examples pass the independent checker")


def czml_algorithm(czml):
    """The interpolation of SAT1's downsampled (middle) interval."""
    packets = json.loads(czml.read_text())
    position = next(p for p in packets if p["id"] == "SAT1")["position"]
    return position[len(position) // 2]["interpolationAlgorithm"]


def czml_checks(formflight, node, cesium, tmp):
    # At 0.5 tu per sample the positions and velocities of HERMITE keep the fewest numbers, at
    # 0.05 tu the positions of LAGRANGE: Cesium interpolates each within the bound.
    for sample, expected in (("0.5", "HERMITE"), ("0.05", "LAGRANGE")):
        scenario = tmp / f"interop-{sample}.toml"
        scenario.write_text(SCENARIO.format(duration=400).replace("sample_tu = 0.5", f"sample_tu = {sample}"))
        oem, czml = tmp / f"c-{sample}.oem", tmp / f"c-{sample}.czml"
        run([formflight, "run", scenario, "--out", tmp / f"c-{sample}", "--quiet", "--oem", oem, "--czml", czml,
             "--czml-error-km", "0.1"])
        if czml_algorithm(czml) != expected:
            sys.exit(f"{czml}: {czml_algorithm(czml)} interpolation, expected {expected} at {sample} tu per sample")
        result = run([node, HERE / "czml_cesium.cjs", cesium, czml, oem, "0.1"])
        print(f"{expected}: {result.stdout.strip()}")
        # Designed to fail: the same comparison with a bound the downsampled file cannot meet.
        tight = subprocess.run([node, HERE / "czml_cesium.cjs", cesium, czml, oem, "1e-7"], capture_output=True,
                               text=True)
        if tight.returncode == 0:
            sys.exit("the Cesium comparison passes a 1e-7 km bound: it cannot see errors")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--formflight", required=True)
    p.add_argument("--node")
    p.add_argument("--cesium")
    p.add_argument("what", choices=["oem", "czml"])
    a = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="formflight_interop_") as d:
        tmp = pathlib.Path(d)
        if a.what == "oem":
            oem_checks(a.formflight, tmp)
        else:
            czml_checks(a.formflight, a.node, a.cesium, tmp)


if __name__ == "__main__":
    main()
