#!/usr/bin/env python3
"""Generates firmware/generated/*.hpp from the symbolic model and a mission file.

usage: generate.py [--mission FILE] [--out DIR] [--compare-with DIR]

  --mission FILE      mission / vehicle TOML (default codegen/missions/reference.toml)
  --out DIR           output directory (default firmware/generated); files are rewritten only
                      when their content changes
  --compare-with DIR  after generating, compare every generated file with the one in DIR and
                      print a unified diff of each difference (exit 1 if any)

Exit status: 0 success, 1 --compare-with found differences, 2 bad command line or mission file
(one line per problem on stderr, naming the file and the full key path).
Needs Python >= 3.11 (tomllib) and SymPy. Output is deterministic (PYTHONHASHSEED is pinned).
"""

import os
import sys

sys.dont_write_bytecode = True  # never leave __pycache__ in the source tree

if os.environ.get("PYTHONHASHSEED") != "0":
    # sympy.cse visits sets of expressions; pin the string hash so the output is reproducible.
    env = dict(os.environ, PYTHONHASHSEED="0")
    os.execve(sys.executable, [sys.executable, os.path.abspath(__file__)] + sys.argv[1:], env)

import argparse  # noqa: E402
import difflib  # noqa: E402
import hashlib  # noqa: E402

CODEGEN_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(CODEGEN_DIR)
sys.path.insert(0, CODEGEN_DIR)

import mission_schema  # noqa: E402

OUTPUT_FILES = ("rocket_dims.hpp", "rocket_dynamics.hpp", "mission_constants.hpp")


def generator_sources():
    """The generator's own source files, in a fixed order (they are part of the input hash)."""
    return sorted(name for name in os.listdir(CODEGEN_DIR) if name.endswith(".py"))


def input_hash(mission_bytes):
    digest = hashlib.sha256()
    digest.update(b"mission\0")
    digest.update(mission_bytes)
    for name in generator_sources():
        with open(os.path.join(CODEGEN_DIR, name), "rb") as handle:
            content = handle.read()
        digest.update(b"\0source\0" + name.encode("utf-8") + b"\0")
        digest.update(content)
    return digest.hexdigest()


def source_label(path):
    """Path of the mission relative to the repository, or its bare name when outside it."""
    absolute = os.path.abspath(path)
    relative = os.path.relpath(absolute, REPO_ROOT)
    if relative.startswith(os.pardir + os.sep) or relative == os.pardir:
        return os.path.basename(absolute)
    return relative.replace(os.sep, "/")


def render_all(mission_path):
    with open(mission_path, "rb") as handle:
        data = handle.read()
    mission = mission_schema.parse_mission(mission_path, data)
    import cxx_emit  # SymPy is slow to import: only once the mission is known to be valid

    label = source_label(mission_path)
    digest = input_hash(data)
    return {
        "rocket_dims.hpp": cxx_emit.emit_dims(mission, label, digest),
        "rocket_dynamics.hpp": cxx_emit.emit_dynamics(label, digest),
        "mission_constants.hpp": cxx_emit.emit_constants(mission, label, digest),
    }


def write_if_changed(path, text):
    data = text.encode("utf-8")
    if os.path.exists(path):
        with open(path, "rb") as handle:
            if handle.read() == data:
                return False
    tmp = path + ".tmp"
    with open(tmp, "wb") as handle:
        handle.write(data)
    os.replace(tmp, path)
    return True


def compare(out_dir, reference_dir, files):
    differences = 0
    for name in files:
        ours = os.path.join(out_dir, name)
        theirs = os.path.join(reference_dir, name)
        with open(ours, encoding="utf-8") as handle:
            new = handle.read().splitlines(keepends=True)
        if not os.path.exists(theirs):
            print("generate.py: %s is missing (expected %s)" % (theirs, name), file=sys.stderr)
            differences += 1
            continue
        with open(theirs, encoding="utf-8") as handle:
            old = handle.read().splitlines(keepends=True)
        if old != new:
            differences += 1
            sys.stdout.writelines(
                difflib.unified_diff(old, new, fromfile="checked-in/" + name, tofile="regenerated/" + name)
            )
    return differences


def main(argv):
    parser = argparse.ArgumentParser(prog="generate.py", description=__doc__.splitlines()[0])
    parser.add_argument(
        "--mission",
        default=os.path.join(REPO_ROOT, "codegen", "missions", "reference.toml"),
        help="mission TOML file (default: codegen/missions/reference.toml)",
    )
    parser.add_argument(
        "--out",
        default=os.path.join(REPO_ROOT, "firmware", "generated"),
        help="output directory (default: firmware/generated)",
    )
    parser.add_argument(
        "--compare-with",
        metavar="DIR",
        help="compare the generated files with DIR and print a diff (exit 1 if they differ)",
    )
    args = parser.parse_args(argv)

    if not os.path.isfile(args.mission):
        print("%s: mission file not found" % args.mission, file=sys.stderr)
        return 2
    try:
        texts = render_all(args.mission)
    except mission_schema.MissionError as err:
        for message in err.messages:
            print(message, file=sys.stderr)
        return 2
    except OSError as err:
        print("%s: cannot read mission file: %s" % (args.mission, err.strerror), file=sys.stderr)
        return 2

    try:
        os.makedirs(args.out, exist_ok=True)
        for name in OUTPUT_FILES:
            write_if_changed(os.path.join(args.out, name), texts[name])
    except OSError as err:
        print("%s: cannot write output: %s" % (args.out, err.strerror), file=sys.stderr)
        return 2

    if args.compare_with:
        differences = compare(args.out, args.compare_with, OUTPUT_FILES)
        if differences:
            print(
                "generate.py: %d generated file(s) in %s differ from %s; run "
                "`cmake --build <build> --target regenerate` (or codegen/generate.py) and commit the result"
                % (differences, args.out, args.compare_with),
                file=sys.stderr,
            )
            return 1
        print("generate.py: %s is up to date" % args.compare_with)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
